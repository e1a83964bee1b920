// Faults as obstacles (control/policies/fault_obstacles.hpp).
#include <gtest/gtest.h>

#include "control/policies/fault_obstacles.hpp"
#include "control/tests/policy_test_support.hpp"
#include "testing/small_plants.hpp"

namespace agvroute {
namespace {

using testing::closes;
using testing::contains;

FleetSnapshot corridor_fleet(const Plant& plant, const DistanceTable& distances, std::vector<int> broken_steps) {
  // AGV 0 at 6 heads for 8; AGV 1 at 2 heads for 8; AGV 2 stands at 7.
  std::vector<AgvStatus> agvs(3);
  agvs[0].node = plant.index_of(6), agvs[0].goal = plant.index_of(8);
  agvs[1].node = plant.index_of(2), agvs[1].goal = plant.index_of(8);
  agvs[2].node = plant.index_of(7), agvs[2].goal = plant.index_of(0);
  for (int i = 0; i < 3; ++i) agvs[i].broken_steps = broken_steps[i];
  return FleetSnapshot(plant, distances, 0, 0, agvs);
}

// A broken-down AGV stays put and its node is closed to the others for as long as it is down.
// (Dropping the closure or the immobile flag fails this test: checked.)
TEST(FaultObstacles, ABrokenDownAgvIsAnObstacle) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  TrafficDecisions d(3);
  FaultObstacles().apply(corridor_fleet(plant, distances, {0, 0, 40}), d);
  EXPECT_TRUE(d.restrictions[2].immobile);
  const int into = plant.arc_between(plant.index_of(6), plant.index_of(7));
  EXPECT_EQ(testing::surcharge_of(d.restrictions[0], into), 40);
  EXPECT_FALSE(closes(d.restrictions[2], into));
  // Nothing to do on a fault-free floor.
  TrafficDecisions clean(3);
  FaultObstacles().apply(corridor_fleet(plant, distances, {0, 0, 0}), clean);
  for (const auto& r : clean.restrictions) EXPECT_TRUE(r.empty());
}

// An AGV that cannot reach its goal past the obstacle must not wait on a junction (here node 4,
// the corridor's only node with three roads); one that can reach its goal may. (Dropping the
// rule fails this test: checked.)
TEST(FaultObstacles, WhoeverIsCutOffFromItsGoalKeepsOffTheJunctions) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  TrafficDecisions d(3);
  FaultObstacles().apply(corridor_fleet(plant, distances, {0, 0, 40}), d);
  EXPECT_TRUE(contains(d.restrictions[1].no_stop, plant.index_of(4)));  // 8 lies behind the broken AGV
  EXPECT_TRUE(contains(d.restrictions[0].no_stop, plant.index_of(4)));
  EXPECT_FALSE(contains(d.restrictions[2].no_stop, plant.index_of(4)));  // the broken one itself
  std::vector<AgvStatus> agvs(2);
  agvs[0].node = plant.index_of(2), agvs[0].goal = plant.index_of(0);  // goal on its side
  agvs[1].node = plant.index_of(7), agvs[1].broken_steps = 40;
  TrafficDecisions two(2);
  FaultObstacles().apply(FleetSnapshot(plant, distances, 0, 0, agvs), two);
  EXPECT_FALSE(contains(two.restrictions[0].no_stop, plant.index_of(4)));
}

}  // namespace
}  // namespace agvroute
