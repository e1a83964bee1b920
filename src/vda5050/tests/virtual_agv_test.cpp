#include <gtest/gtest.h>

#include "plant/plant.hpp"
#include "routing/candidates.hpp"
#include "vda5050/order_builder.hpp"
#include "vda5050/validator.hpp"
#include "vda5050/virtual_agv.hpp"

namespace agvroute::vda5050 {
namespace {

using nlohmann::json;

struct Fixture {
  Plant plant = Plant::default_plant();
  std::vector<int> path;
  Fixture() {
    const DistanceTable distances(plant);
    path = preferred_path(plant, distances, plant.stations().front(), plant.stations().back());
  }
  json message(Order order) {
    order.header = {0, "2026-01-01T00:00:00Z", kVersion, "acme", "a"};
    return to_json(order);
  }
  bool has_error(const VirtualAgv& agv, const std::string& type) {
    for (const Error& e : agv.state().errors)
      if (e.type == type) return true;
    return false;
  }
};

TEST(Vda5050VirtualAgv, DrivesReleasedEdgesOnlyAndStopsAtTheBaseEnd) {
  Fixture f;
  ASSERT_GE(f.path.size(), 6u);
  VirtualAgv agv(f.plant, "acme", "a", f.path[0], "m");
  OrderBuilder b(f.plant, "m");
  ASSERT_TRUE(agv.receive_order(f.message(b.start("o", f.path[0], {}, {{f.path[1], {}}, {f.path[2], {}}}, {f.path[3]}))));
  EXPECT_TRUE(validate_state([&] { State s = agv.state(); s.header = {1, "2026-01-01T00:00:00Z", kVersion, "acme", "a"}; return to_json(s); }()).empty());
  EXPECT_TRUE(agv.step(false));
  EXPECT_EQ(agv.node(), f.path[1]);
  EXPECT_FALSE(agv.step(true));  // delayed
  EXPECT_EQ(agv.node(), f.path[1]);
  EXPECT_TRUE(agv.step(false));
  EXPECT_EQ(agv.node(), f.path[2]);
  EXPECT_FALSE(agv.wants_to_move());  // the horizon is not released
  EXPECT_FALSE(agv.step(false));
  EXPECT_EQ(agv.node(), f.path[2]);
  EXPECT_EQ(agv.state().last_node_sequence_id, 4u);
  // An update stitched on the base end releases more.
  ASSERT_TRUE(agv.receive_order(f.message(b.update({{f.path[3], {{"pick", "p", "HARD", {}}}}}, {}))));
  EXPECT_TRUE(agv.step(false));
  EXPECT_EQ(agv.node(), f.path[3]);
  bool picked = false;
  for (const ActionState& a : agv.state().action_states) picked |= a.action_id == "p" && a.status == "FINISHED";
  EXPECT_TRUE(picked);
}

TEST(Vda5050VirtualAgv, RejectsOrdersAsTheStandardSays) {
  Fixture f;
  VirtualAgv agv(f.plant, "acme", "a", f.path[0], "m");
  OrderBuilder b(f.plant, "m");
  // Not starting where it stands.
  OrderBuilder elsewhere(f.plant, "m");
  EXPECT_FALSE(agv.receive_order(f.message(elsewhere.start("x", f.path[1], {}, {{f.path[2], {}}}, {}))));
  EXPECT_TRUE(f.has_error(agv, "noRouteError"));
  // Invalid.
  json bad = f.message(b.start("o", f.path[0], {}, {{f.path[1], {}}}, {}));
  bad["nodes"][1]["sequenceId"] = 1;
  EXPECT_FALSE(agv.receive_order(bad));
  EXPECT_TRUE(f.has_error(agv, "validationError"));
  // Accepted, then an update that does not start on the base end.
  OrderBuilder good(f.plant, "m");
  ASSERT_TRUE(agv.receive_order(f.message(good.start("o", f.path[0], {}, {{f.path[1], {}}, {f.path[2], {}}}, {}))));
  EXPECT_TRUE(agv.state().errors.empty());
  OrderBuilder copy = good;
  Order wrong = copy.update({{f.path[3], {}}}, {});  // made to start on path[1] instead of path[2]
  wrong.nodes.front().node_id = f.plant.id_text(f.path[1]);
  wrong.edges.front().start_node_id = f.plant.id_text(f.path[1]);
  wrong.edges.front().end_node_id = f.plant.id_text(f.path[2]);
  wrong.nodes[1].node_id = f.plant.id_text(f.path[2]);
  EXPECT_FALSE(agv.receive_order(f.message(wrong)));
  EXPECT_TRUE(f.has_error(agv, "orderUpdateError"));
  // A lower orderUpdateId is rejected, the same one is ignored.
  Order u1 = good.update({{f.path[3], {}}}, {});  // orderUpdateId 1
  ASSERT_TRUE(agv.receive_order(f.message(u1)));
  EXPECT_TRUE(agv.receive_order(f.message(u1)));
  Order old = u1;
  old.order_update_id = 0;
  EXPECT_FALSE(agv.receive_order(f.message(old)));
  // A new orderId while the base is still being driven.
  OrderBuilder other(f.plant, "m");
  EXPECT_FALSE(agv.receive_order(f.message(other.start("p", f.path[0], {}, {{f.path[1], {}}}, {}))));
  EXPECT_EQ(agv.order_id(), "o");
  // An edge that is no road of the plant.
  VirtualAgv agv2(f.plant, "acme", "b", f.path[0], "m");
  OrderBuilder jump(f.plant, "m");
  EXPECT_FALSE(agv2.receive_order(f.message(jump.start("j", f.path[0], {}, {{f.path[3], {}}}, {}))));
  EXPECT_TRUE(f.has_error(agv2, "noRouteError"));
}

TEST(Vda5050VirtualAgv, CancelsAndPausesOnInstantActions) {
  Fixture f;
  VirtualAgv agv(f.plant, "acme", "a", f.path[0], "m");
  OrderBuilder b(f.plant, "m");
  ASSERT_TRUE(agv.receive_order(f.message(b.start("o", f.path[0], {}, {{f.path[1], {}}, {f.path[2], {}}}, {}))));
  auto instant = [&](const std::string& type, const std::string& id) {
    InstantActions ia{{0, "2026-01-01T00:00:00Z", kVersion, "acme", "a"}, {{type, id, "HARD", {}}}};
    agv.receive_instant_actions(to_json(ia));
  };
  instant("startPause", "i1");
  EXPECT_TRUE(agv.paused());
  EXPECT_FALSE(agv.step(false));
  instant("stopPause", "i2");
  EXPECT_TRUE(agv.step(false));
  instant("cancelOrder", "i3");
  EXPECT_FALSE(agv.step(false));
  EXPECT_EQ(agv.node(), f.path[1]);
  EXPECT_TRUE(agv.state().node_states.empty());
  // After the cancel a new order from where it stands is taken.
  OrderBuilder next(f.plant, "m");
  EXPECT_TRUE(agv.receive_order(f.message(next.start("o2", f.path[1], {}, {{f.path[2], {}}}, {}))));
  agv.set_broken(true);
  EXPECT_FALSE(agv.step(false));
  EXPECT_TRUE(f.has_error(agv, "breakdown"));
  agv.set_broken(false);
  EXPECT_TRUE(agv.step(false));
}

}  // namespace
}  // namespace agvroute::vda5050
