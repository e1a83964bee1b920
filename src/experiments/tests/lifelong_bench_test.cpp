#include <gtest/gtest.h>

#include <algorithm>
#include <fmt/format.h>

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
  EXPECT_NE(text.find("| 0.000 |"), std::string::npos) << text;  // a few goals against 100,000
}

namespace {

std::string lifelong_table(experiments::LifelongBenchConfig config) {
  std::FILE* out = std::tmpfile();
  experiments::run_lifelong_bench(config, out);
  const std::string text = read_all(out);
  std::fclose(out);
  return text;
}

// The goals cell of the table's greedy row.
int greedy_goals(const std::string& text) {
  const std::string row = "| greedy | 2 | ";
  const std::size_t at = text.find(row);
  return at == std::string::npos ? -1 : std::stoi(text.substr(at + row.size()));
}

experiments::LifelongBenchConfig two_agvs_on_the_kiva_map() {
  experiments::LifelongBenchConfig config;
  config.plant = testkit::kiva_map();
  config.plant_name = "kiva";
  config.solvers = {"greedy"};
  config.fleets = {2};
  config.steps = 60;
  return config;
}

}  // namespace

// --seeds N: one run per seed, the table gives the mean and the range of the goals, and the
// ratio is the mean over the reference's mean over its first N seeds ("by_seed").
TEST(LifelongBench, SeedsGiveMeansAgainstTheReferencesMeanOverAsManySeeds) {
  experiments::LifelongBenchConfig one = two_agvs_on_the_kiva_map();
  one.simulation.seed = 1;
  const int first = greedy_goals(lifelong_table(one));
  one.simulation.seed = 2;
  const int second = greedy_goals(lifelong_table(one));
  ASSERT_GT(first, 0);
  ASSERT_GT(second, 0);
  ASSERT_NE(first, second);  // the seeds are different runs
  experiments::LifelongBenchConfig both = two_agvs_on_the_kiva_map();
  both.seeds = 2;
  both.reference = nlohmann::json::parse(fmt::format(
      R"({{"name": "REF", "steps": 60, "rows": [{{"agvs": 2, "goals": 1, "by_seed": [{}, {}, 100000]}}]}})", second, first));
  const std::string text = lifelong_table(both);
  EXPECT_NE(text.find("| goals (mean) | goals per seed, min–max |"), std::string::npos) << text;
  EXPECT_NE(text.find(fmt::format("| greedy | 2 | {:.1f} | {}–{} | 1.000 |", (first + second) / 2.0,
                                  std::min(first, second), std::max(first, second))),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("its first 2 seeds"), std::string::npos) << text;
}

// A reference counted over other steps gives no ratio: goals in 60 steps against goals in 500
// say nothing.
TEST(LifelongBench, NoRatioAgainstAReferenceOfOtherSteps) {
  experiments::LifelongBenchConfig config = two_agvs_on_the_kiva_map();
  config.reference = nlohmann::json::parse(R"({"name": "REF", "steps": 500, "rows": [{"agvs": 2, "goals": 40}]})");
  const std::string text = lifelong_table(config);
  const int goals = greedy_goals(text);
  ASSERT_GT(goals, 0);
  EXPECT_NE(text.find(fmt::format("| greedy | 2 | {} | - |", goals)), std::string::npos) << text;
  EXPECT_NE(text.find("REF counts 500 steps"), std::string::npos) << text;
}
