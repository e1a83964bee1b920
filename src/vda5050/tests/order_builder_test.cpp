#include <gtest/gtest.h>

#include "plant/plant.hpp"
#include "routing/candidates.hpp"
#include "vda5050/order_builder.hpp"
#include "vda5050/validator.hpp"

namespace agvroute::vda5050 {
namespace {

// A path of `n` + 1 nodes along the plant's roads from a station.
std::vector<int> some_path(const Plant& plant, int n) {
  const DistanceTable distances(plant);
  const int from = plant.stations().front();
  int to = plant.stations().back();
  std::vector<int> path = preferred_path(plant, distances, from, to);
  EXPECT_GE(static_cast<int>(path.size()), n + 1);
  path.resize(n + 1);
  return path;
}

TEST(Vda5050OrderBuilder, NumbersNodesEvenAndEdgesOddWithBaseBeforeHorizon) {
  const Plant plant = Plant::default_plant();
  const std::vector<int> path = some_path(plant, 6);
  OrderBuilder builder(plant, "m");
  const Order order = builder.start("o", path[0], {}, {{path[1], {}}, {path[2], {{"pick", "a1", "HARD", {}}}}},
                                    {path[3], path[4]});
  ASSERT_EQ(order.nodes.size(), 5u);
  ASSERT_EQ(order.edges.size(), 4u);
  for (std::size_t i = 0; i < order.nodes.size(); ++i) {
    EXPECT_EQ(order.nodes[i].sequence_id, 2 * i);
    EXPECT_EQ(order.nodes[i].node_id, plant.id_text(path[i]));
    EXPECT_EQ(order.nodes[i].released, i <= 2);
  }
  for (std::size_t k = 0; k < order.edges.size(); ++k) {
    EXPECT_EQ(order.edges[k].sequence_id, 2 * k + 1);
    EXPECT_EQ(order.edges[k].released, k < 2);
    EXPECT_EQ(order.edges[k].start_node_id, plant.id_text(path[k]));
  }
  EXPECT_EQ(order.nodes[2].actions.size(), 1u);
  EXPECT_EQ(order.order_update_id, 0u);
  EXPECT_EQ(builder.base_end(), path[2]);
  EXPECT_EQ(builder.base_end_sequence(), 4u);
  Order o = order;
  o.header = {0, "2026-01-01T00:00:00Z", kVersion, "x", "y"};
  EXPECT_TRUE(validate_order(to_json(o)).empty());
}

TEST(Vda5050OrderBuilder, UpdatesStitchOnTheBaseEndAndCountUp) {
  const Plant plant = Plant::default_plant();
  const std::vector<int> path = some_path(plant, 6);
  OrderBuilder builder(plant, "m");
  builder.start("o", path[0], {}, {{path[1], {}}}, {path[2], path[3]});
  const Order u1 = builder.update({{path[2], {}}, {path[3], {}}}, {path[4]});
  EXPECT_EQ(u1.order_id, "o");
  EXPECT_EQ(u1.order_update_id, 1u);
  EXPECT_EQ(u1.nodes.front().node_id, plant.id_text(path[1]));
  EXPECT_EQ(u1.nodes.front().sequence_id, 2u);
  EXPECT_EQ(u1.nodes.back().sequence_id, 8u);
  EXPECT_EQ(builder.last_base_sequences(), (std::vector<std::uint32_t>{4, 6}));
  const Order u2 = builder.update({}, {path[4], path[5]});  // a new horizon only
  EXPECT_EQ(u2.order_update_id, 2u);
  EXPECT_EQ(u2.nodes.front().sequence_id, 6u);
  EXPECT_FALSE(u2.nodes[1].released);
  Order o = u2;
  o.header = {0, "2026-01-01T00:00:00Z", kVersion, "x", "y"};
  EXPECT_TRUE(validate_order(to_json(o)).empty());
  builder.reset();
  EXPECT_FALSE(builder.active());
  EXPECT_EQ(builder.start("o2", path[3], {}, {}, {}).order_update_id, 0u);
}

}  // namespace
}  // namespace agvroute::vda5050
