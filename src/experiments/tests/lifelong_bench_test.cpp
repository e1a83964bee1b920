#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "control/controller.hpp"
#include "experiments/benchmarks.hpp"
#include "testing/small_plants.hpp"

using namespace agvroute;

namespace {

// 0 - 1 - 2 - 3 - 4, two-way; stations 0 and 3.
Plant line_plant() {
  return Plant::from_json(nlohmann::json::parse(R"({"name": "line", "nodes": [
      {"id": 0, "x": 0, "y": 0, "station": true}, {"id": 1, "x": 1, "y": 0}, {"id": 2, "x": 2, "y": 0},
      {"id": 3, "x": 3, "y": 0, "station": true}, {"id": 4, "x": 4, "y": 0}],
      "edges": [{"from": 0, "to": 1, "bidirectional": true}, {"from": 1, "to": 2, "bidirectional": true},
                {"from": 2, "to": 3, "bidirectional": true}, {"from": 3, "to": 4, "bidirectional": true}]})"),
                          "line");
}

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text += static_cast<char>(c);
  return text;
}

}  // namespace

TEST(LifelongBench, CountsPickUpsAndDropOffsAsGoalsAndTheDetourOverTheShortestWay) {
  const Plant plant = line_plant();
  const DistanceTable distances(plant);
  SimulationResult run;
  run.tasks_used = {{7, 3, 0}};
  // 0 -> 3 (picked up at t = 3), one wait, 3 -> 0 (completed at t = 7).
  for (int node : {0, 1, 2, 3, 3, 2, 1, 0}) run.positions.push_back({node});
  run.events = {{0, 0, "assigned", 7}, {3, 0, "picked_up", 7}, {7, 0, "completed", 7}};
  const auto all = experiments::lifelong_stats(plant, distances, run, 7);
  EXPECT_EQ(all.goals, 2);
  EXPECT_EQ(all.tasks, 1);
  EXPECT_DOUBLE_EQ(all.detour, 7.0 / 6.0);  // 3 + 4 steps taken for 3 + 3 m
  const auto cut = experiments::lifelong_stats(plant, distances, run, 6);  // the drop-off comes too late
  EXPECT_EQ(cut.goals, 1);
  EXPECT_EQ(cut.tasks, 0);
  EXPECT_DOUBLE_EQ(cut.detour, 1.0);
}

TEST(LifelongBench, ItsTasksAreTheSimulatorsCompletedTasks) {
  const Plant plant = testkit::kiva_map();
  const DistanceTable distances(plant);
  SimulationConfig sim;
  sim.agvs = 30;
  sim.iterations = 40;
  auto controller = make_controller("greedy", SolverOptions{});
  const SimulationResult run = simulate(plant, *controller, sim);
  const auto stats = experiments::lifelong_stats(plant, distances, run, sim.iterations * sim.candidates.horizon);
  ASSERT_GT(run.completed_tasks, 0);
  EXPECT_EQ(stats.tasks, run.completed_tasks);
  EXPECT_GE(stats.goals, 2 * stats.tasks);
  EXPECT_LE(stats.goals, 2 * stats.tasks + sim.agvs);
  EXPECT_GE(stats.detour, 1.0);  // nobody gets there faster than the shortest way
}

TEST(LifelongBench, PrintsEachRunAgainstTheReference) {
  experiments::LifelongBenchConfig config;
  config.plant = line_plant();
  config.plant_name = "line";
  config.solvers = {"greedy"};
  config.fleets = {1};
  config.steps = 30;
  config.reference = nlohmann::json::parse(R"({"name": "REF", "rows": [{"agvs": 1, "goals": 100000}]})");
  std::FILE* out = std::tmpfile();
  experiments::run_lifelong_bench(config, out);
  const std::string text = read_all(out);
  std::fclose(out);
  EXPECT_NE(text.find("| vs REF |"), std::string::npos) << text;
  EXPECT_NE(text.find("| greedy | 1 |"), std::string::npos) << text;
  EXPECT_NE(text.find("| 0.00 |"), std::string::npos) << text;  // a few goals against 100,000
}
