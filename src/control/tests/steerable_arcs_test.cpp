// Which arcs a congestion price can steer anyone off, and that the prices keep off the others.
#include <algorithm>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "control/policies/congestion_pricing.hpp"
#include "control/policies/steerable_arcs.hpp"
#include "control/tests/policy_test_support.hpp"
#include "testing/small_plants.hpp"

namespace agvroute {
namespace {

using testing::fleet_of;

// A spine 0 - 1 - 2 - 3 (two-way) with a one-way return 3 -> 4 -> 5 -> 6 -> 7 -> 0, and a spur
// 0 - 8 - 9 (two-way, a dead end). From 3 the way round to 0 is the return; from 0 to 3 there
// is no other way than the spine.
Plant spine_with_return_and_spur() {
  nlohmann::json doc = {{"name", "spine"}, {"nodes", nlohmann::json::array()}, {"edges", nlohmann::json::array()}};
  const std::vector<std::pair<int, int>> xy = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1},
                                               {2, 1}, {1, 1}, {0, 1}, {-1, 0}, {-2, 0}};
  for (int i = 0; i < 10; ++i)
    doc["nodes"].push_back({{"id", i}, {"x", xy[i].first}, {"y", xy[i].second}, {"station", i == 9 || i == 3}});
  for (auto [from, to] : std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {0, 8}, {8, 9}})
    doc["edges"].push_back({{"from", from}, {"to", to}, {"bidirectional", true}});
  for (int i = 3; i < 8; ++i) doc["edges"].push_back({{"from", i}, {"to", (i + 1) % 8}, {"bidirectional", false}});
  return Plant::from_json(doc, "spine");
}

TEST(SteerableArcs, NoneInADeadEndNorAlongACorridorWithoutAWayRound) {
  const Plant plant = spine_with_return_and_spur();
  const std::vector<bool> steerable = steerable_arcs(plant);
  auto arc = [&](int from, int to) { return plant.arc_between(plant.index_of(from), plant.index_of(to)); };
  for (auto [from, to] : std::vector<std::pair<int, int>>{{0, 8}, {8, 9}, {9, 8}, {8, 0}})  // the spur
    EXPECT_FALSE(steerable[arc(from, to)]) << from << "->" << to;
  for (auto [from, to] : std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}})  // east: no way round
    EXPECT_FALSE(steerable[arc(from, to)]) << from << "->" << to;
  for (auto [from, to] : std::vector<std::pair<int, int>>{{3, 2}, {2, 1}, {1, 0}})  // west: the return
    EXPECT_TRUE(steerable[arc(from, to)]) << from << "->" << to;
  for (int i = 3; i < 8; ++i) EXPECT_TRUE(steerable[arc(i, (i + 1) % 8)]);  // off the corridors
  // Every corridor of RHCR's kiva.map has a way round: every arc keeps its price.
  const Plant kiva = testkit::kiva_map();
  const std::vector<bool> all = steerable_arcs(kiva);
  EXPECT_EQ(std::count(all.begin(), all.end(), false), 0);
}

TEST(SteerableArcs, PricesOnlyWhereTheyCanSendSomeoneRound) {
  const Plant plant = spine_with_return_and_spur();
  const DistanceTable distances(plant);
  auto arc = [&](int from, int to) { return plant.arc_between(plant.index_of(from), plant.index_of(to)); };
  auto priced = [](const std::vector<RouteRestrictions::ClosedArc>& prices) {
    std::vector<int> arcs;
    for (const auto& p : prices) arcs.push_back(p.arc);
    std::sort(arcs.begin(), arcs.end());
    return arcs;
  };
  auto sorted = [](std::vector<int> arcs) {
    std::sort(arcs.begin(), arcs.end());
    return arcs;
  };
  // AGV 0 comes west along the spine (3 -> 0, bound for the spur's tip): the arcs east against
  // it have no way round, so no price; with every arc priced they get one.
  const FleetSnapshot west = fleet_of(plant, distances, {{3, 9}});
  EXPECT_TRUE(CongestionPricing(plant, 1, 3, 20).prices(west).empty());
  EXPECT_EQ(priced(CongestionPricing(plant, 1, 3, 20, /*steerable_only=*/false).prices(west)),
            sorted({arc(0, 1), arc(1, 2), arc(2, 3)}));
  // AGV 0 goes east (0 -> 3): the arcs west against it have the return as a way round, priced either way.
  const FleetSnapshot east = fleet_of(plant, distances, {{0, 3}});
  const std::vector<int> against_east = sorted({arc(3, 2), arc(2, 1), arc(1, 0)});
  EXPECT_EQ(priced(CongestionPricing(plant, 1, 3, 20).prices(east)), against_east);
  EXPECT_EQ(priced(CongestionPricing(plant, 1, 3, 20, false).prices(east)), against_east);
}

}  // namespace
}  // namespace agvroute
