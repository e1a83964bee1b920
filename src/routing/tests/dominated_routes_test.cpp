// The presolve of dominated routes (routing/dominated_routes.hpp): what it drops is beaten in
// cost and conflicts by a live route, switched off it drops nothing, and with every route
// alive its components are the problem's conflict components. That it keeps the optimum is
// checked against enumeration in solvers/tests/exact_test.cpp and samplers/tests/components_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>

#include "routing/dominated_routes.hpp"
#include "routing/qubo.hpp"
#include "samplers/tests/random_problems.hpp"

using namespace agvroute;

namespace {

// The AGVs whose live routes share a claim with live route v.
bool meets(const RoutingProblem& problem, const std::vector<char>& alive, int v, int w) {
  for (const auto& c : problem.conflicts[v])
    if (c.var == w) return alive[w];
  return false;
}

}  // namespace

TEST(DominatedRoutes, EveryDroppedRouteIsBeatenByTheLiveOneItMovesTo) {
  int drops = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const RoutingProblem problem = sampler_testing::random_problem(seed, 5, 4, 4);
    const DominatedRoutes reduced = drop_dominated_routes(problem);
    drops += static_cast<int>(reduced.drops.size());
    for (int i = 0; i < problem.num_agvs(); ++i) {
      const int first_cheapest = static_cast<int>(
          std::min_element(problem.cost.begin() + problem.group_begin[i], problem.cost.begin() + problem.group_begin[i + 1]) -
          problem.cost.begin());
      EXPECT_TRUE(reduced.alive[first_cheapest]) << "seed " << seed;
    }
    for (int v = 0; v < problem.num_vars(); ++v) {
      const int kept = reduced.kept_instead(v);
      ASSERT_TRUE(reduced.alive[kept]);
      EXPECT_EQ(problem.agv_of[kept], problem.agv_of[v]);
      if (reduced.alive[v]) {
        EXPECT_EQ(kept, v);
        continue;
      }
      EXPECT_LE(problem.cost[kept], problem.cost[v]);
      // Every live route the kept one meets, the dropped one meets too.
      for (int w = 0; w < problem.num_vars(); ++w)
        if (meets(problem, reduced.alive, kept, w)) EXPECT_TRUE(meets(problem, reduced.alive, v, w)) << "seed " << seed;
    }
  }
  EXPECT_GT(drops, 30);
}

TEST(DominatedRoutes, SwitchedOffItKeepsEverythingAndTheComponentsAreTheConflictComponents) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const RoutingProblem problem = sampler_testing::random_problem(seed, 6, 3, 3);
    const DominatedRoutes kept = drop_dominated_routes(problem, false);
    EXPECT_TRUE(kept.drops.empty());
    EXPECT_EQ(std::count(kept.alive.begin(), kept.alive.end(), 1), problem.num_vars());
    EXPECT_EQ(live_components(problem, kept.alive), conflict_components(problem)) << "seed " << seed;
  }
}
