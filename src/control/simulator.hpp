#pragma once
// The world: the fleet simulator. It owns the tasks and their dispatch (control/tasks.hpp),
// the AGVs' motion, the independent step checker (control/checker.hpp), the metrics and the
// trace. Every period it gives the controller (control/controller.hpp) a FleetSnapshot and
// executes the moves it returns, step by step, until the period's H steps are done (a
// controller may plan fewer steps at a time: PIBT plans one).
//
// Every period it also builds the wait-for graph and counts deadlocks (control/deadlock.hpp).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/controller.hpp"
#include "control/faults.hpp"
#include "control/tasks.hpp"
#include "plant/plant.hpp"
#include "routing/candidates.hpp"

namespace agvroute {

struct SimulationConfig {
  int agvs = 20;
  int iterations = 500;
  CandidateOptions candidates;      // the controller's problem; candidates.horizon = steps per period
  TrafficPolicyOptions traffic;     // the controller's traffic policies (deadlock-aware objective)
  FaultConfig faults;               // what goes wrong on the floor (control/faults.hpp); none by default
  std::uint64_t seed = 1;
  double speed_mps = 0.5;           // one 1 m arc per 1/speed seconds
  std::vector<int> start_nodes;     // node numbers (Node::id); empty = distinct nodes drawn from the seed
  std::optional<std::vector<Task>> tasks;  // empty = an endless list drawn from the seed
  std::filesystem::path dump_problems;     // empty = do not dump
  int deadlock_wait = 5;  // periods on a chain into a cycle or a parked AGV that make a deadlock
  TaskDispatch dispatch = TaskDispatch::automatic;  // control/tasks.hpp; simulate() settles automatic
  int dispatch_lookahead = 4;  // assignment: open tasks in the window beyond one per AGV asking
  // AGVs on their way to their pick-ups exchange tasks when that shortens both ways in sum
  // (control/task_swap.hpp). Unset (the default): on up to kFleetDispatchUpTo AGVs (a pass can
  // look at every pair of them). Never under the paper's objective, whose tasks go first come as
  // drawn. simulate() settles it (effective_task_swaps), and the summary says which.
  std::optional<bool> task_swaps;
  // After the `iterations` measured periods, run up to this many more, until every deadlock
  // detected in the measured ones is resolved (a run's end otherwise cuts off the deadlocks
  // of its last periods). Tasks, stalls, working rate and deadlocks detected count the
  // measured periods only; collisions, fallbacks, solve times, positions and events cover
  // the settling periods too. 0: none.
  int settle_periods = 0;
  // Rolling re-planning: the world executes this many steps of each plan, then the controller
  // plans again from a fresh snapshot, still H steps ahead. 0: the whole period, one plan per
  // period as in the paper. -1 (the default): every step up to 500 AGVs, else once per period
  // (effective_replan_every, control/controller.hpp). A period stays H steps for every count
  // (stalls, deadlocks, the rescue); only the plans come more often. PIBT plans one step at a
  // time anyway.
  int replan_every = -1;
  // A plan that breaks a constraint takes the greedy plan's routes only in the conflict
  // components where it does (control/component_fallback.hpp; the default); false: the greedy
  // plan for the whole period, as the paper (its experiments set false).
  bool component_fallback = true;
};

// The dispatch that sees the fleet, by default under the deadlock-aware objective for fleets up
// to this many AGVs: tasks by assignment (TaskDispatch::automatic) and task swaps (task_swaps
// unset). Above it, first come and no swaps unless asked for: the assignment needs every
// pick-up's distance row and a swap pass can look at every pair of AGVs.
constexpr int kFleetDispatchUpTo = 2000;
bool effective_task_swaps(const SimulationConfig& config);
TaskDispatch effective_dispatch(const SimulationConfig& config);

struct DeadlockMark {
  int period = 0;
  std::vector<int> agvs;  // AGVs deadlocked in that period
};

struct Event {
  int t = 0, agv = 0;
  std::string type;  // assigned | picked_up | completed | released (handed back by a broken-down AGV)
  int task = 0;
};

struct SimulationResult {
  std::string solver;
  std::string objective;  // the controller's: paper, deadlock-aware or pibt
  SimulationConfig config;
  int completed_tasks = 0;
  double working_rate = 0;
  int collisions = 0;
  int fallbacks = 0;            // periods whose solver plan broke a constraint
  int fallback_components = 0;  // with component_fallback: conflict components that took greedy's routes
  int task_swaps = 0;        // exchanges made by SimulationConfig::task_swaps
  int limit_hits = 0;        // periods where the solver stopped on a time limit
  double worst_gap = 0;      // the largest relative optimality gap left by such a stop
  int max_stall_periods = 0;
  // The longest an AGV with a task went without coming closer to its goal (it may have moved:
  // a livelock; control/progress_watch.hpp). Not counted while it is broken down.
  int max_no_progress_periods = 0;
  int deadlocks_detected = 0;
  int deadlocks_resolved = 0;
  int oldest_open_deadlock = 0;  // periods the oldest deadlock still open at the end has lasted (0: none)
  std::vector<DeadlockMark> deadlock_periods;
  std::vector<double> solve_ms;   // per period
  std::vector<int> problem_sizes; // candidate routes per period
  std::vector<std::vector<int>> positions;  // node numbers (Node::id), t = 0 .. iterations * horizon
  std::shared_ptr<const NodeIdTable> node_ids;  // number -> id for string-id plants, else null
  std::vector<Task> tasks_used;
  std::vector<Event> events;  // assigned | picked_up | completed | released
  FaultLog faults;
  // With faults on: summary.json's and trace.json's "faults" objects (null otherwise).
  nlohmann::json faults_summary, faults_trace;
};

using ProgressCallback = std::function<void(int period_done, int periods, int completed_tasks)>;

// Draws `count` distinct start nodes, or checks the given ones (InputError on bad input).
std::vector<int> choose_start_nodes(const Plant& plant, const SimulationConfig& config);

SimulationResult simulate(const Plant& plant, Controller& controller, const SimulationConfig& config,
                          const ProgressCallback& progress = {});

// Every period's problem of a run under the greedy controller: the problems the experiments
// and benchmarks measure solvers on (one a period, unless config.replan_every asks for more).
std::vector<RoutingProblem> record_greedy_problems(const Plant& plant, const SimulationConfig& config);

// summary.json and trace.json (formats in README.md). summary.json adds "objective",
// "deadlocks_detected" and "deadlocks_resolved"; trace.json adds "deadlock_periods":
// [{"period", "t" (first step of the period), "agvs": [...]}], which replay ignores.
nlohmann::json summary_json(const SimulationResult& result);
nlohmann::json trace_json(const SimulationResult& result);

}  // namespace agvroute
