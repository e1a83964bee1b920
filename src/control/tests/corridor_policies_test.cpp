// The corridor map and the two corridor policies: the dead-end stack and the corridor flow.
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "control/policies/corridor_flow.hpp"
#include "control/policies/corridor_map.hpp"
#include "control/policies/dead_end_stack.hpp"
#include "control/tests/policy_test_support.hpp"
#include "routing/candidates.hpp"
#include "testing/small_plants.hpp"

namespace agvroute {
namespace {

using testing::AgvAt;
using testing::closes;
using testing::contains;
using testing::fleet_of;
using testing::repo_plant;
using testing::surcharge_of;

constexpr int kHorizon = 3;
constexpr long kClosedCost = 2 * kHorizon;

TEST(CorridorMap, FindsTheAislesOfTheWarehouseAndTheSpursOfTheMixedPlant) {
  const Plant warehouse = repo_plant("warehouse-two-way.json");
  const CorridorMap map(warehouse);
  int dead_ends = 0, through = 0;
  for (const auto& corridor : map.corridors()) {
    dead_ends += corridor.ends.size() == 1;
    through += corridor.ends.size() == 2;
    EXPECT_EQ(corridor.nodes.size(), 6u);  // every aisle: y = 1..6
  }
  EXPECT_EQ(dead_ends, 4);
  EXPECT_EQ(through, 4);
  // The dead-end aisle at x = 3 runs from its mouth (51, next to junction 3) to its tip (56).
  const auto& aisle = map.corridors()[map.corridor_of(warehouse.index_of(51))];
  EXPECT_EQ(aisle.nodes.front(), warehouse.index_of(51));
  EXPECT_EQ(aisle.nodes.back(), warehouse.index_of(56));
  EXPECT_EQ(aisle.ends[0].outside, warehouse.index_of(3));
  EXPECT_EQ(map.corridor_of(warehouse.index_of(3)), -1);  // junctions belong to no corridor

  const Plant mixed = repo_plant("mixed.json");
  const CorridorMap spurs(mixed);
  EXPECT_EQ(spurs.corridors().size(), 8u);
  for (const auto& corridor : spurs.corridors()) EXPECT_EQ(corridor.ends.size(), 1u);
  EXPECT_TRUE(CorridorMap(Plant::default_plant()).corridors().empty());  // all one-way
}

// Ranks: the priority order the controller would give (higher yields less).
TrafficDecisions decisions_with_ranks(std::vector<double> ranks) {
  TrafficDecisions decisions(static_cast<int>(ranks.size()));
  decisions.rank = std::move(ranks);
  return decisions;
}

TEST(DeadEndStack, ADeadEndFillsLastInFirstOutAndItsJunctionStaysClear) {
  const Plant plant = repo_plant("warehouse-two-way.json");
  const DistanceTable distances(plant);
  const CorridorMap map(plant);
  DeadEndStack stack(map, kHorizon, kClosedCost);
  // The dead-end aisle at x = 3: mouth 51 (junction 3), station 52, 53, 54, station 55, tip 56.
  const int entry = plant.arc_between(plant.index_of(3), plant.index_of(51));
  // Two AGVs head for stations in the empty aisle; the nearer one goes in first.
  {
    const FleetSnapshot fleet = fleet_of(plant, distances, {{2, 52}, {1, 55}});
    TrafficDecisions d = decisions_with_ranks({0, 0.9});
    stack.apply(fleet, d);
    EXPECT_FALSE(closes(d.restrictions[0], entry));
    EXPECT_TRUE(closes(d.restrictions[1], entry));
    EXPECT_EQ(surcharge_of(d.restrictions[1], entry), kClosedCost);
    EXPECT_TRUE(contains(d.restrictions[1].no_stop, plant.index_of(3)));
    EXPECT_EQ(d.holder_ahead[1], 0);
  }
  // Once the first is inside, the second (bound deeper than the first stands) may not follow,
  // nor wait on the junction.
  {
    const FleetSnapshot fleet = fleet_of(plant, distances, {{51, 52}, {2, 55}});
    TrafficDecisions d = decisions_with_ranks({0, 0.9});
    stack.apply(fleet, d);
    EXPECT_TRUE(d.restrictions[0].closed_arcs.empty());
    EXPECT_TRUE(closes(d.restrictions[1], entry));
    const RoutingProblem problem =
        build_problem(plant, distances, testing::plan_states(fleet, d), CandidateOptions{});
    for (const auto& route : problem.routes[1]) {  // its routes stop short of the junction
      EXPECT_NE(route.nodes.back(), 3);
      EXPECT_FALSE(contains(route.nodes, 51));
    }
  }
  // But one bound for 52 may follow an AGV that is deeper in (at 54, going on to 55), and that
  // one may not come back up onto 52 while the newcomer is on its way there.
  const FleetSnapshot fleet = fleet_of(plant, distances, {{54, 55}, {2, 52}});
  TrafficDecisions d = decisions_with_ranks({0, 0});
  stack.apply(fleet, d);
  EXPECT_FALSE(closes(d.restrictions[1], entry));
  EXPECT_TRUE(closes(d.restrictions[0], plant.arc_between(plant.index_of(53), plant.index_of(52))));
  // One at a time when stacking is off.
  DeadEndStack single(map, kHorizon, kClosedCost, /*stack_entry=*/false);
  TrafficDecisions one = decisions_with_ranks({0, 0});
  single.apply(fleet, one);
  EXPECT_TRUE(closes(one.restrictions[1], entry));
}

TEST(CorridorFlow, ACorridorFlowsOneWayAndWhoeverIsInsideGoesOnAndRound) {
  const Plant plant = repo_plant("warehouse-two-way.json");
  const DistanceTable distances(plant);
  const CorridorMap map(plant);
  CorridorFlow flow(map, kHorizon, kClosedCost);
  // Through aisle x = 6: 57 (bottom, junction 6) .. 62 (top, junction 63 on the back road).
  // AGV 0 (high priority) heads up to 61; AGV 1, above it, has its goal 58 behind it;
  // AGV 2 waits on the top junction to come down.
  const FleetSnapshot fleet = fleet_of(plant, distances, {{59, 61}, {60, 58}, {63, 58}});
  TrafficDecisions d = decisions_with_ranks({0.9, 0.1, 0.5});
  flow.apply(fleet, d);
  const int down = plant.arc_between(plant.index_of(60), plant.index_of(59));
  const int in_from_top = plant.arc_between(plant.index_of(63), plant.index_of(62));
  EXPECT_EQ(surcharge_of(d.restrictions[1], down), plant.num_nodes());  // shut while it is in there
  EXPECT_EQ(surcharge_of(d.restrictions[2], in_from_top), kClosedCost);
  EXPECT_TRUE(contains(d.restrictions[2].no_stop, plant.index_of(63)));

  const RoutingProblem problem = build_problem(plant, distances, testing::plan_states(fleet, d), CandidateOptions{});
  auto best = [&](int agv) {
    const auto& group = problem.routes[agv];
    return *std::min_element(group.begin(), group.end(),
                             [](const auto& a, const auto& b) { return a.cost < b.cost; });
  };
  // AGV 1 cannot turn back, so its best route carries on up and out.
  const CandidateRoute going_on = best(1);
  EXPECT_GT(going_on.nodes.size(), 1u);
  EXPECT_EQ(going_on.nodes[1], 61);
  for (const auto& route : problem.routes[1]) EXPECT_FALSE(contains(route.nodes, 59));
  // AGV 2 stands on the aisle's exit: waiting there is its worst choice.
  for (std::size_t r = 1; r < problem.routes[2].size(); ++r)
    EXPECT_LT(problem.routes[2][r].cost, problem.routes[2][0].cost);
}

// The drain: once AGVs have waited drain_after periods at a corridor's closed end, its open end
// closes too, so the corridor empties and the flow can turn. (Switching the drain off fails
// this test: checked.)
TEST(CorridorFlow, WaitingAtTheClosedEndDrainsTheCorridor) {
  const Plant plant = repo_plant("warehouse-two-way.json");
  const DistanceTable distances(plant);
  const CorridorMap map(plant);
  CorridorFlow flow(map, kHorizon, kClosedCost, /*drain_after=*/2);
  // AGV 0 goes up the through aisle x = 6 (58 -> 61); AGV 1 waits at the top (63) to come
  // down; AGV 2 at the bottom junction (6) wants in behind AGV 0.
  const std::vector<AgvAt> agvs = {{58, 61}, {63, 58}, {6, 61}};
  const int bottom_entry = plant.arc_between(plant.index_of(6), plant.index_of(57));
  const int top_entry = plant.arc_between(plant.index_of(63), plant.index_of(62));
  for (int period = 0; period < 3; ++period) {
    // Rolling re-planning asks twice a period: the waiting is counted in periods, not plans.
    for (int plan = 0; plan < 2; ++plan) {
      TrafficDecisions d = decisions_with_ranks({0.5, 0.5, 0.5});
      flow.apply(fleet_of(plant, distances, agvs, period), d);
      EXPECT_TRUE(closes(d.restrictions[1], top_entry)) << period;
      EXPECT_EQ(closes(d.restrictions[2], bottom_entry), period >= 2) << period << " " << plan;
      EXPECT_FALSE(closes(d.restrictions[0], bottom_entry)) << period;  // never against those inside
      EXPECT_EQ(d.holder_ahead[1], 0) << period;
    }
  }
  // An empty corridor turns to whoever has waited longest.
  TrafficDecisions d = decisions_with_ranks({0.5, 0.5, 0.5});
  flow.apply(fleet_of(plant, distances, {{7, 61}, {63, 58}, {6, 61}}, 3), d);
  EXPECT_FALSE(closes(d.restrictions[1], top_entry));
  EXPECT_TRUE(closes(d.restrictions[2], bottom_entry));
}

// The two-way warehouse's through aisle x = 6: AGV 0 inside heads up to 61; AGV 1 on the top
// junction 63 wants down through it (to 58), so the two face each other at the aisle's top end.
struct AisleTop {
  const Plant plant = repo_plant("warehouse-two-way.json");
  const DistanceTable distances{plant};
  const CorridorMap map{plant};
  const int top_entry = plant.arc_between(plant.index_of(63), plant.index_of(62));
  const std::vector<AgvAt> facing = {{59, 61}, {63, 58}};
  const std::vector<AgvAt> apart = {{59, 61}, {3, 1}};  // AGV 1 elsewhere, heading elsewhere
  const std::vector<AgvAt> empty = {{2, 1}, {3, 1}};    // nobody in the aisle or heading in
  // Whether the flow closes the aisle's top entry in this period (to everyone alike).
  bool top_closed(CorridorFlow& flow, const std::vector<AgvAt>& agvs, int period) const {
    TrafficDecisions d = decisions_with_ranks({0.5, 0.5});
    flow.apply(fleet_of(plant, distances, agvs, period), d);
    EXPECT_EQ(closes(d.restrictions[0], top_entry), closes(d.restrictions[1], top_entry));
    return closes(d.restrictions[1], top_entry);
  }
};

// The flow where the traffic asks for one: a corridor gets its flow once it has been contested in
// a run of periods, each at most 3 after the one before (2 of them here), and keeps it while it
// is in use and for at least its memory after the last contest. (A flow everywhere,
// contested_memory 0, closes the top entry at once; the contested rule switched off fails this
// test.)
TEST(CorridorFlow, AContestedCorridorGetsAFlowWhileInUse) {
  const AisleTop aisle;
  const auto& [facing, apart, empty] = std::tie(aisle.facing, aisle.apart, aisle.empty);
  const CorridorMap& map = aisle.map;
  auto top_closed = [&](CorridorFlow& flow, const std::vector<AgvAt>& agvs, int period) {
    return aisle.top_closed(flow, agvs, period);
  };
  {
    CorridorFlow everywhere(map, kHorizon, kClosedCost, 2, /*contested_memory=*/0);
    EXPECT_TRUE(top_closed(everywhere, apart, 0));  // somebody is inside: the flow is on
  }
  constexpr int kMemory = 3;
  CorridorFlow flow(map, kHorizon, kClosedCost, 2, kMemory, /*contests=*/2);
  EXPECT_FALSE(top_closed(flow, apart, 0));   // uncontested: no flow
  EXPECT_FALSE(top_closed(flow, facing, 1));  // the first contest alone starts none
  EXPECT_TRUE(top_closed(flow, facing, 3));   // the second, 2 periods later, does
  for (int period = 4; period <= 20; ++period) EXPECT_TRUE(top_closed(flow, apart, period)) << period;  // in use
  EXPECT_FALSE(top_closed(flow, empty, 21));  // unused, and past its memory: over
  EXPECT_FALSE(top_closed(flow, apart, 22));  // so AGV 0 alone in there has none
  // Within its memory an unused corridor keeps it.
  EXPECT_FALSE(top_closed(flow, facing, 30));
  EXPECT_TRUE(top_closed(flow, facing, 31));
  EXPECT_FALSE(top_closed(flow, empty, 32));  // nobody heading in: nothing to close
  EXPECT_TRUE(top_closed(flow, apart, 31 + kMemory));
  EXPECT_FALSE(top_closed(flow, empty, 35 + kMemory));
  EXPECT_FALSE(top_closed(flow, apart, 36 + kMemory));
  // Two contests too far apart start nothing.
  EXPECT_FALSE(top_closed(flow, facing, 50));
  EXPECT_FALSE(top_closed(flow, empty, 52));
  EXPECT_FALSE(top_closed(flow, facing, 54));
  EXPECT_TRUE(top_closed(flow, facing, 55));
}

// A two-way corridor 1 - 2 between junctions 0 and 3 whose only other way is a one-way road
// back, 3 -> 4 -> 5 -> 6 -> 7 -> 0: from 3 there is a way round to 0, from 0 none to 3.
Plant bridge_with_one_way_return() {
  nlohmann::json doc = {{"name", "bridge"}, {"nodes", nlohmann::json::array()}, {"edges", nlohmann::json::array()}};
  const std::vector<std::pair<int, int>> xy = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {2, 1}, {1, 1}, {0, 1}};
  for (int i = 0; i < 8; ++i)
    doc["nodes"].push_back({{"id", i}, {"x", xy[i].first}, {"y", xy[i].second}, {"station", i == 5 || i == 6}});
  for (int i = 0; i < 3; ++i) doc["edges"].push_back({{"from", i}, {"to", i + 1}, {"bidirectional", true}});
  for (int i = 3; i < 8; ++i) doc["edges"].push_back({{"from", i}, {"to", (i + 1) % 8}, {"bidirectional", false}});
  return Plant::from_json(doc, "bridge");
}

TEST(CorridorMap, AWayRoundIsAnotherWayBetweenTheCorridorsEnds) {
  const Plant plant = bridge_with_one_way_return();
  const CorridorMap map(plant);
  ASSERT_EQ(map.corridors().size(), 1u);
  const auto& corridor = map.corridors()[0];
  ASSERT_EQ(corridor.ends.size(), 2u);
  const int at_0 = corridor.ends[0].outside == plant.index_of(0) ? 0 : 1;
  EXPECT_FALSE(map.has_way_round(plant, 0, at_0));     // 0 -> 3 only through the corridor
  EXPECT_TRUE(map.has_way_round(plant, 0, 1 - at_0));  // 3 -> 0 round the one-way road too
  // On RHCR's kiva.map every corridor (its one-cell connectors) has a way round both ways.
  const Plant kiva = testkit::kiva_map();
  const CorridorMap connectors(kiva);
  int through = 0;
  for (int c = 0; c < static_cast<int>(connectors.corridors().size()); ++c) {
    if (connectors.corridors()[c].ends.size() != 2) continue;
    ++through;
    EXPECT_TRUE(connectors.has_way_round(kiva, c, 0) && connectors.has_way_round(kiva, c, 1)) << c;
  }
  EXPECT_GT(through, 0);
}

// A corridor that is the only way from one end to the other gets no flow (closing it would send
// nobody round); with corridor_flow_only_ways it gets one as any other.
TEST(CorridorFlow, NoFlowOnACorridorThatIsTheOnlyWay) {
  const Plant plant = bridge_with_one_way_return();
  const DistanceTable distances(plant);
  const CorridorMap map(plant);
  // AGV 0 inside heads for 3 and on to station 5; AGV 1 waits at 3 to come through to 0 and 6.
  const std::vector<AgvAt> agvs = {{1, 5}, {3, 6}};
  const int into_top = plant.arc_between(plant.index_of(3), plant.index_of(2));
  for (const bool only_ways : {false, true}) {
    CorridorFlow flow(map, kHorizon, kClosedCost, 2, /*contested_memory=*/0, 2, only_ways);
    TrafficDecisions d = decisions_with_ranks({0.5, 0.5});
    flow.apply(fleet_of(plant, distances, agvs), d);
    EXPECT_EQ(flow.flow_to(0) >= 0, only_ways);
    EXPECT_EQ(closes(d.restrictions[1], into_top), only_ways);
  }
}

// With 4 contests in a run (the default): a face-off now and then starts no flow; one contested
// again and again does, at its fourth contest. A gap of more than 3 periods starts the run anew.
// (With the count switched off, 2 as before, the flow starts at the second contest: checked.)
TEST(CorridorFlow, AFlowStartsOnlyAfterARunOfContests) {
  const AisleTop aisle;
  const auto& [facing, empty] = std::tie(aisle.facing, aisle.empty);
  auto top_closed = [&](CorridorFlow& flow, const std::vector<AgvAt>& agvs, int period) {
    return aisle.top_closed(flow, agvs, period);
  };
  const TrafficPolicyOptions defaults;
  ASSERT_EQ(defaults.corridor_flow_contests, 4);
  CorridorFlow flow(aisle.map, kHorizon, kClosedCost, 2, defaults.corridor_flow_memory,
                    defaults.corridor_flow_contests);
  EXPECT_FALSE(top_closed(flow, facing, 0));
  EXPECT_FALSE(top_closed(flow, facing, 3));
  EXPECT_FALSE(top_closed(flow, empty, 5));
  EXPECT_FALSE(top_closed(flow, facing, 6));   // three in a run
  EXPECT_FALSE(top_closed(flow, empty, 8));
  EXPECT_FALSE(top_closed(flow, facing, 11));  // 5 periods after the last: a new run
  EXPECT_FALSE(top_closed(flow, facing, 12));
  EXPECT_FALSE(top_closed(flow, facing, 13));
  EXPECT_TRUE(top_closed(flow, facing, 14));   // the fourth in a run
}

// Priced closures (routing/priced_closures.hpp) on RHCR's kiva.map (cells (x, y)): the
// one-cell connector (17, 2) between the station rows y = 1 and y = 3. AGV 0 at (17, 3) goes up
// through it to (17, 0), so the flow runs up and its top entry is closed. AGV 1 at (20, 1) must
// go down to (17, 5): through the connector it is 7 arcs plus the closure's surcharge, round
// the next connector (28, 2) 23 arcs, so d* rates closing up to the connector best. Priced, its
// best route does that: west along the row to (17, 1), where it waits for the connector. With
// closed arcs forbidden in the searches, its first search goes round (east, by (28, 2)), and
// standing still is its best route.
TEST(CorridorFlow, PricedClosuresLetAnAgvCloseUpToACorridorRunningAgainstIt) {
  const Plant plant = testkit::kiva_map();
  const DistanceTable distances(plant);
  const CorridorMap map(plant);
  auto at = [&](int x, int y) {  // the id of the node at cell (x, y)
    for (int v = 0; v < plant.num_nodes(); ++v)
      if (plant.node(v).x == x && plant.node(v).y == y) return plant.node(v).id;
    return -1;
  };
  const FleetSnapshot fleet = fleet_of(plant, distances, {{at(17, 3), at(17, 0)}, {at(20, 1), at(17, 5)}});
  CorridorFlow flow(map, kHorizon, kClosedCost);
  TrafficDecisions d = decisions_with_ranks({0.5, 0.5});
  flow.apply(fleet, d);
  const int top_entry = plant.arc_between(plant.index_of(at(17, 1)), plant.index_of(at(17, 2)));
  ASSERT_TRUE(closes(d.restrictions[1], top_entry));
  for (const bool priced : {false, true}) {
    CandidateOptions options;
    options.candidates = 1;  // the first search's route alone (further ones may close up by chance)
    options.priced_closures = priced;
    const RoutingProblem problem = build_problem(plant, distances, testing::plan_states(fleet, d), options);
    const auto& group = problem.routes[1];
    const CandidateRoute best = *std::min_element(group.begin(), group.end(),
                                                  [](const auto& a, const auto& b) { return a.cost < b.cost; });
    const std::vector<int> closing_up{at(20, 1), at(19, 1), at(18, 1), at(17, 1)};
    EXPECT_EQ(best.nodes == closing_up, priced) << "priced " << priced;
    for (const auto& route : group) EXPECT_FALSE(contains(route.nodes, at(17, 2)));  // never into it
  }
}

}  // namespace
}  // namespace agvroute
