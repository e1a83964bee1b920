// Congestion pricing: arcs against the fleet's traffic cost more, and the cheapest route goes
// round the opposing traffic where the way round costs less than meeting it.
#include <algorithm>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "control/policies/congestion_pricing.hpp"
#include "control/tests/policy_test_support.hpp"
#include "routing/candidates.hpp"

namespace agvroute {
namespace {

using testing::AgvAt;
using testing::fleet_of;

// Two two-way rows of five nodes, joined at every column: id = 10 * y + x.
Plant two_rows() {
  nlohmann::json doc = {{"name", "two rows"}, {"nodes", nlohmann::json::array()}, {"edges", nlohmann::json::array()}};
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 5; ++x) doc["nodes"].push_back({{"id", 10 * y + x}, {"x", x}, {"y", y}, {"station", true}});
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x + 1 < 5; ++x)
      doc["edges"].push_back({{"from", 10 * y + x}, {"to", 10 * y + x + 1}, {"bidirectional", true}});
  for (int x = 0; x < 5; ++x) doc["edges"].push_back({{"from", x}, {"to", 10 + x}, {"bidirectional", true}});
  return Plant::from_json(doc, "two rows");
}

TEST(CongestionPricing, PricesTheArcsAgainstTheComingTraffic) {
  const Plant plant = two_rows();
  const DistanceTable distances(plant);
  // AGV 1 comes west along row 0 from (3, 0) to (0, 0); AGV 0 is idle.
  const FleetSnapshot fleet = fleet_of(plant, distances, {{0}, {3, 0}});
  const auto prices = CongestionPricing(plant, 1, 3, 20).prices(fleet);
  std::vector<int> priced;
  for (const auto& p : prices) {
    EXPECT_EQ(p.surcharge, 1);
    priced.push_back(p.arc);
  }
  std::sort(priced.begin(), priced.end());
  std::vector<int> against = {plant.arc_between(plant.index_of(0), plant.index_of(1)),
                              plant.arc_between(plant.index_of(1), plant.index_of(2)),
                              plant.arc_between(plant.index_of(2), plant.index_of(3))};
  std::sort(against.begin(), against.end());
  EXPECT_EQ(priced, against);
  // Only the first `lookahead` arcs count: with 1, only the arc against its next move.
  const auto near = CongestionPricing(plant, 1, 1, 20).prices(fleet);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].arc, plant.arc_between(plant.index_of(2), plant.index_of(3)));
  // Twice the price, at most the cap.
  EXPECT_EQ(CongestionPricing(plant, 2, 3, 20).prices(fleet)[0].surcharge, 2);
  EXPECT_EQ(CongestionPricing(plant, 5, 3, 3).prices(fleet)[0].surcharge, 3);
}

// The first node (id) of AGV 0's cheapest route.
int cheapest_first_move(const RoutingProblem& problem) {
  const auto& group = problem.routes[0];
  const auto best = std::min_element(group.begin(), group.end(),
                                     [](const CandidateRoute& a, const CandidateRoute& b) { return a.cost < b.cost; });
  return best->nodes.at(1);
}

TEST(CongestionPricing, TheCheapestRouteGoesRoundTheComingTraffic) {
  const Plant plant = two_rows();
  const DistanceTable distances(plant);
  // AGV 0 heads east along row 0 from (0, 0) to (4, 0): 4 arcs. AGV 1 comes west from (3, 0) to
  // (0, 0), against three of them. Round by row 1 is 6 arcs, less than 4 arcs priced 3 more.
  const FleetSnapshot fleet = fleet_of(plant, distances, {{0, 4}, {3, 0}});
  CandidateOptions options;
  options.max_waits = 0;
  {
    TrafficDecisions decisions(2);
    const RoutingProblem problem = build_problem(plant, distances, testing::plan_states(fleet, decisions), options);
    EXPECT_EQ(cheapest_first_move(problem), 1);  // straight on, into AGV 1
  }
  TrafficDecisions decisions(2);
  CongestionPricing(plant, 1, 3, 20).apply(fleet, decisions);
  ASSERT_TRUE(decisions.restrictions[0].priced_arcs);
  const RoutingProblem problem = build_problem(plant, distances, testing::plan_states(fleet, decisions), options);
  EXPECT_EQ(cheapest_first_move(problem), 10);  // up to row 1 and round
}

}  // namespace
}  // namespace agvroute
