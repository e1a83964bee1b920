// Task dispatch that sees the fleet (control/task_assignment.hpp): the Hungarian method against
// brute force, and the world handing a task to the nearest free AGV rather than the first.
#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include <gtest/gtest.h>

#include "control/checker.hpp"
#include "control/simulator.hpp"
#include "control/task_assignment.hpp"
#include "plant/plant.hpp"
#include "util/rng.hpp"

namespace agvroute {
namespace {

std::int64_t total(const std::vector<std::vector<std::int64_t>>& cost, const std::vector<int>& match) {
  std::int64_t sum = 0;
  for (std::size_t r = 0; r < match.size(); ++r) sum += cost[r][match[r]];
  return sum;
}

// Every injective map of rows to columns, by permutations of the columns.
std::int64_t brute_force(const std::vector<std::vector<std::int64_t>>& cost) {
  const int n = static_cast<int>(cost.size()), m = static_cast<int>(cost[0].size());
  std::vector<int> columns(m);
  std::iota(columns.begin(), columns.end(), 0);
  std::int64_t best = std::numeric_limits<std::int64_t>::max();
  do {
    std::int64_t sum = 0;
    for (int r = 0; r < n; ++r) sum += cost[r][columns[r]];
    best = std::min(best, sum);
  } while (std::next_permutation(columns.begin(), columns.end()));
  return best;
}

TEST(TaskAssignment, TheHungarianMethodFindsTheLeastTotalCost) {
  Rng rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(5)), m = n + static_cast<int>(rng.below(3));
    std::vector<std::vector<std::int64_t>> cost(n, std::vector<std::int64_t>(m));
    for (auto& row : cost)
      for (auto& c : row) c = static_cast<std::int64_t>(rng.below(40)) - 10;  // negatives too (waiting bonus)
    const std::vector<int> match = min_cost_assignment(cost);
    ASSERT_EQ(static_cast<int>(match.size()), n);
    std::vector<int> sorted = match;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "trial " << trial;
    EXPECT_GE(sorted.front(), 0);
    EXPECT_LT(sorted.back(), m);
    EXPECT_EQ(total(cost, match), brute_force(cost)) << "trial " << trial;
  }
}

// Two AGVs free at the start, one task: first come gives it to AGV 0, the assignment to AGV 1,
// which stands on its pick-up.
TEST(TaskAssignment, AFreeTaskGoesToTheNearestAgvNotTheFirst) {
  const Plant plant = Plant::default_plant();
  const auto& stations = plant.stations();
  const int pickup = plant.node(stations[0]).id, dropoff = plant.node(stations[1]).id;
  // AGV 0 as far from the pick-up as the plant allows, AGV 1 on it.
  const DistanceTable distances(plant);
  int far = 0;
  for (int v = 0; v < plant.num_nodes(); ++v)
    if (distances.to_station(v, stations[0]) > distances.to_station(far, stations[0])) far = v;
  SimulationConfig config;
  config.agvs = 2;
  config.iterations = 40;
  config.start_nodes = {plant.node(far).id, pickup};
  config.tasks = std::vector<Task>{{0, pickup, dropoff}};
  config.dispatch = TaskDispatch::first_come;
  auto greedy = make_controller("greedy", {});
  auto first_holder = [](const SimulationResult& r) {
    for (const Event& e : r.events)
      if (e.type == "assigned") return e.agv;
    return -1;
  };
  const SimulationResult first = simulate(plant, *greedy, config);
  EXPECT_EQ(first_holder(first), 0);
  config.dispatch = TaskDispatch::assignment;
  const SimulationResult assigned = simulate(plant, *greedy, config);
  EXPECT_EQ(first_holder(assigned), 1);
  EXPECT_EQ(assigned.completed_tasks, 1);
  EXPECT_LT(std::find_if(assigned.events.begin(), assigned.events.end(), [](const Event& e) { return e.type == "completed"; })->t,
            std::find_if(first.events.begin(), first.events.end(), [](const Event& e) { return e.type == "completed"; })->t);
}

// Whole runs with the assignment (and the reservations, and breakdowns): they replay clean, every
// task of a file list is handed out, and none is done twice.
TEST(TaskAssignment, RunsReplayCleanAndDoEveryTaskOnce) {
  const Plant plant = Plant::default_plant();
  const auto& stations = plant.stations();
  std::vector<Task> tasks;
  for (int k = 0; k < 60; ++k)
    tasks.push_back({k, plant.node(stations[(5 * k) % stations.size()]).id,
                     plant.node(stations[(5 * k + 1 + k % 7) % stations.size()]).id});
  for (const char* name : {"greedy", "exact", "pibt"})
    for (bool reserve : {false, true}) {
      SimulationConfig config;
      config.agvs = 10;
      config.iterations = 250;
      config.dispatch = TaskDispatch::assignment;
      config.candidates.onward_past_dropoff = reserve;
      config.tasks = tasks;
      config.faults.scheduled_breakdowns = {{20, 3, 60}, {45, 7, 90}, {70, 0, 40}};
      auto controller = make_controller(name, {});
      const SimulationResult result = simulate(plant, *controller, config);
      const std::string label = std::string(name) + (reserve ? " reserving" : "");
      EXPECT_EQ(result.collisions, 0) << label;
      const ReplayReport replay = replay_trace(plant, nlohmann::json::parse(trace_json(result).dump()));
      EXPECT_TRUE(replay.errors.empty()) << label << ": " << (replay.errors.empty() ? "" : replay.errors.front());
      std::map<int, int> completed;
      std::set<int> handed_out;
      for (const Event& e : result.events) {
        if (e.type == "completed") ++completed[e.task];
        if (e.type == "assigned") handed_out.insert(e.task);
      }
      EXPECT_EQ(static_cast<int>(handed_out.size()), 60) << label;  // none left behind in the window
      for (const auto& [task, times] : completed) EXPECT_EQ(times, 1) << label << " task " << task;
      // PIBT leaves a task or two unfinished at the end here (with first come too: 59 of 60).
      if (std::string(name) != "pibt") {
        EXPECT_EQ(static_cast<int>(completed.size()), 60) << label;
      }
    }
}

}  // namespace
}  // namespace agvroute

namespace agvroute {
namespace {

// The default dispatch: the assignment under the deadlock-aware objective up to
// kFleetDispatchUpTo AGVs, first come above and under the paper's objective (its tasks go first
// come, as in the paper); a dispatch asked for is kept.
TEST(TaskAssignment, TheDefaultSeesTheFleetUnderTheDeadlockAwareObjective) {
  SimulationConfig config;
  EXPECT_EQ(config.dispatch, TaskDispatch::automatic);
  config.agvs = kFleetDispatchUpTo;
  EXPECT_EQ(effective_dispatch(config), TaskDispatch::assignment);
  config.agvs = kFleetDispatchUpTo + 1;
  EXPECT_EQ(effective_dispatch(config), TaskDispatch::first_come);
  config.agvs = 20;
  config.candidates.objective = Objective::paper;
  EXPECT_EQ(effective_dispatch(config), TaskDispatch::first_come);
  config.dispatch = TaskDispatch::assignment;
  EXPECT_EQ(effective_dispatch(config), TaskDispatch::assignment);
  config.candidates.objective = Objective::deadlock_aware;
  config.dispatch = TaskDispatch::first_come;
  EXPECT_EQ(effective_dispatch(config), TaskDispatch::first_come);
  // summary.json names the dispatch that ran.
  config.dispatch = TaskDispatch::automatic;
  config.iterations = 2;
  auto greedy = make_controller("greedy", {});
  EXPECT_EQ(summary_json(simulate(Plant::default_plant(), *greedy, config))["settings"]["dispatch"], "assignment");
}

}  // namespace
}  // namespace agvroute
