// The exact solver against exhaustive enumeration, with and without the presolve, and its
// independence from the thread count.
#include <gtest/gtest.h>

#include "experiments/experiments.hpp"
#include "plant/plant.hpp"
#include "solvers/exact.hpp"
#include "testing/random_instances.hpp"

using namespace agvroute;

namespace {

RoutingProblem random_problem(const Plant& plant, std::uint64_t seed) {
  return seed % 2 ? testkit::random_synthetic_problem(seed, 2 + seed % 6, 2 + seed % 5, 4 + seed % 5)
                  : testkit::random_plant_problem(plant, seed, 2 + seed % 8, 3, 3);
}

}  // namespace

TEST(ExactSolver, EqualsEnumerationWithAndWithoutPresolve) {
  const Plant plant = Plant::default_plant();
  int compared = 0, reduced = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const RoutingProblem p = random_problem(plant, seed);
    const auto enumerated = enumerate_optimum(p, 200'000);
    if (!enumerated) continue;
    ++compared;
    const double best = objective(p, *enumerated);
    for (const bool presolve : {false, true}) {
      const ExactResult r = solve_exact(p, {10, 1, presolve});
      ASSERT_TRUE(is_feasible(p, r.assignment)) << "seed " << seed << " presolve " << presolve;
      EXPECT_TRUE(r.proven_optimal) << "seed " << seed;
      EXPECT_DOUBLE_EQ(objective(p, r.assignment), best) << "seed " << seed << " presolve " << presolve;
      EXPECT_DOUBLE_EQ(r.objective, best);
      EXPECT_DOUBLE_EQ(r.gap, 0);
      if (presolve) reduced += r.removed_routes > 0;
      else EXPECT_EQ(r.removed_routes, 0);
    }
  }
  EXPECT_GT(compared, 200);
  EXPECT_GT(reduced, 50);  // the presolve is exercised, not only harmless
}

TEST(ExactSolver, PresolveKeepsAnOptimumAmongTheKeptRoutes) {
  // Enumerating over the kept routes only finds the same optimum as over all of them.
  const Plant plant = Plant::default_plant();
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const RoutingProblem p = random_problem(plant, seed);
    const auto enumerated = enumerate_optimum(p, 200'000);
    if (!enumerated) continue;
    const std::vector<char> kept = undominated_routes(p);
    RoutingProblem q;
    q.horizon = p.horizon;
    q.agv_ids = p.agv_ids;
    for (int i = 0; i < p.num_agvs(); ++i) {
      auto& routes = q.routes.emplace_back();
      for (int j = 0; j < p.group_size(i); ++j)
        if (kept[p.group_begin[i] + j]) routes.push_back(p.routes[i][j]);
      ASSERT_FALSE(routes.empty()) << "seed " << seed << ": AGV " << i << " lost every route";
    }
    q.finalize();
    const auto reduced = enumerate_optimum(q, 200'000);
    ASSERT_TRUE(reduced) << "seed " << seed;
    EXPECT_DOUBLE_EQ(objective(q, *reduced), objective(p, *enumerated)) << "seed " << seed;
  }
}

TEST(ExactSolver, DropsADominatedRoute) {
  // AGV 0: route 1 (cost 4) conflicts with AGV 1's route 1 only; route 2 (cost 5) conflicts
  // with it and with AGV 1's route 0 as well: route 2 is dominated, route 1 is not.
  RoutingProblem p;
  p.horizon = 1;
  p.agv_ids = {0, 1};
  p.routes = {{{{0}, 9, {0}}, {{0, 10}, 4, {10}}, {{0, 11}, 5, {10, 1}}},
              {{{1}, 9, {1}}, {{1, 10}, 1, {10}}}};
  p.finalize();
  const std::vector<char> kept = undominated_routes(p);
  EXPECT_EQ(kept, (std::vector<char>{1, 1, 0, 1, 1}));
}

TEST(ExactSolver, SamePlanForAnyThreadCountAndAComponentReport) {
  // Periods of a 20-AGV default-plant run have several independent components.
  const auto problems = experiments::problems_from_simulation(Plant::default_plant(), 20, 40, 3);
  int multi = 0;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const ExactResult one = solve_exact(problems[k], {10, 1, true});
    ASSERT_TRUE(one.proven_optimal);
    multi += one.components.size() > 1;
    for (const ComponentReport& c : one.components) {
      EXPECT_GE(c.agvs, 2);
      EXPECT_TRUE(c.proven);
      EXPECT_EQ(c.bound, c.objective);
    }
    for (const int threads : {2, 4}) {
      const ExactResult many = solve_exact(problems[k], {10, threads, true});
      EXPECT_EQ(many.assignment, one.assignment) << "period " << k << ", " << threads << " threads";
      EXPECT_EQ(many.objective, one.objective);
    }
  }
  EXPECT_GT(multi, 0);
}

TEST(ExactSolver, ReportsTheGapWhenTheLimitCutsItShort) {
  // A zero time limit: CBC stops at once, the greedy start is kept, and the gap is that of the
  // start over a valid lower bound.
  const auto problems = experiments::problems_from_simulation(Plant::default_plant(), 20, 40, 3);
  bool saw_limit = false;
  for (const RoutingProblem& p : problems) {
    const ExactResult r = solve_exact(p, {0, 2, true});
    ASSERT_TRUE(is_feasible(p, r.assignment));
    EXPECT_LE(r.bound, r.objective + 1e-9);
    EXPECT_GE(r.gap, 0);
    if (r.hit_limit) {
      saw_limit = true;
      EXPECT_FALSE(r.proven_optimal);
      EXPECT_GT(r.limited_components, 0);
    }
    const auto full = solve_exact(p, {10, 1, true});
    EXPECT_LE(r.bound, full.objective + 1e-9);  // the bound is a true lower bound
  }
  (void)saw_limit;  // CBC may prove small components at once even with no time
}
