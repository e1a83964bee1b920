#pragma once
// Small random routing problems for the sampler tests: every AGV stays put on a resource of
// its own (so all-stay is feasible), its moving routes claim random shared resources.
#include <algorithm>
#include <cstdint>

#include "routing/problem.hpp"
#include "util/rng.hpp"

namespace agvroute::sampler_testing {

inline RoutingProblem random_problem(std::uint64_t seed, int agvs = 5, int max_routes = 4, int shared_resources = 6) {
  Rng rng(seed);
  RoutingProblem problem;
  problem.horizon = 2;
  for (int i = 0; i < agvs; ++i) {
    problem.agv_ids.push_back(i);
    std::vector<CandidateRoute> routes;
    const int stay_resource = 1000 + i;
    CandidateRoute stay;
    stay.nodes = {i};
    stay.cost = 4 + static_cast<double>(rng.below(3));
    for (int t = 1; t <= problem.horizon; ++t) stay.claims.push_back(stay_resource * problem.horizon + t - 1);
    routes.push_back(stay);
    const int count = 1 + static_cast<int>(rng.below(max_routes - 1));
    for (int r = 0; r < count; ++r) {
      CandidateRoute route;
      route.nodes = {i, 100 + r};
      route.cost = static_cast<double>(rng.below(5));
      for (int t = 1; t <= problem.horizon; ++t) {
        const int resource = static_cast<int>(rng.below(shared_resources));
        route.claims.push_back(static_cast<std::int64_t>(resource) * problem.horizon + t - 1);
      }
      routes.push_back(route);
    }
    problem.routes.push_back(routes);
  }
  problem.finalize();
  return problem;
}

}  // namespace agvroute::sampler_testing
