// Task swaps that undo crossings (control/task_swap.hpp).
#include <gtest/gtest.h>

#include "control/simulator.hpp"
#include "control/task_swap.hpp"
#include "plant/generate.hpp"
#include "plant/plant.hpp"
#include "util/rng.hpp"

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
  config.dispatch = TaskDispatch::first_come;  // the assignment would hand them out uncrossed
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

namespace agvroute {
namespace {

// On by default up to kFleetDispatchUpTo AGVs (above, only when asked); the paper's objective
// never swaps, whatever the flag: its tasks stay with the AGV they were handed to, as in the
// paper, so its reproduction does not move.
TEST(TaskSwap, OnByDefaultNeverUnderThePapersObjective) {
  SimulationConfig config;
  EXPECT_FALSE(config.task_swaps.has_value());
  config.agvs = kFleetDispatchUpTo;
  EXPECT_TRUE(effective_task_swaps(config));
  config.agvs = kFleetDispatchUpTo + 1;
  EXPECT_FALSE(effective_task_swaps(config));
  config.task_swaps = true;
  EXPECT_TRUE(effective_task_swaps(config));
  config.task_swaps.reset();
  config.agvs = 2;
  config.iterations = 12;
  config.start_nodes = {1, 5};
  config.tasks = std::vector<Task>{{0, 6, 4}, {1, 0, 2}};
  config.dispatch = TaskDispatch::first_come;  // the assignment would hand them out uncrossed
  auto controller = make_controller("exact", {});
  const SimulationResult aware = simulate(lane(), *controller, config);
  EXPECT_EQ(aware.task_swaps, 1);
  config.candidates.objective = Objective::paper;
  config.task_swaps = true;  // asked for, and still none
  const SimulationResult paper = simulate(lane(), *controller, config);
  EXPECT_EQ(paper.task_swaps, 0);
  EXPECT_EQ(summary_json(paper)["settings"]["task_swaps"], false);
  EXPECT_EQ(summary_json(aware)["settings"]["task_swaps"], true);
}

}  // namespace
}  // namespace agvroute

namespace agvroute {
namespace {

// The pass that skips pairs of settled AGVs makes the exchanges of the pass that looks at every
// pair: on random random-family plants, AGVs that come one arc closer to their pick-ups are
// settled, the others (waited, stepped elsewhere, new task, exchanged last pass) are not.
TEST(TaskSwap, SkippingSettledPairsMakesTheSameExchangesAsTheFullPass) {
  int compared = 0, exchanges = 0, skipped_some = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    GenerateOptions o;
    o.family = "random";
    o.seed = seed;
    o.width = 6;
    o.height = 5;
    const Plant plant = Plant::from_json(generate_plant(o), "random");
    const DistanceTable distances(plant);
    const auto& stations = plant.stations();
    Rng rng(seed);
    const int n = 12;
    std::vector<SwapCandidate> state(n);
    for (SwapCandidate& c : state) {
      c.node = static_cast<int>(rng.below(plant.num_nodes()));
      c.pickup = stations[rng.below(stations.size())];
    }
    std::vector<bool> exchanged(n, true);  // nothing known before the first pass
    for (int step = 0; step < 40; ++step) {
      std::vector<SwapCandidate> full = state;
      for (SwapCandidate& c : full) c.settled = false;
      const auto expected = uncrossing_swaps(full, distances);
      const auto got = uncrossing_swaps(state, distances);
      ASSERT_EQ(got, expected) << "seed " << seed << " step " << step;
      ++compared;
      exchanges += static_cast<int>(got.size());
      skipped_some += std::count_if(state.begin(), state.end(), [](const SwapCandidate& c) { return c.settled; }) > 1;
      std::fill(exchanged.begin(), exchanged.end(), false);
      for (const auto& [a, b] : got) {
        std::swap(state[a].pickup, state[b].pickup);
        exchanged[a] = exchanged[b] = true;
      }
      // One step: mostly one arc closer; else wait, another arc, or a new pick-up.
      for (int i = 0; i < n; ++i) {
        SwapCandidate& c = state[i];
        const int d = distances.distance(c.node, c.pickup);
        const double r = rng.uniform();
        bool closer = false;
        if (d > 0 && r < 0.7) {
          for (int arc : plant.out_arcs(c.node)) {
            const int v = plant.arc(arc).to;
            if (distances.distance(v, c.pickup) == d - 1) {
              c.node = v;
              closer = true;
              break;
            }
          }
        } else if (r < 0.8 && !plant.out_arcs(c.node).empty()) {
          c.node = plant.arc(plant.out_arcs(c.node)[rng.below(plant.out_arcs(c.node).size())]).to;
        } else if (r < 0.9) {
          c.pickup = stations[rng.below(stations.size())];
        }
        c.settled = closer && !exchanged[i];
      }
    }
  }
  EXPECT_EQ(compared, 240);
  EXPECT_GT(exchanges, 20);      // the passes do exchange
  EXPECT_GT(skipped_some, 100);  // and most of them skip pairs
}

}  // namespace
}  // namespace agvroute
