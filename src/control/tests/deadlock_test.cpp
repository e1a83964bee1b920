// Deadlock detection, the deadlock-aware objective, the paper switch and PIBT.
#include <filesystem>

#include <gtest/gtest.h>

#include "control/checker.hpp"
#include "control/deadlock.hpp"
#include "control/pibt.hpp"
#include "control/simulator.hpp"
#include "routing/candidates.hpp"
#include "testing/small_plants.hpp"
#include "util/errors.hpp"

namespace agvroute {
namespace {

using testkit::corridor_with_pocket;

SimulationConfig head_on_config(Objective objective) {
  SimulationConfig config;
  config.agvs = 2;
  config.iterations = 12;
  config.start_nodes = {0, 8};
  config.tasks = std::vector<Task>{{0, 0, 8}, {1, 8, 0}};
  config.candidates.objective = objective;
  return config;
}

TEST(DeadlockAware, HeadOnMeetingInACorridorResolvesWithinAFewPeriods) {
  const Plant plant = corridor_with_pocket();
  for (const std::string name : {"exact", "greedy"}) {
    auto solver = make_controller(name, {});
    const SimulationResult result = simulate(plant, *solver, head_on_config(Objective::deadlock_aware));
    EXPECT_EQ(result.completed_tasks, 2) << name;
    EXPECT_LE(result.max_stall_periods, 3) << name;
    EXPECT_EQ(result.collisions, 0) << name;
    EXPECT_EQ(result.deadlocks_detected, result.deadlocks_resolved) << name;
    // Both tasks are done well before the run ends (corridor 8 m, 3 steps a period).
    int last_completion = -1;
    for (const Event& e : result.events)
      if (e.type == "completed") last_completion = e.t;
    EXPECT_LE(last_completion, 8 * 3) << name;
  }
}

// A run's end cuts off the deadlocks of its last periods; settling periods follow them until
// they are resolved, and count nothing else.
TEST(DeadlockAware, SettlingPeriodsFollowTheDeadlocksOpenAtTheEnd) {
  const Plant plant = corridor_with_pocket();
  // Without the policies that keep the AGVs from meeting head-on, they meet and deadlock,
  // and the jam rescue gets them out.
  SimulationConfig meet = head_on_config(Objective::deadlock_aware);
  meet.iterations = 30;
  meet.traffic.traffic_blocks = meet.traffic.sidings = false;
  meet.candidates.evasion_routes = false;
  const SimulationResult full = simulate(plant, *make_controller("greedy", {}), meet);
  ASSERT_FALSE(full.deadlock_periods.empty());  // the head-on meeting is detected before it is resolved
  ASSERT_EQ(full.deadlocks_resolved, full.deadlocks_detected);
  SimulationConfig cut = meet;
  cut.iterations = full.deadlock_periods.front().period + 1;  // ends while the deadlock is open
  const SimulationResult plain = simulate(plant, *make_controller("greedy", {}), cut);
  ASSERT_GE(plain.deadlocks_detected, 1);
  EXPECT_LT(plain.deadlocks_resolved, plain.deadlocks_detected);
  EXPECT_GE(plain.oldest_open_deadlock, 1);
  cut.settle_periods = 10;
  const SimulationResult settled = simulate(plant, *make_controller("greedy", {}), cut);
  EXPECT_EQ(settled.deadlocks_detected, plain.deadlocks_detected);
  EXPECT_EQ(settled.deadlocks_resolved, settled.deadlocks_detected);
  EXPECT_EQ(settled.oldest_open_deadlock, 0);
  // The counts are the measured periods'.
  EXPECT_EQ(settled.completed_tasks, plain.completed_tasks);
  EXPECT_EQ(settled.max_stall_periods, plain.max_stall_periods);
  EXPECT_DOUBLE_EQ(settled.working_rate, plain.working_rate);
  // It stopped settling once the deadlock was resolved, before the bound.
  EXPECT_GT(settled.solve_ms.size(), plain.solve_ms.size());
  EXPECT_LT(settled.solve_ms.size(), plain.solve_ms.size() + 10);
  // Under the paper's objective the jam never resolves: all ten settling periods run.
  SimulationConfig jam = head_on_config(Objective::paper);
  jam.settle_periods = 10;
  const SimulationResult jammed = simulate(plant, *make_controller("greedy", {}), jam);
  EXPECT_EQ(jammed.deadlocks_resolved, 0);
  EXPECT_GE(jammed.deadlocks_detected, 1);
  EXPECT_EQ(jammed.solve_ms.size(), static_cast<std::size_t>(jam.iterations + 10));
}

TEST(DeadlockAware, PaperObjectiveReproducesThePlainJam) {
  const Plant plant = corridor_with_pocket();
  for (const std::string name : {"exact", "greedy"}) {
    auto solver = make_controller(name, {});
    const SimulationResult result = simulate(plant, *solver, head_on_config(Objective::paper));
    EXPECT_EQ(result.completed_tasks, 0) << name;
    EXPECT_GE(result.deadlocks_detected, 1) << name;
    EXPECT_EQ(result.deadlocks_resolved, 0) << name;
    EXPECT_FALSE(result.deadlock_periods.empty());
    const nlohmann::json trace = trace_json(result);
    EXPECT_EQ(trace["deadlock_periods"].size(), result.deadlock_periods.size());
    EXPECT_EQ(summary_json(result)["objective"], "paper");
  }
}

TEST(DeadlockAware, PaperSwitchIgnoresEveryDeadlockInput) {
  const Plant plant = Plant::load(std::filesystem::path(AGVROUTE_SOURCE_DIR) / "plants/warehouse-two-way.json");
  const DistanceTable distances(plant);
  const auto& stations = plant.stations();
  std::vector<AgvPlanState> plain, decorated;
  for (int i = 0; i < 6; ++i) {
    AgvPlanState s;
    s.node = stations[i];
    s.goal = stations[(i + 5) % stations.size()];
    s.after_goal = 2 * i;
    plain.push_back(s);
    s.stall_periods = 3 + i;
    s.rank = 0.1 * i;
    s.blocked = true;
    s.restrictions.give_way = i % 2 == 0;
    s.restrictions.keep_clear = {stations[0], stations[1]};
    s.restrictions.pusher_node = stations[(i + 1) % stations.size()];
    s.restrictions.closed_arcs = {{0, 6}, {1, 6}, {2, 6}, {3, plant.num_nodes()}};
    s.restrictions.no_stop = {stations[2]};
    decorated.push_back(s);
  }
  CandidateOptions options;
  options.objective = Objective::paper;
  const RoutingProblem a = build_problem(plant, distances, plain, options);
  const RoutingProblem b = build_problem(plant, distances, decorated, options);
  EXPECT_EQ(a.to_json(), b.to_json());
  for (int i = 0; i < a.num_agvs(); ++i)
    for (const auto& route : a.routes[i]) {
      const int end = plant.index_of(route.nodes.back());
      EXPECT_EQ(route.cost, distances.to_station(end, plain[i].goal) + plain[i].after_goal);
    }
  // The deadlock-aware problem does use them, and its costs are never negative.
  options.objective = Objective::deadlock_aware;
  const RoutingProblem c = build_problem(plant, distances, decorated, options);
  EXPECT_NE(c.to_json(), a.to_json());
  for (double cost : c.cost) EXPECT_GE(cost, 0);
}

TEST(DeadlockDetection, CycleOfWaitingAgvsIsDetected) {
  // One-way triangle 0 -> 1 -> 2 -> 0, all stations; each AGV's goal is two nodes ahead, so
  // each waits for the one on its next node.
  nlohmann::json doc = {{"name", "triangle"},
                        {"nodes", {{{"id", 0}, {"x", 0}, {"y", 0}, {"station", true}},
                                   {{"id", 1}, {"x", 1}, {"y", 0}, {"station", true}},
                                   {{"id", 2}, {"x", 0}, {"y", 1}, {"station", true}},
                                   {{"id", 3}, {"x", -1}, {"y", 0}, {"station", true}}}},
                        {"edges", {{{"from", 0}, {"to", 1}}, {{"from", 1}, {"to", 2}}, {{"from", 2}, {"to", 0}},
                                   {{"from", 3}, {"to", 0}}, {{"from", 0}, {"to", 3}}}}};
  const Plant plant = Plant::from_json(doc, "triangle");
  const DistanceTable distances(plant);
  const std::vector<int> at{0, 1, 2, 3};
  const std::vector<int> goals{2, 0, 1, 1};  // AGV 3 waits for AGV 0, on the chain into the cycle
  std::vector<AgvStatus> status(4);
  for (int i = 0; i < 4; ++i) status[i] = {plant.index_of(at[i]), plant.index_of(goals[i])};
  const FleetSnapshot fleet(plant, distances, 0, 0, status);
  const std::vector<int> waits_for = wait_for_graph(fleet, {false, false, false, false});
  EXPECT_EQ(waits_for, (std::vector<int>{1, 2, 0, 0}));
  const std::vector<bool> short_wait = deadlocked_agvs(waits_for, goals, {1, 1, 1, 1}, 5);
  EXPECT_EQ(short_wait, (std::vector<bool>{true, true, true, false}));
  const std::vector<bool> long_wait = deadlocked_agvs(waits_for, goals, {5, 5, 5, 5}, 5);
  EXPECT_EQ(long_wait, (std::vector<bool>{true, true, true, true}));
  // An AGV that moved waits for nobody: no cycle.
  const std::vector<int> broken = wait_for_graph(fleet, {false, true, false, false});
  EXPECT_EQ(broken[1], -1);
  EXPECT_EQ(deadlocked_agvs(broken, goals, {5, 5, 5, 5}, 5), std::vector<bool>(4, false));

  DeadlockTracker tracker(4);
  EXPECT_EQ(tracker.update(waits_for, short_wait), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(tracker.update(waits_for, long_wait).size(), 4u);  // the same deadlock, grown
  EXPECT_EQ(tracker.detected(), 1);
  EXPECT_EQ(tracker.resolved(), 0);
  EXPECT_EQ(tracker.oldest_open(), 2);  // open for two periods
  EXPECT_TRUE(tracker.update(broken, std::vector<bool>(4, false)).empty());
  EXPECT_EQ(tracker.resolved(), 1);
  EXPECT_EQ(tracker.oldest_open(), 0);

  // After close_measurement, a new deadlock is followed but not counted.
  DeadlockTracker settling(4);
  settling.update(waits_for, short_wait);  // AGVs 0-2
  settling.close_measurement();
  EXPECT_TRUE(settling.open_measured());
  const std::vector<int> alone{-1, -1, -1, 2};
  const std::vector<bool> only_three{false, false, false, true};
  settling.update(alone, only_three);  // 0-2 resolved; 3 is a new deadlock
  EXPECT_EQ(settling.detected(), 1);
  EXPECT_EQ(settling.resolved(), 1);
  EXPECT_FALSE(settling.open_measured());
  EXPECT_EQ(settling.oldest_open(), 0);
  settling.update(alone, std::vector<bool>(4, false));
  EXPECT_EQ(settling.resolved(), 1);
}

TEST(DeadlockDetection, ChainIntoAParkedAgvCountsAfterALongWait) {
  const std::vector<int> waits_for{1, -1};
  const std::vector<int> goals{5, -1};  // AGV 1 is parked
  EXPECT_EQ(deadlocked_agvs(waits_for, goals, {2, 0}, 5), (std::vector<bool>{false, false}));
  EXPECT_EQ(deadlocked_agvs(waits_for, goals, {5, 0}, 5), (std::vector<bool>{true, false}));
}

TEST(Pibt, NeverProducesAConflictOnAnyPlantInTheRepo) {
  std::vector<Plant> plants{Plant::default_plant(), corridor_with_pocket()};
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(AGVROUTE_SOURCE_DIR) / "plants"))
    if (entry.path().extension() == ".json") plants.push_back(Plant::load(entry.path()));
  for (const Plant& plant : plants) {
    SimulationConfig config;
    config.agvs = std::min(20, plant.num_nodes() / 4);
    config.iterations = 60;
    config.seed = 7;
    PibtController pibt;
    const SimulationResult result = simulate(plant, pibt, config);
    EXPECT_EQ(result.collisions, 0) << plant.name();
    const ReplayReport replay = replay_trace(plant, trace_json(result));
    EXPECT_EQ(replay.collisions, 0) << plant.name();
    EXPECT_TRUE(replay.errors.empty()) << plant.name() << ": " << (replay.errors.empty() ? "" : replay.errors[0]);
    EXPECT_EQ(replay.completed_tasks, result.completed_tasks) << plant.name();
    EXPECT_DOUBLE_EQ(replay.working_rate, result.working_rate) << plant.name();
    EXPECT_EQ(summary_json(result)["solver"], "pibt");
  }
}

TEST(Pibt, IsDeterministicForASeedAndMovesTheFleet) {
  SimulationConfig config;
  config.iterations = 40;
  PibtController a, b;
  const SimulationResult first = simulate(Plant::default_plant(), a, config);
  const SimulationResult second = simulate(Plant::default_plant(), b, config);
  EXPECT_EQ(first.positions, second.positions);
  EXPECT_GT(first.completed_tasks, 0);
}

TEST(DeadlockAware, NoConflictsOnTheDeadlockPlants) {
  for (const char* file : {"plants/warehouse-two-way.json", "plants/mixed.json"}) {
    const Plant plant = Plant::load(std::filesystem::path(AGVROUTE_SOURCE_DIR) / file);
    SimulationConfig config;
    config.iterations = 60;
    auto greedy = make_controller("greedy", {});
    const SimulationResult result = simulate(plant, *greedy, config);
    EXPECT_EQ(result.collisions, 0) << file;
    EXPECT_EQ(result.fallbacks, 0) << file;
    EXPECT_TRUE(replay_trace(plant, trace_json(result)).errors.empty()) << file;
  }
}

TEST(DeadlockAware, OnAOneWayPlantTheDeadlockAwareProblemIsThePapers) {
  SimulationConfig config;
  config.iterations = 60;
  auto exact = make_controller("exact", {});
  config.candidates.objective = Objective::paper;
  const SimulationResult paper = simulate(Plant::default_plant(), *exact, config);
  config.candidates.objective = Objective::deadlock_aware;
  config.candidates.onward_past_pickup = false;
  config.candidates.onward_past_dropoff = false;
  config.traffic.pibt_candidates = false;
  config.candidates.max_waits = 0;  // exact's timed routes (routing/wait_variants.hpp) are the aware problem's too
  config.replan_every = 0;          // and so is planning every step (the paper's problem plans once a period)
  config.task_swaps = false;        // and task swaps (the paper's tasks stay with whom they were handed to)
  config.dispatch = TaskDispatch::first_come;  // and the assignment (the paper's tasks go first come)
  const SimulationResult aware = simulate(Plant::default_plant(), *exact, config);
  EXPECT_EQ(paper.positions, aware.positions);
  EXPECT_GT(paper.completed_tasks, 0);
  // Routes that go on past a pick-up or a drop-off (and PIBT's plan among the candidates and
  // timed routes, off here) are the differences; over 200 periods the onward routes past the pick-up complete more
  // (310 against 294 tasks, seed 1; both compared without those past the drop-off).
  config.candidates.onward_past_pickup = true;
  const SimulationResult onward = simulate(Plant::default_plant(), *exact, config);
  EXPECT_NE(paper.positions, onward.positions);
  config.iterations = 200;
  const SimulationResult longer_onward = simulate(Plant::default_plant(), *exact, config);
  config.candidates.onward_past_pickup = false;
  const SimulationResult longer_paper_like = simulate(Plant::default_plant(), *exact, config);
  EXPECT_GT(longer_onward.completed_tasks, longer_paper_like.completed_tasks);
}

// The two-way warehouse, on a shorter run than `bench deadlock`: 20 AGVs on the two-way warehouse never stall more
// than 10 periods, and do better than PIBT; the paper's objective jams there.
TEST(DeadlockAware, TheTwoWayWarehouseRunsWithoutLongStalls) {
  const Plant plant = Plant::load(std::filesystem::path(AGVROUTE_SOURCE_DIR) / "plants/warehouse-two-way.json");
  SimulationConfig config;
  config.iterations = 150;
  PibtController pibt;
  const SimulationResult baseline = simulate(plant, pibt, config);
  SolverOptions few_reads;
  few_reads.reads = 10;
  for (const char* name : {"exact", "sa-onehot"}) {
    auto solver = make_controller(name, few_reads);
    const SimulationResult result = simulate(plant, *solver, config);
    EXPECT_LE(result.max_stall_periods, 10) << name;
    EXPECT_EQ(result.collisions, 0) << name;
    EXPECT_GE(result.completed_tasks, baseline.completed_tasks) << name;
    EXPECT_GT(result.completed_tasks, 80) << name;
    const ReplayReport replay = replay_trace(plant, trace_json(result));
    EXPECT_TRUE(replay.errors.empty()) << name;
    EXPECT_EQ(replay.completed_tasks, result.completed_tasks) << name;
  }
  config.candidates.objective = Objective::paper;
  auto exact = make_controller("exact", {});
  EXPECT_GT(simulate(plant, *exact, config).max_stall_periods, 50);
}

}  // namespace
}  // namespace agvroute
