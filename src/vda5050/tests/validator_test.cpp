#include <gtest/gtest.h>

#include "plant/plant.hpp"
#include "vda5050/messages.hpp"
#include "vda5050/order_builder.hpp"
#include "vda5050/validator.hpp"
#include "vda5050/virtual_agv.hpp"

namespace agvroute::vda5050 {
namespace {

using nlohmann::json;

Header header() { return {7, "2026-01-02T03:04:05.678Z", kVersion, "acme", "agv1"}; }

json good_order() {
  const Plant plant = Plant::default_plant();
  OrderBuilder builder(plant, "plant");
  const int a = plant.stations().front();
  const int b = plant.arc(plant.out_arcs(a).front()).to;
  const int c = plant.arc(plant.out_arcs(b).front()).to;
  Order order = builder.start("o1", a, {}, {{b, {{"pick", "p1", "HARD", {{"stationId", "x"}}}}}}, {c});
  order.header = header();
  return to_json(order);
}

json good_state() {
  const Plant plant = Plant::default_plant();
  VirtualAgv agv(plant, "acme", "agv1", 0, "plant");
  State s = agv.state();
  s.header = header();
  s.errors.push_back({"orderUpdateError", "WARNING", "x", {{"orderId", "o1"}}});
  s.action_states.push_back({"p1", "pick", "FINISHED", ""});
  return to_json(s);
}

bool has(const std::vector<std::string>& problems, const std::string& text) {
  for (const auto& p : problems)
    if (p.find(text) != std::string::npos) return true;
  return false;
}

TEST(Vda5050Validator, AcceptsWellFormedMessagesOfEveryType) {
  EXPECT_TRUE(validate_order(good_order()).empty());
  EXPECT_TRUE(validate_state(good_state()).empty());
  Connection c{header(), "CONNECTIONBROKEN"};
  EXPECT_TRUE(validate_connection(to_json(c)).empty());
  InstantActions ia{header(), {{"cancelOrder", "c1", "HARD", {}}, {"startPause", "c2", "NONE", {}}}};
  EXPECT_TRUE(validate_instant_actions(to_json(ia)).empty());
  EXPECT_TRUE(validate(TopicKind::factsheet, to_json(c)).empty());
}

TEST(Vda5050Validator, RejectsBadHeaders) {
  for (const char* key : {"headerId", "timestamp", "version", "manufacturer", "serialNumber"}) {
    json m = good_state();
    m.erase(key);
    EXPECT_TRUE(has(validate_state(m), std::string(key) + ": missing")) << key;
  }
  json m = good_state();
  m["headerId"] = -1;
  EXPECT_TRUE(has(validate_state(m), "headerId"));
  m["headerId"] = 4294967296LL;
  EXPECT_TRUE(has(validate_state(m), "headerId"));
  m = good_state();
  m["timestamp"] = "yesterday";
  EXPECT_TRUE(has(validate_state(m), "timestamp"));
  m["timestamp"] = "2026-01-02T03:04:05+01:00";
  EXPECT_FALSE(has(validate_state(m), "timestamp"));
  m = good_state();
  m["version"] = "1.1.0";
  EXPECT_TRUE(has(validate_state(m), "version"));
  EXPECT_FALSE(validate_state(json::array()).empty());
  EXPECT_FALSE(validate_order("x").empty());
}

TEST(Vda5050Validator, RejectsOrdersThatBreakTheGraphRules) {
  json m = good_order();
  m["nodes"][1]["sequenceId"] = 3;
  EXPECT_TRUE(has(validate_order(m), "nodes[1].sequenceId: must be even"));
  m = good_order();
  m["edges"][0]["sequenceId"] = 2;
  EXPECT_TRUE(has(validate_order(m), "edges[0].sequenceId: must be odd"));
  m = good_order();
  m["edges"][1]["startNodeId"] = "nowhere";
  EXPECT_TRUE(has(validate_order(m), "edges[1].startNodeId"));
  m = good_order();
  m["edges"].erase(1);
  EXPECT_TRUE(has(validate_order(m), "edges: 1 edges for 3 nodes"));
  m = good_order();
  m["nodes"][0]["released"] = false;
  EXPECT_TRUE(has(validate_order(m), "the first node must be released"));
  m = good_order();  // a released horizon node after an unreleased one
  m["nodes"][1]["released"] = false;
  m["edges"][0]["released"] = false;
  m["nodes"][2]["released"] = true;
  m["edges"][1]["released"] = true;
  EXPECT_TRUE(has(validate_order(m), "nodes[2].released"));
  m = good_order();  // the base may not end on an edge
  m["edges"][1]["released"] = true;
  EXPECT_TRUE(has(validate_order(m), "edges[1].released"));
  m = good_order();
  m["nodes"][2]["actions"] = m["nodes"][1]["actions"];
  EXPECT_TRUE(has(validate_order(m), "used twice"));
  m = good_order();
  m["nodes"] = json::array();
  m["edges"] = json::array();
  EXPECT_TRUE(has(validate_order(m), "at least one node"));
}

TEST(Vda5050Validator, RejectsWrongTypesAndEnums) {
  json m = good_order();
  m["orderUpdateId"] = "1";
  EXPECT_TRUE(has(validate_order(m), "orderUpdateId"));
  m = good_order();
  m["nodes"][1]["actions"][0]["blockingType"] = "MAYBE";
  EXPECT_TRUE(has(validate_order(m), "blockingType: must be one of NONE, SOFT, HARD"));
  m = good_order();
  m["nodes"][0]["nodePosition"].erase("mapId");
  EXPECT_TRUE(has(validate_order(m), "nodePosition.mapId: missing"));
  m = good_order();
  m["edges"][0]["released"] = 1;
  EXPECT_TRUE(has(validate_order(m), "edges[0].released: must be true or false"));
  m = good_state();
  m["operatingMode"] = "AUTO";
  EXPECT_TRUE(has(validate_state(m), "operatingMode"));
  m = good_state();
  m["errors"][0]["errorLevel"] = "BAD";
  EXPECT_TRUE(has(validate_state(m), "errors[0].errorLevel"));
  m = good_state();
  m["actionStates"][0]["actionStatus"] = "DONE";
  EXPECT_TRUE(has(validate_state(m), "actionStatus"));
  m = good_state();
  m["safetyState"].erase("eStop");
  EXPECT_TRUE(has(validate_state(m), "safetyState.eStop: missing"));
  m = good_state();
  m["batteryState"]["batteryCharge"] = 150;
  EXPECT_TRUE(has(validate_state(m), "batteryCharge"));
  m = good_state();
  m["driving"] = "no";
  EXPECT_TRUE(has(validate_state(m), "driving"));
  m = good_state();
  m["nodeStates"] = json::array({{{"nodeId", "1"}, {"sequenceId", 3}, {"released", true}}});
  EXPECT_TRUE(has(validate_state(m), "nodeStates[0].sequenceId: must be even"));
  json c = to_json(Connection{header(), "ONLINE"});
  c["connectionState"] = "online";
  EXPECT_FALSE(validate_connection(c).empty());
  json ia = to_json(InstantActions{header(), {{"cancelOrder", "c1", "HARD", {}}}});
  ia["actions"][0].erase("actionId");
  EXPECT_TRUE(has(validate_instant_actions(ia), "actions[0].actionId: missing"));
  ia = to_json(InstantActions{header(), {{"cancelOrder", "c1", "HARD", {}}, {"stopPause", "c1", "HARD", {}}}});
  EXPECT_TRUE(has(validate_instant_actions(ia), "used twice"));
}

TEST(Vda5050Topics, NamesAndParsesTopics) {
  const Topic t{"uagv", "acme", "agv1", TopicKind::instant_actions};
  EXPECT_EQ(topic_name(t), "uagv/v2/acme/agv1/instantActions");
  const auto back = parse_topic("uagv/v2/acme/agv1/instantActions");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->serial_number, "agv1");
  EXPECT_EQ(back->kind, TopicKind::instant_actions);
  EXPECT_FALSE(parse_topic("uagv/v1/acme/agv1/state"));
  EXPECT_FALSE(parse_topic("uagv/v2/acme/state"));
  EXPECT_FALSE(parse_topic("uagv/v2/acme/agv1/orders"));
  EXPECT_FALSE(parse_topic("uagv/v2/acme//state"));
  EXPECT_EQ(fleet_filter("uagv", "", TopicKind::state), "uagv/v2/+/+/state");
}

}  // namespace
}  // namespace agvroute::vda5050
