#include "testing/random_instances.hpp"

#include <algorithm>
#include <deque>

#include "routing/candidates.hpp"
#include "util/rng.hpp"

namespace agvroute::testkit {

AgvPlanState agv_at(int node, int goal, int after_goal) {
  AgvPlanState agv;
  agv.node = node;
  agv.goal = goal;
  agv.after_goal = after_goal;
  return agv;
}

CandidateOptions options(int horizon, int candidates) {
  CandidateOptions o;
  o.horizon = horizon;
  o.candidates = candidates;
  return o;
}

RoutingProblem random_synthetic_problem(std::uint64_t seed, int agvs, int max_routes, int resources) {
  Rng rng(seed);
  RoutingProblem problem;
  problem.horizon = 2;
  // Resources 0..agvs-1 are the AGVs' own nodes; agvs..agvs+resources-1 are shared.
  for (int i = 0; i < agvs; ++i) {
    problem.agv_ids.push_back(i);
    std::vector<CandidateRoute> group;
    const int routes = 2 + static_cast<int>(rng.below(max_routes - 1));
    for (int j = 0; j < routes; ++j) {
      CandidateRoute route;
      route.nodes = {i};
      route.cost = static_cast<double>(rng.below(7));
      if (j == 0) {
        route.claims = {static_cast<std::int64_t>(i) * 2, static_cast<std::int64_t>(i) * 2 + 1};
      } else {
        for (int t = 0; t < 2; ++t) {
          // Shared resources mostly, sometimes another AGV's own node (walking into it).
          const auto r = rng.below(4) == 0 ? rng.below(agvs) : agvs + rng.below(resources);
          route.claims.push_back(static_cast<std::int64_t>(r) * 2 + t);
        }
      }
      group.push_back(std::move(route));
    }
    problem.routes.push_back(std::move(group));
  }
  problem.finalize();
  return problem;
}

RoutingProblem random_plant_problem(const Plant& plant, std::uint64_t seed, int agvs, int horizon, int candidates) {
  Rng rng(seed);
  const DistanceTable distances(plant);
  // Breadth-first from a random node over arcs in both directions: the first nodes reached
  // are a neighbourhood, so the AGVs placed there are likely to conflict.
  const int centre = static_cast<int>(rng.below(plant.num_nodes()));
  std::vector<int> order{centre};
  std::vector<bool> seen(plant.num_nodes(), false);
  seen[centre] = true;
  for (std::size_t k = 0; k < order.size() && static_cast<int>(order.size()) < 3 * agvs; ++k) {
    for (const auto* arcs : {&plant.out_arcs(order[k]), &plant.in_arcs(order[k])})
      for (int a : *arcs)
        for (int v : {plant.arc(a).from, plant.arc(a).to})
          if (!seen[v]) {
            seen[v] = true;
            order.push_back(v);
          }
  }
  for (std::size_t k = 0; k < order.size(); ++k) std::swap(order[k], order[k + rng.below(order.size() - k)]);
  std::vector<AgvPlanState> fleet;
  const auto& stations = plant.stations();
  for (int i = 0; i < agvs && i < static_cast<int>(order.size()); ++i) {
    const int goal = stations[rng.below(stations.size())];
    fleet.push_back(agv_at(order[i], goal, rng.below(2) == 0 ? 0 : static_cast<int>(rng.below(12))));
  }
  return build_problem(plant, distances, fleet, options(horizon, candidates));
}

std::vector<AgvPlanState> random_restricted_fleet(const Plant& plant, std::uint64_t seed, int agvs, bool next_goals,
                                                  int no_stop_draws, double no_stop_share) {
  Rng rng(seed);
  std::vector<RouteRestrictions::ClosedArc> shared;
  for (int k = 0; k < 4; ++k) shared.push_back({static_cast<int>(rng.below(plant.num_arcs())), 3});
  std::vector<AgvPlanState> fleet(agvs);
  for (AgvPlanState& agv : fleet) {
    agv.node = static_cast<int>(rng.below(plant.num_nodes()));
    agv.goal = rng.below(8) == 0 ? -1 : plant.stations()[rng.below(plant.stations().size())];
    if (next_goals && agv.goal >= 0 && rng.below(3) == 0)
      agv.next_goal = plant.stations()[rng.below(plant.stations().size())];
    agv.blocked = rng.below(3) == 0;
    if (rng.below(4) != 0) agv.restrictions.closed_arcs = shared;
    for (int k = 0; k < no_stop_draws; ++k)
      if (rng.uniform() < no_stop_share) agv.restrictions.no_stop.push_back(static_cast<int>(rng.below(plant.num_nodes())));
  }
  return fleet;
}

}  // namespace agvroute::testkit
