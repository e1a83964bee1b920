// The yield rule (control/policies/yield_rule.hpp): who gives way in a head-on meeting, how long
// the decision lasts, and what it asks of the problem.
#include <gtest/gtest.h>

#include "control/policies/yield_rule.hpp"
#include "control/tests/policy_test_support.hpp"
#include "testing/small_plants.hpp"

namespace agvroute {
namespace {

using testing::fleet_of;

constexpr int kHorizon = 3;

TrafficDecisions ranked(std::vector<double> ranks) {
  TrafficDecisions d(static_cast<int>(ranks.size()));
  d.rank = std::move(ranks);
  return d;
}

// Each clause decides only when the ones before it tie. (Inverting `si < sk` in gives_way, or
// dropping the corridor clause, fails this test: checked.)
TEST(YieldRule, PrecedenceCorridorThenSidingThenPriority) {
  // Outside a corridor gives way to inside, whatever the sidings and ranks.
  EXPECT_TRUE(YieldRule::gives_way(5, 1, /*ci=*/-1, /*ck=*/2, 0.9, 0.1));
  EXPECT_FALSE(YieldRule::gives_way(1, 5, /*ci=*/2, /*ck=*/-1, 0.1, 0.9));
  // Both in (or both out of) corridors: the nearer siding gives way, whatever the ranks.
  EXPECT_TRUE(YieldRule::gives_way(1, 3, -1, -1, 0.9, 0.1));
  EXPECT_FALSE(YieldRule::gives_way(3, 1, 4, 5, 0.1, 0.9));
  // Equal sidings: the lower priority gives way.
  EXPECT_TRUE(YieldRule::gives_way(2, 2, -1, -1, 0.1, 0.9));
  EXPECT_FALSE(YieldRule::gives_way(2, 2, -1, -1, 0.9, 0.1));
}

// Nose to nose in the corridor: A at 4 (the pocket 9 beside it) heads for 8, B at 5 heads for 0.
// A has a siding one arc away, B none that does not pass A: A gives way although it has the
// higher priority, B gets through. (Inverting the siding rule fails this test: checked.)
TEST(YieldRule, TheOneWithTheNearerSidingGivesWayAndMakesRoom) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  YieldRule rule(2, kHorizon);
  const FleetSnapshot fleet = fleet_of(plant, distances, {{4, 8}, {5, 0}});
  TrafficDecisions d = ranked({0.9, 0.1});
  rule.apply(fleet, d);
  EXPECT_EQ(rule.yielding_to(0), 1);
  EXPECT_EQ(rule.yielding_to(1), -1);
  EXPECT_TRUE(d.restrictions[0].give_way);
  EXPECT_FALSE(d.restrictions[1].give_way);
  EXPECT_EQ(d.restrictions[0].keep_clear, fleet.preferred_path(1));  // B's way to 0
  EXPECT_EQ(d.restrictions[0].pusher_node, plant.index_of(5));
  EXPECT_LT(d.rank[0], d.rank[1]);  // the yielder drops to the bottom of the order

  // The problem then sends A into the pocket: its goal routes stop before B's path, and the
  // siding route is its cheapest.
  const RoutingProblem problem = build_problem(plant, distances, testing::plan_states(fleet, d), CandidateOptions{});
  const auto& routes = problem.routes[0];
  const auto best = std::min_element(routes.begin(), routes.end(), [](auto& a, auto& b) { return a.cost < b.cost; });
  EXPECT_EQ(best->nodes, (std::vector<int>{4, 9}));
  for (const auto& route : routes) EXPECT_FALSE(testing::contains(route.nodes, 5));
}

// The decision is kept while the other still needs the way, and dropped after max_periods.
TEST(YieldRule, ADecisionLastsUntilThePassOrMaxPeriods) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  YieldRule rule(2, kHorizon, nullptr, /*max_periods=*/2);
  TrafficDecisions first = ranked({0.9, 0.1});
  rule.apply(fleet_of(plant, distances, {{4, 8}, {5, 0}}, 0), first);
  ASSERT_EQ(rule.yielding_to(0), 1);
  // A stepped into the pocket, B is next to it: A still yields (B's path runs past 9's neighbour 4).
  TrafficDecisions second = ranked({0.9, 0.1});
  rule.apply(fleet_of(plant, distances, {{9, 8}, {5, 0}}, 1), second);
  EXPECT_EQ(rule.yielding_to(0), 1);
  EXPECT_TRUE(second.restrictions[0].give_way);
  // Two periods on, the decision has expired.
  TrafficDecisions third = ranked({0.9, 0.1});
  rule.apply(fleet_of(plant, distances, {{9, 8}, {5, 0}}, 2), third);
  EXPECT_EQ(rule.yielding_to(0), -1);
  // And once B is past (at 3, heading for 0), A is free at once.
  YieldRule fresh(2, kHorizon);
  TrafficDecisions a = ranked({0.9, 0.1});
  fresh.apply(fleet_of(plant, distances, {{4, 8}, {5, 0}}, 0), a);
  TrafficDecisions b = ranked({0.9, 0.1});
  fresh.apply(fleet_of(plant, distances, {{9, 8}, {2, 0}}, 1), b);
  EXPECT_EQ(fresh.yielding_to(0), -1);
  EXPECT_FALSE(b.restrictions[0].give_way);
}

// An AGV someone wants to pass gets a way to keep clear (so a siding route), without giving way.
TEST(YieldRule, WhoeverIsPushedGetsASidingButKeepsItsWeight) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  YieldRule rule(2, kHorizon);
  // B at 4 is idle; A at 3 heads for 8 through B's node.
  const FleetSnapshot fleet = fleet_of(plant, distances, {{3, 8}, {4, -1}});
  TrafficDecisions d = ranked({0.5, 0.5});
  rule.apply(fleet, d);
  EXPECT_FALSE(d.restrictions[1].give_way);
  EXPECT_EQ(d.restrictions[1].keep_clear, fleet.preferred_path(0));
  EXPECT_EQ(d.restrictions[1].pusher_node, plant.index_of(3));
  EXPECT_TRUE(d.restrictions[0].keep_clear.empty());
}

}  // namespace
}  // namespace agvroute
