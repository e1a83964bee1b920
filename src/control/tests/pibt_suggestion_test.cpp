// PIBT's period plan as candidate paths (control/pibt_suggestion.hpp): a path goes on where the
// goal routes go on, past the drop-off to the reserved next pick-up.
#include <gtest/gtest.h>

#include "control/pibt_suggestion.hpp"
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
