// Rolling re-planning (SimulationConfig::replan_every): the world executes the first K steps of
// each H-step plan and the period controller plans again from a fresh snapshot, so a period of
// H steps gets H / K plans; every per-period count stays per period.
#include <gtest/gtest.h>

#include <filesystem>

#include "control/checker.hpp"
#include "control/controller.hpp"
#include "control/simulator.hpp"
#include "plant/plant.hpp"
#include "testing/small_plants.hpp"
#include "util/errors.hpp"

using namespace agvroute;

namespace {

int files_in(const std::filesystem::path& dir, const std::string& extension) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) count += entry.path().extension() == extension;
  return count;
}

}  // namespace

TEST(RollingReplanning, EveryStepGetsItsOwnPlanAndTheRunReplays) {
  const Plant plant = testkit::generated("grid", 4, 3, 3);  // two-way roads
  const auto dir = std::filesystem::temp_directory_path() / "agvroute_rolling_replanning_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  SimulationConfig config;
  config.agvs = 6;
  config.iterations = 20;
  config.replan_every = 1;
  config.dump_problems = dir;
  auto exact = make_controller("exact", {});
  const SimulationResult rolling = simulate(plant, *exact, config);
  // Three plans a period: 000000.json, 000000-1.json, 000000-2.json, ...
  EXPECT_EQ(files_in(dir, ".json"), 3 * config.iterations);
  EXPECT_TRUE(std::filesystem::exists(dir / "000007-2.json"));
  std::filesystem::remove_all(dir);
  EXPECT_EQ(rolling.collisions, 0);
  EXPECT_EQ(rolling.fallbacks, 0);
  EXPECT_EQ(static_cast<int>(rolling.solve_ms.size()), config.iterations);  // still per period
  const ReplayReport replay = replay_trace(plant, trace_json(rolling));
  EXPECT_TRUE(replay.errors.empty()) << replay.errors.front();
  EXPECT_EQ(replay.completed_tasks, rolling.completed_tasks);
  EXPECT_GT(rolling.completed_tasks, 0);
  EXPECT_EQ(summary_json(rolling)["settings"]["replan_every"], 1);

  // Switched off, the run is another one.
  config.replan_every = 0;
  config.dump_problems.clear();
  const SimulationResult once = simulate(plant, *exact, config);
  EXPECT_NE(once.positions, rolling.positions);
}

TEST(RollingReplanning, ReplanningEveryHorizonIsPlanningOncePerPeriod) {
  SimulationConfig config;
  config.agvs = 12;
  config.iterations = 40;
  config.replan_every = 0;  // once per period (the default plans every step at this fleet size)
  auto exact = make_controller("exact", {});
  const SimulationResult once = simulate(Plant::default_plant(), *exact, config);
  config.replan_every = config.candidates.horizon;
  const SimulationResult every_horizon = simulate(Plant::default_plant(), *exact, config);
  EXPECT_EQ(once.positions, every_horizon.positions);
  EXPECT_EQ(once.completed_tasks, every_horizon.completed_tasks);
}

// The default (-1): every step up to kReplanEveryStepUpTo AGVs, once per period above, and
// once per period under the paper's objective and for PIBT; an explicit count wins.
TEST(RollingReplanning, TheDefaultPlansEveryStepForFleetsThatFitAPeriod) {
  auto exact = make_controller("exact", {});
  auto pibt = make_controller("pibt", {});
  CandidateOptions aware, paper;
  paper.objective = Objective::paper;
  EXPECT_EQ(effective_replan_every(-1, aware, 20, *exact), 1);
  EXPECT_EQ(effective_replan_every(-1, aware, kReplanEveryStepUpTo, *exact), 1);
  EXPECT_EQ(effective_replan_every(-1, aware, kReplanEveryStepUpTo + 1, *exact), 0);
  EXPECT_EQ(effective_replan_every(-1, paper, 20, *exact), 0);
  EXPECT_EQ(effective_replan_every(-1, aware, 20, *pibt), 0);
  EXPECT_EQ(effective_replan_every(2, aware, 20, *exact), 2);
  EXPECT_EQ(effective_replan_every(0, aware, 20, *exact), 0);

  // What a run does and its summary says: the default plant, 12 AGVs.
  SimulationConfig config;
  config.agvs = 12;
  config.iterations = 10;
  const SimulationResult by_default = simulate(Plant::default_plant(), *exact, config);
  EXPECT_EQ(summary_json(by_default)["settings"]["replan_every"], 1);
  config.replan_every = 1;
  EXPECT_EQ(simulate(Plant::default_plant(), *exact, config).positions, by_default.positions);
  config.replan_every = -1;
  config.candidates.objective = Objective::paper;
  EXPECT_EQ(summary_json(simulate(Plant::default_plant(), *exact, config))["settings"]["replan_every"], 0);
}

TEST(RollingReplanning, MoreStepsThanTheHorizonIsAnInputError) {
  SimulationConfig config;
  config.agvs = 2;
  config.iterations = 1;
  config.replan_every = config.candidates.horizon + 1;
  auto greedy = make_controller("greedy", {});
  EXPECT_THROW(simulate(Plant::default_plant(), *greedy, config), InputError);
}
