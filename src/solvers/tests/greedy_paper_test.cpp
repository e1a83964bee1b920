// The paper's greedy read literally (solvers/greedy_paper.hpp), checked against its text on
// small instances, and where it differs from agvroute's greedy.
#include <gtest/gtest.h>

#include "plant/plant.hpp"
#include "routing/qubo.hpp"
#include "solvers/annealers.hpp"
#include "solvers/greedy.hpp"
#include "solvers/greedy_paper.hpp"
#include "solvers/solver.hpp"
#include "testing/random_instances.hpp"

using namespace agvroute;

TEST(GreedyPaper, AllocatesTheShortestRouteWhenNothingCollides) {
  RoutingProblem p;
  p.horizon = 1;
  p.agv_ids = {0, 1};
  p.routes = {{{{0}, 5, {0}}, {{0, 10}, 3, {10}}, {{0, 11}, 1, {11}}},
              {{{1}, 5, {1}}, {{1, 12}, 2, {12}}}};
  p.finalize();
  EXPECT_EQ(greedy_paper_plan(p), (Assignment{2, 1}));
}

TEST(GreedyPaper, RoutesOfEqualDistanceKeepTheCandidateOrder) {
  // Two routes of d* = 1: the paper orders only by remaining distance, so the first candidate
  // is taken; agvroute's greedy takes the longer route.
  RoutingProblem p;
  p.horizon = 1;
  p.agv_ids = {0};
  p.routes = {{{{0}, 9, {0}}, {{0, 10}, 1, {10}}, {{0, 11, 12}, 1, {11}}}};
  p.finalize();
  EXPECT_EQ(greedy_paper_plan(p), (Assignment{1}));
  EXPECT_EQ(greedy_plan(p), (Assignment{2}));
}

TEST(GreedyPaper, TheSmallerImpactIsDismissed) {
  // AGV 0's next route is free, AGV 1's next route would hit AGV 0's current one: AGV 0 has
  // the smaller impact and takes its next route.
  RoutingProblem p;
  p.horizon = 1;
  p.agv_ids = {0, 1};
  p.routes = {{{{0}, 9, {0}}, {{0, 10}, 1, {10}}, {{0, 11}, 2, {11}}},
              {{{1}, 9, {1}}, {{1, 10}, 1, {10}}, {{1, 12}, 2, {10}}}};
  p.finalize();
  EXPECT_EQ(greedy_paper_plan(p), (Assignment{2, 1}));
}

TEST(GreedyPaper, ImpactTiesGoToTheHigherIndexWhereOursLetsTheAgvWithMoreRoutesYield) {
  RoutingProblem p;
  p.horizon = 1;
  p.agv_ids = {0, 1};
  p.routes = {{{{0}, 9, {0}}, {{0, 10}, 1, {10}}, {{0, 11}, 2, {11}}, {{0, 13}, 3, {13}}},
              {{{1}, 9, {1}}, {{1, 10}, 1, {10}}, {{1, 12}, 2, {12}}}};
  p.finalize();
  EXPECT_EQ(greedy_paper_plan(p), (Assignment{1, 2}));
  EXPECT_EQ(greedy_plan(p), (Assignment{2, 1}));
}

TEST(GreedyPaper, AlwaysEndsFeasibleWithinItsStepBound) {
  const Plant plant = Plant::default_plant();
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const RoutingProblem p = seed % 2 ? testkit::random_synthetic_problem(seed, 2 + seed % 5, 5)
                                      : testkit::random_plant_problem(plant, seed, 2 + seed % 12, 3, 3);
    EXPECT_TRUE(is_feasible(p, greedy_paper_plan(p))) << "seed " << seed;
  }
}

TEST(GreedyPaper, IsARegisteredSolverAndTheStartOfItsReverseAnneal) {
  const Plant plant = Plant::default_plant();
  const RoutingProblem p = testkit::random_plant_problem(plant, 4, 8, 3, 3);
  EXPECT_EQ(make_solver("greedy-paper", {})->solve(p, 1).assignment, greedy_paper_plan(p));
  EXPECT_EQ(solver_info("sqa-reverse-greedy-paper").start, "greedy-paper");
  SolverOptions options;
  options.reads = 2;
  const AnnealerRun run = run_annealer("sqa-reverse-greedy-paper", p, options, 1);
  EXPECT_EQ(*run.initial_state, to_variables(p, greedy_paper_plan(p)));
}
