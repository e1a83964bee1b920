// PIBT's period plan as candidate paths (control/pibt_suggestion.hpp): a path goes on where the
// goal routes go on, past the drop-off to the reserved next pick-up.
#include <gtest/gtest.h>

#include "control/controller.hpp"
#include "control/pibt_suggestion.hpp"
#include "control/simulator.hpp"
#include "testing/small_plants.hpp"

using namespace agvroute;

TEST(PibtSuggestion, GoesOnPastTheDropOffToTheReservedPickUp) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  ControllerSetup setup;
  setup.agvs = 1;
  PibtSuggestion suggestion;
  suggestion.start(plant, distances, setup);
  std::vector<AgvStatus> status(1);
  status[0].node = plant.index_of(1);
  status[0].goal = plant.index_of(0);  // its drop-off
  status[0].loaded = true;
  const int n1 = plant.index_of(1), n0 = plant.index_of(0), n2 = plant.index_of(2);
  {
    const FleetSnapshot fleet(plant, distances, 0, 0, status);
    EXPECT_EQ(suggestion.paths(fleet, 3)[0], (std::vector<int>{n1, n0}));  // nothing reserved: cut there
  }
  status[0].after_dropoff = plant.index_of(8);
  const FleetSnapshot fleet(plant, distances, 0, 0, status);
  EXPECT_EQ(suggestion.paths(fleet, 3)[0], (std::vector<int>{n1, n0, n1, n2}));
}

// The tie cost (CandidateOptions::suggestion_tie_cost) sends every tie between plans to PIBT's,
// so solvers that find the period's optimum drive the same run: exact and sa-onehot on a
// generated sorting centre, position for position. (Without it the two runs part at step 65:
// checked.)
TEST(PibtSuggestion, TieCostMakesExactAndSaOnehotDriveTheSameRun) {
  const Plant plant = testkit::generated("sorting", 6, 6, 1);
  SimulationConfig config;
  config.agvs = 10;
  config.iterations = 100;
  config.seed = 2;
  config.candidates.suggestion_tie_cost = 1e-4;
  SolverOptions options;
  options.reads = 20;
  auto exact = make_controller("exact", options);
  auto sa = make_controller("sa-onehot", options);
  const SimulationResult by_exact = simulate(plant, *exact, config);
  const SimulationResult by_sa = simulate(plant, *sa, config);
  EXPECT_GT(by_exact.completed_tasks, 50);
  EXPECT_EQ(by_exact.completed_tasks, by_sa.completed_tasks);
  EXPECT_EQ(by_exact.positions, by_sa.positions);
}

namespace {

// PIBT's own run, with the suggestion asked at every step beside it: counts the steps where
// an AGV's suggested next node is not where PIBT sends it.
class PibtBesideItsSuggestion final : public Controller {
 public:
  std::string name() const override { return "pibt"; }
  std::string objective() const override { return "pibt"; }
  bool pursues_objective() const override { return false; }
  void start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup) override {
    pibt_.start(plant, distances, setup);
    suggestion_.start(plant, distances, setup);
  }
  PlannedMoves plan(const FleetSnapshot& fleet) override {
    const std::vector<std::vector<int>> paths = suggestion_.paths(fleet, 3);
    PlannedMoves moves = pibt_.plan(fleet);
    for (int i = 0; i < fleet.size(); ++i) {
      const int suggested = paths[i].size() >= 2 ? paths[i][1] : paths[i][0];
      mismatches += suggested != moves.nodes[i].front();
      ++compared;
    }
    return moves;
  }
  int mismatches = 0, compared = 0;

 private:
  PibtController pibt_;
  PibtSuggestion suggestion_;
};

}  // namespace

// The suggestion is PIBT's own plan: asked at every step of PIBT's run, its first step is
// where PIBT goes, for every AGV at every step (its priorities and tie-breaks follow the clock;
// run on the look-ahead's clock instead, they disagreed in 105 of the 3,600 moves: checked).
TEST(PibtSuggestion, FirstStepIsWherePibtsOwnRunGoes) {
  const Plant plant = testkit::generated("sorting", 6, 6, 1);
  SimulationConfig config;
  config.agvs = 20;
  config.iterations = 60;
  PibtBesideItsSuggestion controller;
  const SimulationResult result = simulate(plant, controller, config);
  EXPECT_GT(result.completed_tasks, 20);
  EXPECT_EQ(controller.compared, 20 * 60 * config.candidates.horizon);
  EXPECT_EQ(controller.mismatches, 0);
}
