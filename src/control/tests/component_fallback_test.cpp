// The fallback by conflict components (control/component_fallback.hpp): only the components
// where a plan breaks a constraint take the fallback's routes, and a controller whose solver
// breaks one component keeps the solver's routes everywhere else (switched off, it does not).
#include <gtest/gtest.h>

#include "control/component_fallback.hpp"
#include "control/period_controller.hpp"
#include "control/simulator.hpp"
#include "plant/plant.hpp"
#include "routing/qubo.hpp"
#include "samplers/tests/random_problems.hpp"
#include "solvers/greedy.hpp"
#include "util/rng.hpp"

#include <functional>
#include <memory>
#include <string>

namespace agvroute {
namespace {

// `blocks` random problems side by side on disjoint resources: at least `blocks` components.
RoutingProblem blocks_problem(std::uint64_t seed, int blocks) {
  RoutingProblem problem;
  problem.horizon = 2;
  for (int b = 0; b < blocks; ++b) {
    const RoutingProblem block = sampler_testing::random_problem(seed * 17 + b, 3, 4, 3);
    for (auto routes : block.routes) {
      for (auto& route : routes)
        for (auto& claim : route.claims) claim += static_cast<std::int64_t>(b + 1) * 1'000'000;
      problem.agv_ids.push_back(static_cast<int>(problem.agv_ids.size()));
      problem.routes.push_back(std::move(routes));
    }
  }
  problem.finalize();
  return problem;
}

TEST(ComponentFallback, OnlyTheBrokenComponentsTakeTheFallbacksRoutes) {
  int partly = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const RoutingProblem problem = blocks_problem(seed, 4);
    const Assignment fallback = greedy_plan(problem);
    ASSERT_TRUE(is_feasible(problem, fallback));
    Rng rng(seed);
    Assignment plan(problem.num_agvs());
    for (int i = 0; i < problem.num_agvs(); ++i)
      plan[i] = rng.below(12) == 0 ? -1 : static_cast<int>(rng.below(problem.group_size(i)));
    const Assignment before = plan;
    const int replaced = replace_broken_components(problem, plan, fallback);
    ASSERT_TRUE(is_feasible(problem, plan)) << "seed " << seed;
    int broken = 0;
    for (const auto& component : conflict_components(problem)) {
      // A component is broken when its part of the plan alone is infeasible.
      Assignment alone = fallback;
      for (int i : component) alone[i] = before[i];
      const bool is_broken = !is_feasible(problem, alone);
      broken += is_broken;
      for (int i : component) EXPECT_EQ(plan[i], is_broken ? fallback[i] : before[i]) << "seed " << seed;
    }
    EXPECT_EQ(replaced, broken);
    partly += replaced > 0 && plan != fallback;
  }
  EXPECT_GT(partly, 50);  // plans were repaired in part, not only wholly replaced
}

// The exact solver's plan with AGV 0's route left out: infeasible in AGV 0's component only.
class ExactButAgvZero final : public Solver {
 public:
  std::string name() const override { return "exact-but-agv-0"; }
  SolveOutcome solve(const RoutingProblem& problem, std::uint64_t seed) override {
    SolveOutcome outcome = exact_->solve(problem, seed);
    outcome.assignment[0] = -1;
    return outcome;
  }

 private:
  std::unique_ptr<Solver> exact_ = make_solver("exact", {});
};

std::uint64_t hash_of(const std::string& text) { return std::hash<std::string>{}(text); }

TEST(ComponentFallback, AControllerKeepsTheSolversRoutesOutsideTheBrokenComponents) {
  const Plant plant = Plant::load(std::string(AGVROUTE_SOURCE_DIR) + "/plants/warehouse-two-way.json");
  SimulationConfig config;
  config.agvs = 12;
  config.iterations = 60;
  config.seed = 2;
  config.replan_every = 0;  // one plan a period, so that every period counts one fallback
  PeriodController by_components(std::make_unique<ExactButAgvZero>());
  const SimulationResult repaired = simulate(plant, by_components, config);
  config.component_fallback = false;
  PeriodController whole(std::make_unique<ExactButAgvZero>());
  const SimulationResult replaced = simulate(plant, whole, config);
  PeriodController greedy(make_solver("greedy", {}));
  const SimulationResult greedy_run = simulate(plant, greedy, config);
  EXPECT_EQ(repaired.collisions, 0);
  EXPECT_EQ(replaced.collisions, 0);
  EXPECT_EQ(repaired.fallbacks, 60);  // every period's plan broke in AGV 0's component
  EXPECT_EQ(replaced.fallbacks, 60);
  EXPECT_EQ(repaired.fallback_components, 60);
  EXPECT_EQ(replaced.fallback_components, 0);
  // Falling back for the whole period is the greedy controller; by components it is not.
  EXPECT_EQ(hash_of(trace_json(replaced).dump()), hash_of(trace_json(greedy_run).dump()));
  EXPECT_NE(hash_of(trace_json(repaired).dump()), hash_of(trace_json(replaced).dump()));
}

}  // namespace
}  // namespace agvroute
