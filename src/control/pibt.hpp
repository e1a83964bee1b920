#pragma once
// PIBT, priority inheritance with backtracking: Okumura, Machida, Défago & Tamura,
// "Priority inheritance with backtracking for iterative multi-agent path finding",
// Artificial Intelligence 310 (2022). Written from the paper, as agvroute's lifelong-MAPF
// baseline: a Controller (control/controller.hpp) that plans one step at a time.
//
// Every step, agents are taken in descending priority (steps since their goal last changed,
// plus a fixed tie-breaker in [0, 1)). An agent tries its out-neighbours and its own node in
// ascending distance to its goal; it may take a node nobody has taken for the next step and
// that is not where the agent pushing it stands now (no swaps). If an agent that has not
// planned yet stands on that node, it inherits the priority and must move away first; if it
// cannot, the pusher backtracks to its next choice. An agent that finds nothing stays.
//
// This is our occupancy model (control/checker.hpp) exactly: one AGV per node after every
// step, no two AGVs on one road segment in a step (a swap on a two-way road is the only way
// that can happen, and PIBT forbids it), and following an AGV into the node it is leaving
// in the same step is allowed — as in PIBT, and as in our claims. Rotations of three or more
// AGVs around a cycle are allowed by both. Roads are directed: an agent's choices are the
// heads of its out-arcs.
#include <cstdint>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "plant/plant.hpp"

namespace agvroute {

// What another planner may add to a PIBT step (control/jam_rescue.hpp): per agent, a node it
// tries first if it is a neighbour or its own node (-1: none), and a bonus added to its
// priority. Without hints a step is plain PIBT.
struct PibtHints {
  const std::vector<int>* first_choice = nullptr;
  const std::vector<double>* priority_bonus = nullptr;
};

class PibtController final : public Controller {
 public:
  std::string name() const override { return "pibt"; }
  std::string objective() const override { return "pibt"; }
  bool pursues_objective() const override { return false; }
  void start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup) override;
  // One step: every AGV's next node.
  PlannedMoves plan(const FleetSnapshot& fleet) override;

  // Next node of every agent. `at`: node indices; `goals`: station node indices, or -1 for
  // an agent without a task (it prefers to stay, but can be pushed away).
  std::vector<int> step(const std::vector<int>& at, const std::vector<int>& goals, const PibtHints& hints = {});
  // Takes the snapshot's broken-down AGVs and blocked resources into the following steps
  // (plan() does it itself; a caller of step() calls it first).
  void observe_faults(const FleetSnapshot& fleet);
  // A step planned elsewhere: the priorities and the step count move on as step() moves them
  // (goals: as step() takes them), so that later steps break ties as PIBT's own run would.
  void skip_step(const std::vector<int>& goals);

 private:
  bool plan_agent(int agent, int pusher);
  void observe_goals(const std::vector<int>& goals);

  const Plant* plant_ = nullptr;
  const DistanceTable* distances_ = nullptr;
  std::uint64_t seed_ = 0;
  std::uint64_t steps_ = 0;
  std::vector<double> tie_breaker_;
  std::vector<long> elapsed_;
  std::vector<int> last_goal_;
  // Per step.
  const std::vector<int>* at_ = nullptr;
  const std::vector<int>* goals_ = nullptr;
  PibtHints hints_;
  std::vector<int> next_, standing_now_, taken_next_;
  // Faults (control/faults.hpp): broken-down agents stay and cannot be pushed; blocked nodes
  // and segments are not entered.
  std::vector<bool> frozen_, blocked_node_, blocked_segment_;
  // Nodes the faults cut off from the rest of the plant (control/fault_traps.hpp); entered only
  // by an agent whose goal is there (TrafficPolicyOptions::fault_traps).
  bool keep_out_of_traps_ = true;
  std::vector<bool> trapped_;
  std::vector<int> frozen_at_;
  bool reachable_past_faults(int from, int goal) const;
  std::vector<std::uint64_t> node_tie_;
};

}  // namespace agvroute
