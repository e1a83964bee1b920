#pragma once
// The paper's controller: one optimisation per period (Haba, Ohzeki & Tanaka, Sci. Rep. 2022).
//
//   snapshot -> priority order -> traffic policies (control/policies/, deadlock-aware objective
//   only) -> route restrictions -> build_problem (routing/candidates.hpp) -> Solver -> plan;
//   a plan that breaks a constraint is replaced by the greedy plan in each conflict component
//   where it does (control/component_fallback.hpp; ControllerSetup::component_fallback = false:
//   in the whole period, as the paper), counted as a fallback;
//   -> the jam rescue (control/jam_rescue.hpp, deadlock-aware objective only): when an AGV has
//   stood too long, PIBT plans the period with the stuck AGVs first and everyone else keeping
//   the optimiser's plan unless pushed.
//
// The priority order, as in PIBT: the AGV that has been after its current goal longest goes
// first; fixed tie-breakers drawn from the seed.
//
// Rolling re-planning (ControllerSetup::replan_every = K < H; the simulator's default is K = 1
// up to 500 AGVs, effective_replan_every in control/controller.hpp): plan() still plans H steps
// but returns the first K, so the world asks again within the period; the k-th plan of a period
// solves with its own seed (derived from the period's) and is dumped as NNNNNN-k.json. The
// traffic policies count periods, not plans, so their rules mean the same for every K.
#include <memory>
#include <optional>
#include <vector>

#include "control/controller.hpp"
#include "control/jam_rescue.hpp"
#include "control/parking.hpp"
#include "control/pibt_suggestion.hpp"
#include "control/policies/corridor_map.hpp"

namespace agvroute {

class PeriodController final : public Controller {
 public:
  explicit PeriodController(std::unique_ptr<Solver> solver);
  std::string name() const override { return solver_->name(); }
  std::string objective() const override;
  int default_max_waits() const override;
  void start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup) override;
  PlannedMoves plan(const FleetSnapshot& fleet) override;

  // The period's problem inputs, policies applied (what plan() builds its problem from).
  std::vector<AgvPlanState> plan_states(const FleetSnapshot& fleet);

 private:
  std::vector<double> priority_ranks(const FleetSnapshot& fleet);
  void dump(const RoutingProblem& problem, int period, int replan) const;

  std::unique_ptr<Solver> solver_;
  const Plant* plant_ = nullptr;
  const DistanceTable* distances_ = nullptr;
  ControllerSetup setup_;
  std::optional<CorridorMap> corridors_;
  std::vector<std::unique_ptr<TrafficPolicy>> policies_;
  std::optional<JamRescue> rescue_;
  std::optional<PibtSuggestion> suggestion_;
  Parking parking_;
  std::vector<int> goal_since_, last_goal_;
  std::vector<std::uint64_t> tie_;
  int plan_period_ = -1, replan_ = 0;  // the period of the last plan, and which plan of it (0: the first)
};

}  // namespace agvroute
