// The deadlock-aware problem's rules in build_problem (routing/candidates.hpp): what route
// restrictions do to the candidate routes and their costs, evasion routes and sidings. Each test
// names the rule it pins; each was checked to fail with its rule switched off or inverted.
#include <algorithm>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "routing/candidates.hpp"
#include "testing/small_plants.hpp"

namespace agvroute {
namespace {

bool contains(const std::vector<int>& values, int value) {
  return std::find(values.begin(), values.end(), value) != values.end();
}

AgvPlanState at(const Plant& plant, int node, int goal) {
  AgvPlanState s;
  s.node = plant.index_of(node);
  s.goal = goal >= 0 ? plant.index_of(goal) : -1;
  return s;
}

const CandidateRoute* route_to(const std::vector<CandidateRoute>& group, std::vector<int> nodes) {
  for (const CandidateRoute& route : group)
    if (route.nodes == nodes) return &route;
  return nullptr;
}

// siding_path: the nearest node off the path to keep clear, never through the node to avoid.
// (Dropping the `avoid` check fails this test: checked.)
TEST(SidingPath, NearestNodeOffThePathNeverThroughThePusher) {
  const Plant plant = testkit::corridor_with_pocket();
  auto idx = [&](std::vector<int> ids) {
    for (int& v : ids) v = plant.index_of(v);
    return ids;
  };
  // At 4, letting an AGV at 3 through to 8: the pocket.
  EXPECT_EQ(siding_path(plant, plant.index_of(4), plant.index_of(3), idx({3, 4, 5, 6, 7, 8}), 12), idx({4, 9}));
  // At 5, letting an AGV at 4 through to 6: on past 6 to 7, not back through 4 to the pocket.
  EXPECT_EQ(siding_path(plant, plant.index_of(5), plant.index_of(4), idx({4, 5, 6}), 12), idx({5, 6, 7}));
  // Out of reach: none.
  EXPECT_TRUE(siding_path(plant, plant.index_of(5), plant.index_of(4), idx({4, 5, 6}), 1).empty());
}

// Evasion routes: a blocked AGV near a two-way road also gets routes that leave by its other
// arcs, with their honest d*. (Switching evasion_routes off, or offering them to AGVs that are
// not blocked, fails this test: checked.)
TEST(EvasionRoutes, ABlockedAgvCanBackUpOrStepAside) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  std::vector<AgvPlanState> fleet{at(plant, 4, 8), at(plant, 5, -1)};
  fleet[0].blocked = true;
  const RoutingProblem problem = build_problem(plant, distances, fleet, CandidateOptions{});
  const CandidateRoute* back = route_to(problem.routes[0], {4, 3, 2, 1});
  const CandidateRoute* aside = route_to(problem.routes[0], {4, 9});
  ASSERT_NE(back, nullptr);
  ASSERT_NE(aside, nullptr);
  EXPECT_EQ(back->cost, 7);   // d* from 1 to 8
  EXPECT_EQ(aside->cost, 5);  // d* from 9 to 8
  // Not blocked, not stalled: only the way to the goal.
  fleet[0].blocked = false;
  const RoutingProblem calm = build_problem(plant, distances, fleet, CandidateOptions{});
  EXPECT_EQ(route_to(calm.routes[0], {4, 3}), nullptr);
  EXPECT_EQ(route_to(calm.routes[0], {4, 9}), nullptr);
  // An idle AGV in the way gets them too, and pays only idle_move_cost per arc.
  std::vector<AgvPlanState> idle{at(plant, 3, 8), at(plant, 4, -1)};
  idle[1].in_the_way = true;
  const RoutingProblem pushed = build_problem(plant, distances, idle, CandidateOptions{});
  const CandidateRoute* pocket = route_to(pushed.routes[1], {4, 9});
  ASSERT_NE(pocket, nullptr);
  EXPECT_EQ(pocket->cost, CandidateOptions{}.idle_move_cost);
}

// Closed arcs: no route takes one (it is cut before), and d* prices it in.
TEST(RouteRestrictions, ClosedArcsCutRoutesAndCostTheirSurcharge) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  std::vector<AgvPlanState> fleet{at(plant, 2, 8)};
  const int arc = plant.arc_between(plant.index_of(3), plant.index_of(4));
  fleet[0].restrictions.closed_arcs = {{arc, 10}};
  const RoutingProblem problem = build_problem(plant, distances, fleet, CandidateOptions{});
  for (const CandidateRoute& route : problem.routes[0]) EXPECT_FALSE(contains(route.nodes, 4));
  // Stay put at 2: 6 arcs to 8 plus the surcharge; one step to 3: 5 + 10. Costs are then
  // shifted so the cheapest route costs 0.
  const CandidateRoute* stay = route_to(problem.routes[0], {2});
  const CandidateRoute* step = route_to(problem.routes[0], {2, 3});
  ASSERT_NE(stay, nullptr);
  ASSERT_NE(step, nullptr);
  EXPECT_EQ(stay->cost - step->cost, 1);
  EXPECT_EQ(std::min(stay->cost, step->cost), 0);
  // The paper's objective ignores restrictions.
  CandidateOptions paper;
  paper.objective = Objective::paper;
  const RoutingProblem plain = build_problem(plant, distances, fleet, paper);
  EXPECT_NE(route_to(plain.routes[0], {2, 3, 4}), nullptr);
}

// No-stop nodes: no route ends on one, and waiting on one costs more than any way round, even
// for an idle AGV whose moves cost idle_move_cost each. (Removing the waiting cost fails this
// test: checked.)
TEST(RouteRestrictions, NoStopNodesAreNeverAnEndAndWaitingOnOneIsWorst) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  for (int goal : {0, -1}) {
    std::vector<AgvPlanState> fleet{at(plant, 4, goal)};
    fleet[0].in_the_way = goal < 0;  // an idle AGV gets ways out only when it is in the way
    fleet[0].restrictions.no_stop = {plant.index_of(4), plant.index_of(3)};
    const RoutingProblem problem = build_problem(plant, distances, fleet, CandidateOptions{});
    const auto& group = problem.routes[0];
    ASSERT_GT(group.size(), 1u) << goal;
    for (std::size_t r = 1; r < group.size(); ++r) {
      EXPECT_NE(group[r].nodes.back(), 3) << goal;
      EXPECT_LT(group[r].cost, group[0].cost) << goal;
    }
  }
}

// Giving way: goal routes stop before the path to keep clear, ending on that path costs
// in_the_way_cost more, and the AGV's weight drops to yield_weight. (Removing the surcharge or
// the cut fails this test: checked.)
TEST(RouteRestrictions, GivingWayCutsGoalRoutesAndChargesForStandingInTheWay) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  CandidateOptions options;
  std::vector<AgvPlanState> fleet{at(plant, 4, 8), at(plant, 6, 0)};
  RouteRestrictions& r = fleet[0].restrictions;
  for (int v : {6, 5, 4, 3, 2, 1, 0}) r.keep_clear.push_back(plant.index_of(v));
  r.pusher_node = plant.index_of(6);
  r.give_way = true;
  const RoutingProblem problem = build_problem(plant, distances, fleet, options);
  const auto& group = problem.routes[0];
  for (const CandidateRoute& route : group) EXPECT_FALSE(contains(route.nodes, 5));
  const CandidateRoute* stay = route_to(group, {4});
  const CandidateRoute* pocket = route_to(group, {4, 9});
  ASSERT_NE(stay, nullptr);
  ASSERT_NE(pocket, nullptr);
  // 4 is on the path to keep clear, 9 is not: d* 4 vs 5 at weight yield_weight, + in_the_way_cost.
  EXPECT_NEAR(stay->cost - pocket->cost, options.yield_weight * (4 - 5) + options.in_the_way_cost, 1e-12);
  EXPECT_LT(pocket->cost, stay->cost);
  EXPECT_EQ(route_weight(fleet[0], options), options.yield_weight);
}

// A pick-up reached before the period ends: the goal route goes on towards the drop-off, priced
// by what is left to the drop-off, under the deadlock-aware objective only. (Removing the onward
// part fails this test: checked.)
TEST(GoalRoutes, GoOnPastAPickUpTowardsTheDropOff) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  AgvPlanState agv = at(plant, 7, 8);
  agv.next_goal = plant.index_of(0);
  agv.after_goal = 8;
  const RoutingProblem aware = build_problem(plant, distances, {agv}, CandidateOptions{});
  const CandidateRoute* onward = route_to(aware.routes[0], {7, 8, 7, 6});
  ASSERT_NE(onward, nullptr);
  EXPECT_EQ(onward->cost, 6);  // from 6 to the drop-off at 0
  const CandidateRoute* stop = route_to(aware.routes[0], {7, 8});
  ASSERT_NE(stop, nullptr);
  EXPECT_EQ(stop->cost, 8);
  CandidateOptions paper;
  paper.objective = Objective::paper;
  const RoutingProblem plain = build_problem(plant, distances, {agv}, paper);
  EXPECT_EQ(route_to(plain.routes[0], {7, 8, 7, 6}), nullptr);
  EXPECT_NE(route_to(plain.routes[0], {7, 8}), nullptr);
}

// A drop-off reached before the period ends, the next task reserved: the goal route goes on
// towards that task's pick-up, priced by what is left to it; not with onward_past_dropoff off,
// nor under the paper's objective.
TEST(GoalRoutes, GoOnPastADropOffTowardsTheReservedPickUp) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  AgvPlanState agv = at(plant, 7, 8);  // loaded: no next_goal
  agv.after_dropoff = plant.index_of(0);
  agv.after_goal = 8;
  const RoutingProblem aware = build_problem(plant, distances, {agv}, CandidateOptions{});
  const CandidateRoute* onward = route_to(aware.routes[0], {7, 8, 7, 6});
  ASSERT_NE(onward, nullptr);
  EXPECT_EQ(onward->cost, 6);  // from 6 to the next pick-up at 0
  const CandidateRoute* stop = route_to(aware.routes[0], {7, 8});
  ASSERT_NE(stop, nullptr);
  EXPECT_EQ(stop->cost, 8);
  CandidateOptions off;
  off.onward_past_dropoff = false;
  const RoutingProblem stops = build_problem(plant, distances, {agv}, off);
  EXPECT_EQ(route_to(stops.routes[0], {7, 8, 7, 6}), nullptr);
  EXPECT_NE(route_to(stops.routes[0], {7, 8}), nullptr);
  CandidateOptions paper;
  paper.objective = Objective::paper;
  EXPECT_EQ(route_to(build_problem(plant, distances, {agv}, paper).routes[0], {7, 8, 7, 6}), nullptr);
}

// A suggested path (control/pibt_suggestion.hpp) joins the candidates, waits included: a wait
// claims the node only, a move its node and segment. (Dropping the suggestion fails this test.)
TEST(SuggestedPath, IsOfferedWithItsWaits) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  AgvPlanState agv = at(plant, 4, 8);
  agv.suggested = {plant.index_of(4), plant.index_of(4), plant.index_of(9), plant.index_of(9)};
  const RoutingProblem problem = build_problem(plant, distances, {agv}, CandidateOptions{});
  const CandidateRoute* route = route_to(problem.routes[0], {4, 4, 9});
  ASSERT_NE(route, nullptr);
  const int h = problem.horizon;
  EXPECT_TRUE(std::binary_search(route->claims.begin(), route->claims.end(), claim_key(node_resource(plant.index_of(4)), 1, h)));
  EXPECT_TRUE(std::binary_search(route->claims.begin(), route->claims.end(), claim_key(node_resource(plant.index_of(9)), 2, h)));
  EXPECT_EQ(route->claims.size(), 4u);  // node 4; node 9 and the segment 4-9; node 9
  EXPECT_EQ(route->cost, distances.distance(plant.index_of(9), plant.index_of(8)));
}

// With a tie cost every route but the suggested one costs that much more, so that plans the
// objective cannot tell apart go to the suggestion's; the suggestion is recognised in the form
// it takes among the routes (its trailing waits dropped). Only on one-way roads: within H arcs
// of a two-way road nothing changes. (A tie cost that is not added, a suggestion that is not
// recognised, or one favoured near two-way roads fails this test.)
TEST(SuggestedPath, TieCostMakesEveryOtherRouteDearerOnOneWayRoads) {
  // A one-way ring 0 -> 1 -> ... -> 7 -> 0 with a one-way chord 1 -> 5.
  nlohmann::json doc = {{"name", "ring"}, {"nodes", nlohmann::json::array()}, {"edges", nlohmann::json::array()}};
  for (int i = 0; i < 8; ++i) doc["nodes"].push_back({{"id", i}, {"x", i}, {"y", 0}, {"station", i == 3 || i == 6}});
  for (int i = 0; i < 8; ++i) doc["edges"].push_back({{"from", i}, {"to", (i + 1) % 8}});
  doc["edges"].push_back({{"from", 1}, {"to", 5}});
  const Plant ring = Plant::from_json(doc, "ring");
  const DistanceTable ring_distances(ring);
  AgvPlanState agv = at(ring, 0, 6);
  agv.suggested = {ring.index_of(0), ring.index_of(0), ring.index_of(1), ring.index_of(1)};
  CandidateOptions options;
  options.suggestion_tie_cost = 0;
  const RoutingProblem plain = build_problem(ring, ring_distances, {agv}, options);
  options.suggestion_tie_cost = 0.01;
  const RoutingProblem tied = build_problem(ring, ring_distances, {agv}, options);
  ASSERT_EQ(plain.routes[0].size(), tied.routes[0].size());
  ASSERT_GE(tied.routes[0].size(), 3u);
  const CandidateRoute* suggestion = route_to(tied.routes[0], {0, 0, 1});
  ASSERT_NE(suggestion, nullptr);
  for (std::size_t k = 0; k < tied.routes[0].size(); ++k) {
    const CandidateRoute& route = tied.routes[0][k];
    ASSERT_EQ(route.nodes, plain.routes[0][k].nodes);
    EXPECT_NEAR(route.cost, plain.routes[0][k].cost + (&route == suggestion ? 0 : 0.01), 1e-12) << k;
  }
  // On the two-way corridor the same rule would override the traffic policies: no change.
  const Plant corridor = testkit::corridor_with_pocket();
  const DistanceTable distances(corridor);
  AgvPlanState two_way = at(corridor, 4, 8);
  two_way.suggested = {corridor.index_of(4), corridor.index_of(4), corridor.index_of(9)};
  const RoutingProblem near = build_problem(corridor, distances, {two_way}, options);
  options.suggestion_tie_cost = 0;
  const RoutingProblem near_plain = build_problem(corridor, distances, {two_way}, options);
  ASSERT_EQ(near.routes[0].size(), near_plain.routes[0].size());
  for (std::size_t k = 0; k < near.routes[0].size(); ++k) EXPECT_EQ(near.routes[0][k].cost, near_plain.routes[0][k].cost);
}

}  // namespace
}  // namespace agvroute
