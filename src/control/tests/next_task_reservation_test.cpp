// Routes past the drop-off (CandidateOptions::onward_past_dropoff, control/world.hpp): a loaded
// AGV has its next task reserved and goes on towards its pick-up in the period it drops off,
// instead of standing out the period at the drop-off. Each test fails when the part is off.
#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "control/checker.hpp"
#include "control/controller.hpp"
#include "control/simulator.hpp"
#include "plant/plant.hpp"

namespace agvroute {
namespace {

SimulationConfig config_with(bool onward_past_dropoff, int iterations) {
  SimulationConfig config;
  config.iterations = iterations;
  config.candidates.onward_past_dropoff = onward_past_dropoff;
  // Prefixes only, as when the gain below was pinned: with exact's timed routes
  // (routing/wait_variants.hpp) 100 periods are too few to tell (148 against 153 tasks); over
  // 500 periods they show it too (815 and 808 against 796 and 780, seeds 1 and 2).
  config.candidates.max_waits = 0;
  config.replan_every = 0;  // once per period: with a plan every step no AGV stands out a period's rest
  return config;
}

// Completions before a period's last step, and those among them after which the AGV moved on
// in the next step of the same period.
std::pair<int, int> mid_period_completions(const SimulationResult& result) {
  const int horizon = result.config.candidates.horizon;
  int mid = 0, moved_on = 0;
  for (const Event& e : result.events) {
    if (e.type != "completed" || e.t % horizon == 0 || e.t + 1 >= static_cast<int>(result.positions.size())) continue;
    ++mid;
    moved_on += result.positions[e.t + 1][e.agv] != result.positions[e.t][e.agv];
  }
  return {mid, moved_on};
}

void expect_replays_clean(const Plant& plant, const SimulationResult& result, const std::string& label) {
  EXPECT_EQ(result.collisions, 0) << label;
  const ReplayReport replay = replay_trace(plant, nlohmann::json::parse(trace_json(result).dump()));
  EXPECT_TRUE(replay.errors.empty()) << label << ": " << (replay.errors.empty() ? "" : replay.errors.front());
  EXPECT_EQ(replay.collisions, 0) << label;
  EXPECT_EQ(replay.completed_tasks, result.completed_tasks) << label;
}

// On the default plant, exact: with the reservation an AGV that drops off mid-period drives on
// in the next step in most cases; without it, never (its routes end at the drop-off).
TEST(NextTaskReservation, AnAgvThatDropsOffMidPeriodDrivesOn) {
  const Plant plant = Plant::default_plant();
  auto exact = make_controller("exact", {});
  const SimulationResult on = simulate(plant, *exact, config_with(true, 100));
  const SimulationResult off = simulate(plant, *exact, config_with(false, 100));
  const auto [mid_on, moved_on] = mid_period_completions(on);
  const auto [mid_off, moved_off] = mid_period_completions(off);
  ASSERT_GT(mid_on, 20);
  ASSERT_GT(mid_off, 20);
  EXPECT_EQ(moved_off, 0);
  EXPECT_GT(moved_on, mid_on / 2);
  EXPECT_GT(on.completed_tasks, off.completed_tasks);
  expect_replays_clean(plant, on, "on");
  expect_replays_clean(plant, off, "off");
}

// The paper's problem and PIBT take their tasks on arrival whatever the flag says: same runs.
TEST(NextTaskReservation, ThePapersObjectiveAndPibtAreUnchanged) {
  const Plant plant = Plant::default_plant();
  for (const char* name : {"exact", "pibt"}) {
    auto controller = make_controller(name, {});
    SimulationConfig on = config_with(true, 60), off = config_with(false, 60);
    if (std::string(name) == "exact") on.candidates.objective = off.candidates.objective = Objective::paper;
    EXPECT_EQ(trace_json(simulate(plant, *controller, on)).dump(), trace_json(simulate(plant, *controller, off)).dump())
        << name;
  }
}

// A file task list is done in full, each task once, also when an AGV holding a reservation
// breaks down: its reservation goes back to the list and another AGV takes it.
TEST(NextTaskReservation, AReservationOfABrokenDownAgvIsNotLost) {
  const Plant plant = Plant::default_plant();
  auto greedy = make_controller("greedy", {});
  SimulationConfig config = config_with(true, 200);
  config.agvs = 8;
  std::vector<Task> tasks;
  const auto& stations = plant.stations();
  for (int k = 0; k < 40; ++k)
    tasks.push_back({k, plant.node(stations[(3 * k) % stations.size()]).id,
                     plant.node(stations[(3 * k + 1 + k % 5) % stations.size()]).id});
  config.tasks = tasks;
  // Find an AGV that picks up a task with the reservations on, and break it down right after.
  const SimulationResult clean = simulate(plant, *greedy, config);
  ASSERT_EQ(clean.completed_tasks, 40);
  const auto pickup = std::find_if(clean.events.begin(), clean.events.end(), [](const Event& e) {
    return e.type == "picked_up" && e.t > 0;
  });
  ASSERT_NE(pickup, clean.events.end());
  config.faults.scheduled_breakdowns.push_back({pickup->t + 2, pickup->agv, 150});
  const SimulationResult broken = simulate(plant, *greedy, config);
  expect_replays_clean(plant, broken, "broken down");
  std::map<int, int> completed;
  for (const Event& e : broken.events)
    if (e.type == "completed") ++completed[e.task];
  EXPECT_EQ(static_cast<int>(completed.size()), 40);
  for (const auto& [task, times] : completed) EXPECT_EQ(times, 1) << "task " << task;
  // The AGV was reserved a task before it broke down, and that task went to another AGV.
  const auto assigned_to = [&](const SimulationResult& r, int task) {
    for (const Event& e : r.events)
      if (e.type == "assigned" && e.task == task) return e.agv;
    return -1;
  };
  bool moved_elsewhere = false;
  for (const Event& e : clean.events)
    if (e.type == "assigned" && e.agv == pickup->agv && e.t > pickup->t) {
      moved_elsewhere = assigned_to(broken, e.task) != pickup->agv;
      break;
    }
  EXPECT_TRUE(moved_elsewhere);
}

// Wraps a controller and records, for every reservation, how far the AGV still was from its
// drop-off when the controller first saw it (AgvStatus::after_dropoff appearing).
class ReservationWatch final : public Controller {
 public:
  explicit ReservationWatch(std::unique_ptr<Controller> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  std::string objective() const override { return inner_->objective(); }
  int default_max_waits() const override { return inner_->default_max_waits(); }
  void start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup) override {
    seen_.assign(setup.agvs, -1);
    inner_->start(plant, distances, setup);
  }
  PlannedMoves plan(const FleetSnapshot& fleet) override {
    for (int i = 0; i < fleet.size(); ++i) {
      const AgvStatus& agv = fleet.agv(i);
      if (agv.after_dropoff >= 0 && seen_[i] < 0) {  // a reservation the controller sees for the first time
        farthest = std::max(farthest, fleet.distances().distance(agv.node, agv.goal));
        ++reservations;
      }
      seen_[i] = agv.after_dropoff;
    }
    return inner_->plan(fleet);
  }
  int farthest = -1, reservations = 0;

 private:
  std::unique_ptr<Controller> inner_;
  std::vector<int> seen_;
};

// A loaded AGV asks for its next task only once its drop-off is within the horizon (the
// period's routes can reach past it no sooner), so tasks go out in about the order the AGVs
// become free. With reservations at the pick-up (the rule before) AGVs are seen reserved
// 10 and more arcs before their drop-offs on this plant.
TEST(NextTaskReservation, ALoadedAgvReservesOnlyWithinReachOfItsDropOff) {
  const Plant plant = Plant::default_plant();
  for (const char* name : {"greedy", "exact"}) {
    ReservationWatch watch(make_controller(name, {}));
    SimulationConfig config = config_with(true, 60);
    config.replan_every = 1;  // a fresh snapshot after every step, so each reservation is seen as it is made
    const SimulationResult result = simulate(plant, watch, config);
    EXPECT_GT(watch.reservations, 50) << name;
    EXPECT_GE(watch.farthest, 1) << name;
    EXPECT_LE(watch.farthest, config.candidates.horizon) << name;
    EXPECT_EQ(result.collisions, 0) << name;
  }
}

// The repo's two-way plants and the seeded endless task list: every run replays clean.
TEST(NextTaskReservation, TracesOnTheTwoWayPlantsReplayClean) {
  for (const char* file : {"warehouse-two-way.json", "mixed.json"}) {
    const Plant plant = Plant::load(std::filesystem::path(AGVROUTE_SOURCE_DIR) / "plants" / file);
    for (const char* name : {"greedy", "exact", "sa-onehot"}) {
      SolverOptions options;
      options.reads = 4;
      auto controller = make_controller(name, options);
      expect_replays_clean(plant, simulate(plant, *controller, config_with(true, 60)), std::string(file) + " " + name);
    }
  }
}

}  // namespace
}  // namespace agvroute
