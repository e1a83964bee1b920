#pragma once
// The fleet simulator: every period it asks the controller's solver for one route per AGV,
// refuses any plan that breaks a constraint (the greedy plan is executed instead and counted
// as a fallback), moves the AGVs step by step, hands out tasks, and checks each executed
// step independently (control/checker.hpp).
//
// Tasks are (pick-up, drop-off) station pairs. An AGV without a task takes the next one from
// the shared list; at its pick-up it loads, at its drop-off the task is complete (no dwell).
//
// Every period it also builds the wait-for graph and counts deadlocks (control/deadlock.hpp).
// Under Objective::deadlock_aware (the default) it runs the traffic blocks and the yield rule
// and feeds each AGV's stall count, priority rank and blocked flag into the problem
// (routing/candidates.hpp); Objective::paper builds the paper's plain problem.
// A PibtSolver (control/pibt.hpp) is run step by step on the plant
// instead of through a RoutingProblem.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plant/plant.hpp"
#include "routing/candidates.hpp"
#include "solvers/solver.hpp"

namespace agvroute {

struct Task {
  int id = 0;
  int pickup = 0, dropoff = 0;  // node numbers (Node::id)
};

// Task file (JSON): {"tasks": [{"pickup": 3, "dropoff": 17}, ...]} or a bare list of such
// objects; "id" is optional (defaults to the position in the list). Pick-up and drop-off are
// node ids as in the plant (integers or strings); both must be stations.
std::vector<Task> load_tasks(const std::filesystem::path& path, const Plant& plant);

struct SimulationConfig {
  int agvs = 20;
  int iterations = 500;
  CandidateOptions candidates;
  std::uint64_t seed = 1;
  double speed_mps = 0.5;           // one 1 m arc per 1/speed seconds
  std::vector<int> start_nodes;     // node numbers (Node::id); empty = distinct nodes drawn from the seed
  std::optional<std::vector<Task>> tasks;  // empty = an endless list drawn from the seed
  std::filesystem::path dump_problems;     // empty = do not dump
  int deadlock_wait = 5;  // periods on a chain into a cycle or a parked AGV that make a deadlock
};

struct DeadlockMark {
  int period = 0;
  std::vector<int> agvs;  // AGVs deadlocked in that period
};

struct Event {
  int t = 0, agv = 0;
  std::string type;  // assigned | picked_up | completed
  int task = 0;
};

struct SimulationResult {
  std::string solver;
  SimulationConfig config;
  int completed_tasks = 0;
  double working_rate = 0;
  int collisions = 0;
  int fallbacks = 0;
  int limit_hits = 0;        // periods where the solver stopped on a time limit
  int max_stall_periods = 0;
  int deadlocks_detected = 0;
  int deadlocks_resolved = 0;
  std::vector<DeadlockMark> deadlock_periods;
  std::vector<double> solve_ms;   // per period
  std::vector<int> problem_sizes; // candidate routes per period
  std::vector<std::vector<int>> positions;  // node numbers (Node::id), t = 0 .. iterations * horizon
  std::shared_ptr<const NodeIdTable> node_ids;  // number -> id for string-id plants, else null
  std::vector<Task> tasks_used;
  std::vector<Event> events;
};

using ProgressCallback = std::function<void(int period_done, int periods, int completed_tasks)>;

// Draws `count` distinct start nodes, or checks the given ones (InputError on bad input).
std::vector<int> choose_start_nodes(const Plant& plant, const SimulationConfig& config);

SimulationResult simulate(const Plant& plant, Solver& solver, const SimulationConfig& config,
                          const ProgressCallback& progress = {});

// Every period's problem of a run under the greedy controller: the problems the experiments
// and benchmarks measure solvers on.
std::vector<RoutingProblem> record_greedy_problems(const Plant& plant, const SimulationConfig& config);

// summary.json and trace.json (formats in README.md). summary.json adds "objective",
// "deadlocks_detected" and "deadlocks_resolved"; trace.json adds "deadlock_periods":
// [{"period", "t" (first step of the period), "agvs": [...]}], which replay ignores.
nlohmann::json summary_json(const SimulationResult& result);
nlohmann::json trace_json(const SimulationResult& result);

}  // namespace agvroute
