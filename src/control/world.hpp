#pragma once
// The simulated floor (used by control/simulator.cpp): where every AGV is, its task, the faults
// that hit it, and the record of it all in a SimulationResult. The world executes plans step by
// step through the interlock (control/interlock.hpp), so what it executes is collision-free
// whatever the plan and the faults.
#include <deque>
#include <optional>
#include <vector>

#include "control/controller.hpp"
#include "control/deadlock.hpp"
#include "control/faults.hpp"
#include "control/progress_watch.hpp"
#include "control/simulator.hpp"
#include "control/task_assignment.hpp"
#include "control/tasks.hpp"

namespace agvroute {

class World {
 public:
  // `reserve_next_tasks`: a loaded AGV that can move, once its drop-off is within the horizon,
  // has its next task reserved from the task source (shown to the controller as
  // AgvStatus::after_dropoff) and takes it on arrival at its drop-off. A reservation is not in
  // the trace: the task is "assigned" when it is taken, and a
  // reservation held by an AGV that breaks down goes back to the source at once.
  World(const Plant& plant, const DistanceTable& distances, const SimulationConfig& config, SimulationResult& result,
        bool reserve_next_tasks = false);
  int size() const { return static_cast<int>(fleet_.size()); }

  // The fleet as the controller sees it at `time`: as it was `latency_steps` earlier.
  FleetSnapshot snapshot_for_planning(int period, int time) const;
  // Each AGV's goal now (node index, -1: none).
  std::vector<int> goals() const;
  // Every node an AGV's tasks still lead to: pick-ups and drop-offs of the tasks held and
  // reserved (node indices, repeats possible).
  std::vector<int> held_goals() const;
  // The fleet as it is now.
  FleetSnapshot snapshot(int period, int time) const;

  // Takes a plan made from `planned_from`: each AGV follows its planned path from where it is now.
  void follow(const FleetSnapshot& planned_from, const PlannedMoves& moves);
  // Step t (t >= 1): faults, the interlock, manual moves, arrivals and task hand-outs.
  void step(int t);

  void begin_period() { moved_.assign(size(), false); }
  // Stall counts and deadlocks at the end of a period; `goals` are the goals it began with.
  void end_period(int period, const std::vector<int>& goals);
  // After the last measured period (SimulationConfig::settle_periods): the counts of the run
  // (tasks, stalls, working rate, deadlocks detected) stop here; the deadlocks detected so far
  // are followed on until they are resolved.
  void end_measurement();
  // Whether a deadlock detected while measuring is still open.
  bool measured_deadlock_open() const { return deadlocks_.open_measured(); }
  void finish();

 private:
  struct AgvState {
    int node = 0;  // index
    std::optional<Task> task;
    bool loaded = false;
    int stall_periods = 0;
    std::vector<int> plan;  // planned path, from the node it was planned from
    int cursor = -1;        // its place on the plan, -1: off the plan (it waits)
    int unexplained_stall = 0;  // stalled periods no fault explains (FaultLog::max_stall_not_fault_bound)
    std::optional<Task> reserved;  // its next task, while it carries the load of this one
    int stall_not_next_to_fault = 0;  // FaultLog::max_stall_not_next_to_fault
    ProgressWatch progress;  // periods since it last came closer to its goal
  };
  bool broken_in_last_period(int agv) const;
  std::vector<bool> fault_bound(const FleetSnapshot& now, const std::vector<int>& waits_for) const;
  std::vector<bool> next_to_fault(const FleetSnapshot& now, const std::vector<int>& waits_for) const;
  std::vector<AgvStatus> status(int time) const;
  int goal_of(const AgvState& agv) const;
  std::vector<int> numbers_now() const;
  int wanted(const AgvState& agv) const;
  void manual_moves(int t, std::vector<bool>& jumped);
  void release_tasks(int t);
  void arrive(int t);
  void reserve(int t);
  bool within_reach(const AgvState& agv) const;
  void dispatch(int t, const std::vector<int>& free);
  void take(int t, int i, const Task& task);
  void swap_tasks(int t);
  // What the last task-swap pass left of each AGV on its way to a pick-up (control/task_swap.hpp:
  // its pairs need no look-up while it comes one arc closer each step). pickup -1: nothing known.
  struct SwapWatch {
    int node = 0, pickup = -1, distance = 0;
  };
  std::vector<SwapWatch> swap_watch_;

  const Plant& plant_;
  const DistanceTable& distances_;
  const SimulationConfig& config_;
  SimulationResult& result_;
  TaskSource tasks_;
  std::optional<TaskPool> pool_;  // TaskDispatch::assignment
  DeadlockTracker deadlocks_;
  FaultModel faults_;
  std::vector<AgvState> fleet_;
  std::deque<std::vector<AgvStatus>> history_;  // the last latency_steps + 1 states
  std::vector<bool> moved_;
  long moved_steps_ = 0;
  struct Measured {
    int completed_tasks, max_stall_periods, max_no_progress_periods;
    long moved_steps;
  };
  std::optional<Measured> measured_;  // the counts at end_measurement()
  int now_ = 0;
  bool reserve_next_tasks_ = false;
};

}  // namespace agvroute
