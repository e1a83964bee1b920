// Task swaps that undo crossings (control/task_swap.hpp).
#include <gtest/gtest.h>

#include "control/simulator.hpp"
#include "control/task_swap.hpp"
#include "plant/plant.hpp"

namespace agvroute {
namespace {

using nlohmann::json;

// A single two-way lane 0 - 1 - ... - 6, stations on the even nodes.
Plant lane() {
  json nodes = json::array(), edges = json::array();
  for (int v = 0; v <= 6; ++v) {
    nodes.push_back({{"id", v}, {"x", v}, {"y", 0}, {"station", v % 2 == 0}});
    if (v > 0) edges.push_back({{"from", v - 1}, {"to", v}, {"bidirectional", true}});
  }
  return Plant::from_json({{"nodes", nodes}, {"edges", edges}}, "lane");
}

TEST(TaskSwap, ExchangesCrossingPickupsOnly) {
  const Plant plant = lane();
  const DistanceTable distances(plant);
  // 1 -> 6 and 5 -> 0 cross: exchanged, 1 + 1 arcs instead of 5 + 5.
  EXPECT_EQ(uncrossing_swaps({{1, 6}, {5, 0}}, distances), (std::vector<std::pair<int, int>>{{0, 1}}));
  EXPECT_TRUE(uncrossing_swaps({{1, 0}, {5, 6}}, distances).empty());  // already the shorter pair
  EXPECT_TRUE(uncrossing_swaps({{1, 4}, {5, 4}}, distances).empty());  // the same pick-up
  // Applied in order: after (0, 1), AGV 0 heads for 0 and AGV 1 (at 5) for 6; AGV 2 stands on
  // 6 heading for 2, so AGVs 1 and 2 exchange too (3 + 0 arcs instead of 1 + 4).
  const auto swaps = uncrossing_swaps({{1, 6}, {5, 0}, {6, 2}}, distances);
  EXPECT_EQ(swaps, (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}}));
}

// Two AGVs on one lane whose first tasks send each past the other: with swaps each takes the
// pick-up behind it and they never meet.
SimulationResult run(bool swaps) {
  SimulationConfig config;
  config.agvs = 2;
  config.iterations = 12;
  config.start_nodes = {1, 5};
  config.tasks = std::vector<Task>{{0, 6, 4}, {1, 0, 2}};
  config.task_swaps = swaps;
  auto controller = make_controller("exact", {});
  return simulate(lane(), *controller, config);
}

int last_completion(const SimulationResult& result) {
  int last = -1;
  for (const Event& e : result.events)
    if (e.type == "completed") last = e.t;
  return last;
}

TEST(TaskSwap, AgvsThatWouldMeetHeadOnSwapAndFinishSooner) {
  const SimulationResult with = run(true), without = run(false);
  EXPECT_EQ(with.task_swaps, 1);
  EXPECT_EQ(without.task_swaps, 0);
  EXPECT_EQ(with.completed_tasks, 2);
  EXPECT_EQ(with.collisions, 0);
  EXPECT_EQ(without.collisions, 0);
  // With the swap: 1 arc to each pick-up, 2 to each drop-off.
  EXPECT_LE(last_completion(with), 4);
  EXPECT_TRUE(without.completed_tasks < 2 || last_completion(without) > last_completion(with));
  int released = 0;
  for (const Event& e : with.events) released += e.type == "released";
  EXPECT_EQ(released, 2);
  EXPECT_EQ(summary_json(with)["settings"]["task_swaps"], true);
  EXPECT_EQ(summary_json(with)["task_swaps_made"], 1);
  // The trace still replays: every "assigned" takes the next of the trace's tasks.
  const json trace = trace_json(with);
  std::size_t assigned = 0;
  for (const json& e : trace["events"])
    if (e["type"] == "assigned") {
      ASSERT_LT(assigned, trace["tasks"].size());
      EXPECT_EQ(trace["tasks"][assigned++]["id"], e["task"]);
    }
  EXPECT_EQ(assigned, trace["tasks"].size());
}

}  // namespace
}  // namespace agvroute

namespace agvroute {
namespace {

// Where no swap is made, the run is the run without swaps (the next-task reservations and the
// routes past the drop-off stay as they are): one AGV has nobody to swap with.
TEST(TaskSwap, ALoneAgvRunsAsWithoutSwaps) {
  SimulationConfig config;
  config.agvs = 1;
  config.iterations = 60;
  auto run = [&](bool swaps) {
    config.task_swaps = swaps;
    auto controller = make_controller("greedy", {});
    return simulate(Plant::default_plant(), *controller, config);
  };
  const SimulationResult with = run(true), without = run(false);
  EXPECT_EQ(with.task_swaps, 0);
  EXPECT_GT(without.completed_tasks, 0);
  EXPECT_EQ(with.positions, without.positions);
}

}  // namespace
}  // namespace agvroute
