#pragma once
// The seam between the world and what steers it. The world (control/simulator.hpp, or a real
// fleet) owns tasks, motion and measurement; every period it hands a controller a
// FleetSnapshot and executes the moves it gets back. A controller sees no tasks list, no trace
// and no metrics, only the snapshot.
//
//   PeriodController (control/period_controller.hpp): the paper's pipeline, one optimisation
//     per period: snapshot -> traffic policies -> route restrictions -> build_problem ->
//     Solver -> greedy fallback.
//   PibtController (control/pibt.hpp): PIBT, one step at a time on the plant.
//
// Controllers are made by name (make_controller): every solver name of the registry
// (solvers/solver.hpp) is a PeriodController with that solver, plus "pibt".
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "control/fleet_snapshot.hpp"
#include "control/traffic_policy.hpp"
#include "plant/plant.hpp"
#include "routing/candidates.hpp"
#include "solvers/solver.hpp"

namespace agvroute {

// How a controller is set up for a run.
struct ControllerSetup {
  int agvs = 0;
  std::uint64_t seed = 1;
  CandidateOptions candidates;    // the period's problem (horizon = steps per period)
  TrafficPolicyOptions traffic;   // the deadlock-aware objective's traffic policies
  std::filesystem::path dump_problems;  // PeriodController: write each period's problem here (empty: no)
  // PeriodController: return only this many steps of each plan, so that the world asks again
  // within the period (rolling re-planning; SimulationConfig::replan_every). 0: the whole period.
  int replan_every = 0;
  // PeriodController: a plan that breaks a constraint takes the greedy plan's routes only in the
  // conflict components where it does (control/component_fallback.hpp); false: in the whole
  // period, as the paper (SimulationConfig::component_fallback).
  bool component_fallback = true;
};

// What a controller returns: every AGV's next nodes (indices), the same number of steps for
// all (at least 1, at most the horizon), and what the world may want to record.
struct PlannedMoves {
  std::vector<std::vector<int>> nodes;  // [agv][step - 1]
  double solve_ms = 0;     // time spent planning (the solver, or PIBT's step)
  int problem_size = 0;    // candidate routes offered (0 when no problem was built)
  bool fallback = false;   // the solver's plan broke a constraint; the greedy plan was used (where it did)
  int fallback_components = 0;  // with ControllerSetup::component_fallback: the components that took greedy's routes
  bool hit_limit = false;  // the solver stopped on a time limit
  double gap = 0;          // its relative optimality gap then (SolveOutcome::gap)
  int steps() const { return nodes.empty() ? 0 : static_cast<int>(nodes.front().size()); }
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // The objective it pursues, as summary.json names it: "paper", "deadlock-aware" or "pibt".
  virtual std::string objective() const = 0;
  // Whether it plans by the candidate problem's objective (--objective); PIBT does not.
  virtual bool pursues_objective() const { return true; }
  // The waits put into every candidate route when CandidateOptions::max_waits is -1 (the
  // solver's default, SolverInfo::max_waits); 0 for controllers without candidate routes.
  virtual int default_max_waits() const { return 0; }
  // Called once before the first plan().
  virtual void start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup) = 0;
  virtual PlannedMoves plan(const FleetSnapshot& fleet) = 0;
};

// The waits put into candidate routes in a run of `controller`: --max-waits if given, else the
// controller's default; 0 under the paper's objective, whose routes are prefixes only.
inline int effective_max_waits(const CandidateOptions& options, const Controller& controller) {
  if (options.objective != Objective::deadlock_aware) return 0;
  return options.max_waits >= 0 ? options.max_waits : controller.default_max_waits();
}

// Rolling re-planning by default (SimulationConfig::replan_every = -1): a period-based
// controller plans again after every step for fleets of up to kReplanEveryStepUpTo AGVs, and
// once per period above, where three plans would no longer fit a one-second period on one core
// (a plan costs about 0.25 ms per AGV for exact and 0.35 ms for sa-onehot on the 15k-node grid,
// docs/bench/scale.md). Once per period under the paper's objective, and for PIBT, which plans
// each step anyway. An explicit --replan-every wins.
inline constexpr int kReplanEveryStepUpTo = 500;
inline int effective_replan_every(int replan_every, const CandidateOptions& options, int agvs,
                                  const Controller& controller) {
  if (replan_every >= 0) return replan_every;
  if (options.objective != Objective::deadlock_aware || !controller.pursues_objective()) return 0;
  return agvs <= kReplanEveryStepUpTo ? 1 : 0;
}

// A controller by name; InputError naming --solver for an unknown one.
std::unique_ptr<Controller> make_controller(const std::string& name, const SolverOptions& options);
std::vector<std::string> controller_names();  // sorted

}  // namespace agvroute
