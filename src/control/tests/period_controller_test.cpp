// The period controller's own rules: the priority order and the facts it hands the problem.
#include <gtest/gtest.h>

#include "control/period_controller.hpp"
#include "control/tests/policy_test_support.hpp"
#include "testing/small_plants.hpp"

namespace agvroute {
namespace {

using testing::fleet_of;

ControllerSetup setup_for(int agvs) {
  ControllerSetup setup;
  setup.agvs = agvs;
  return setup;
}

// Whoever has been after its current goal longest goes first (PIBT's order). (Reversing the
// order fails this test: checked.)
TEST(PeriodController, TheLongestWaitingGoalRanksHighest) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  PeriodController controller(make_solver("greedy", {}));
  ControllerSetup setup = setup_for(2);
  setup.traffic.sidings = false;  // the two meet in the corridor: the yield rule would reorder them
  controller.start(plant, distances, setup);
  controller.plan_states(fleet_of(plant, distances, {{1, 8}, {7, -1}}, 0));
  // Period 1: AGV 1 gets a goal; AGV 0 has had its goal since period 0.
  const auto states = controller.plan_states(fleet_of(plant, distances, {{2, 8}, {7, 0}}, 1));
  EXPECT_GT(states[0].rank, states[1].rank);
}

// An AGV whose preferred next node is taken is blocked; an idle AGV on someone's preferred next
// node is in the way (both get evasion routes). (Dropping either fact fails this test: checked.)
TEST(PeriodController, BlockedAndInTheWay) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  PeriodController controller(make_solver("greedy", {}));
  ControllerSetup setup = setup_for(3);
  setup.traffic.sidings = false;
  setup.traffic.traffic_blocks = false;
  controller.start(plant, distances, setup);
  const auto states = controller.plan_states(fleet_of(plant, distances, {{3, 8}, {4, -1}, {0, 8}}));
  EXPECT_TRUE(states[0].blocked);
  EXPECT_TRUE(states[1].in_the_way);
  EXPECT_FALSE(states[1].blocked);
  EXPECT_FALSE(states[2].blocked);
  EXPECT_FALSE(states[2].in_the_way);
  EXPECT_EQ(states[0].after_goal, 0);
}

}  // namespace
}  // namespace agvroute
