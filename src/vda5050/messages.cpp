#include "vda5050/messages.hpp"

#include <chrono>

#include <fmt/chrono.h>
#include <fmt/format.h>

namespace agvroute::vda5050 {

using nlohmann::json;

namespace {

void put_header(json& j, const Header& h) {
  j["headerId"] = h.header_id;
  j["timestamp"] = h.timestamp;
  j["version"] = h.version;
  j["manufacturer"] = h.manufacturer;
  j["serialNumber"] = h.serial_number;
}

Header get_header(const json& j) {
  Header h;
  h.header_id = j.at("headerId").get<std::uint32_t>();
  h.timestamp = j.at("timestamp").get<std::string>();
  h.version = j.at("version").get<std::string>();
  h.manufacturer = j.at("manufacturer").get<std::string>();
  h.serial_number = j.at("serialNumber").get<std::string>();
  return h;
}

json actions_json(const std::vector<Action>& actions) {
  json list = json::array();
  for (const Action& a : actions) {
    json item = {{"actionType", a.action_type}, {"actionId", a.action_id}, {"blockingType", a.blocking_type}};
    if (!a.parameters.empty()) {
      item["actionParameters"] = json::array();
      for (const ActionParameter& p : a.parameters) item["actionParameters"].push_back({{"key", p.key}, {"value", p.value}});
    }
    list.push_back(std::move(item));
  }
  return list;
}

std::vector<Action> get_actions(const json& list) {
  std::vector<Action> actions;
  for (const json& item : list) {
    Action a;
    a.action_type = item.at("actionType").get<std::string>();
    a.action_id = item.at("actionId").get<std::string>();
    a.blocking_type = item.at("blockingType").get<std::string>();
    for (const json& p : item.value("actionParameters", json::array()))
      a.parameters.push_back({p.at("key").get<std::string>(), p.at("value")});
    actions.push_back(std::move(a));
  }
  return actions;
}

}  // namespace

json to_json(const Order& o) {
  json j;
  put_header(j, o.header);
  j["orderId"] = o.order_id;
  j["orderUpdateId"] = o.order_update_id;
  j["nodes"] = json::array();
  for (const OrderNode& n : o.nodes) {
    json item = {{"nodeId", n.node_id}, {"sequenceId", n.sequence_id}, {"released", n.released},
                 {"actions", actions_json(n.actions)}};
    if (n.position) item["nodePosition"] = {{"x", n.position->x}, {"y", n.position->y}, {"mapId", n.position->map_id}};
    j["nodes"].push_back(std::move(item));
  }
  j["edges"] = json::array();
  for (const OrderEdge& e : o.edges) {
    json item = {{"edgeId", e.edge_id}, {"sequenceId", e.sequence_id}, {"released", e.released},
                 {"startNodeId", e.start_node_id}, {"endNodeId", e.end_node_id}, {"actions", actions_json(e.actions)}};
    if (e.max_speed) item["maxSpeed"] = *e.max_speed;
    if (e.length) item["length"] = *e.length;
    j["edges"].push_back(std::move(item));
  }
  return j;
}

json to_json(const InstantActions& a) {
  json j;
  put_header(j, a.header);
  j["actions"] = actions_json(a.actions);
  return j;
}

json to_json(const State& s) {
  json j;
  put_header(j, s.header);
  j["orderId"] = s.order_id;
  j["orderUpdateId"] = s.order_update_id;
  j["lastNodeId"] = s.last_node_id;
  j["lastNodeSequenceId"] = s.last_node_sequence_id;
  j["nodeStates"] = json::array();
  for (const NodeState& n : s.node_states)
    j["nodeStates"].push_back({{"nodeId", n.node_id}, {"sequenceId", n.sequence_id}, {"released", n.released}});
  j["edgeStates"] = json::array();
  for (const EdgeState& e : s.edge_states)
    j["edgeStates"].push_back({{"edgeId", e.edge_id}, {"sequenceId", e.sequence_id}, {"released", e.released}});
  if (s.position)
    j["agvPosition"] = {{"x", s.position->x}, {"y", s.position->y}, {"theta", s.position->theta},
                        {"mapId", s.position->map_id}, {"positionInitialized", s.position->initialized}};
  j["driving"] = s.driving;
  j["paused"] = s.paused;
  j["actionStates"] = json::array();
  for (const ActionState& a : s.action_states) {
    json item = {{"actionId", a.action_id}, {"actionStatus", a.status}};
    if (!a.action_type.empty()) item["actionType"] = a.action_type;
    if (!a.result_description.empty()) item["resultDescription"] = a.result_description;
    j["actionStates"].push_back(std::move(item));
  }
  j["batteryState"] = {{"batteryCharge", s.battery_charge}, {"charging", s.charging}};
  j["operatingMode"] = s.operating_mode;
  j["errors"] = json::array();
  for (const Error& e : s.errors) {
    json item = {{"errorType", e.type}, {"errorLevel", e.level}};
    if (!e.description.empty()) item["errorDescription"] = e.description;
    if (!e.references.empty()) {
      item["errorReferences"] = json::array();
      for (const ErrorReference& r : e.references)
        item["errorReferences"].push_back({{"referenceKey", r.key}, {"referenceValue", r.value}});
    }
    j["errors"].push_back(std::move(item));
  }
  j["safetyState"] = {{"eStop", s.e_stop}, {"fieldViolation", s.field_violation}};
  return j;
}

json to_json(const Connection& c) {
  json j;
  put_header(j, c.header);
  j["connectionState"] = c.connection_state;
  return j;
}

Order order_from_json(const json& j) {
  Order o;
  o.header = get_header(j);
  o.order_id = j.at("orderId").get<std::string>();
  o.order_update_id = j.at("orderUpdateId").get<std::uint32_t>();
  for (const json& n : j.at("nodes")) {
    OrderNode node;
    node.node_id = n.at("nodeId").get<std::string>();
    node.sequence_id = n.at("sequenceId").get<std::uint32_t>();
    node.released = n.at("released").get<bool>();
    if (n.contains("nodePosition")) {
      const json& p = n["nodePosition"];
      node.position = NodePosition{p.at("x").get<double>(), p.at("y").get<double>(), p.at("mapId").get<std::string>()};
    }
    node.actions = get_actions(n.at("actions"));
    o.nodes.push_back(std::move(node));
  }
  for (const json& e : j.at("edges")) {
    OrderEdge edge;
    edge.edge_id = e.at("edgeId").get<std::string>();
    edge.sequence_id = e.at("sequenceId").get<std::uint32_t>();
    edge.released = e.at("released").get<bool>();
    edge.start_node_id = e.at("startNodeId").get<std::string>();
    edge.end_node_id = e.at("endNodeId").get<std::string>();
    if (e.contains("maxSpeed")) edge.max_speed = e["maxSpeed"].get<double>();
    if (e.contains("length")) edge.length = e["length"].get<double>();
    edge.actions = get_actions(e.at("actions"));
    o.edges.push_back(std::move(edge));
  }
  return o;
}

InstantActions instant_actions_from_json(const json& j) {
  InstantActions a;
  a.header = get_header(j);
  a.actions = get_actions(j.at("actions"));
  return a;
}

State state_from_json(const json& j) {
  State s;
  s.header = get_header(j);
  s.order_id = j.at("orderId").get<std::string>();
  s.order_update_id = j.at("orderUpdateId").get<std::uint32_t>();
  s.last_node_id = j.at("lastNodeId").get<std::string>();
  s.last_node_sequence_id = j.at("lastNodeSequenceId").get<std::uint32_t>();
  for (const json& n : j.at("nodeStates"))
    s.node_states.push_back({n.at("nodeId").get<std::string>(), n.at("sequenceId").get<std::uint32_t>(),
                             n.at("released").get<bool>()});
  for (const json& e : j.at("edgeStates"))
    s.edge_states.push_back({e.at("edgeId").get<std::string>(), e.at("sequenceId").get<std::uint32_t>(),
                             e.at("released").get<bool>()});
  if (j.contains("agvPosition")) {
    const json& p = j["agvPosition"];
    s.position = AgvPosition{p.at("x").get<double>(), p.at("y").get<double>(), p.at("theta").get<double>(),
                             p.at("mapId").get<std::string>(), p.at("positionInitialized").get<bool>()};
  }
  s.driving = j.at("driving").get<bool>();
  s.paused = j.value("paused", false);
  for (const json& a : j.at("actionStates"))
    s.action_states.push_back({a.at("actionId").get<std::string>(), a.value("actionType", std::string()),
                               a.at("actionStatus").get<std::string>(), a.value("resultDescription", std::string())});
  s.battery_charge = j.at("batteryState").at("batteryCharge").get<double>();
  s.charging = j.at("batteryState").at("charging").get<bool>();
  s.operating_mode = j.at("operatingMode").get<std::string>();
  for (const json& e : j.at("errors")) {
    Error error{e.at("errorType").get<std::string>(), e.at("errorLevel").get<std::string>(),
                e.value("errorDescription", std::string()), {}};
    for (const json& r : e.value("errorReferences", json::array()))
      error.references.push_back({r.at("referenceKey").get<std::string>(), r.at("referenceValue").get<std::string>()});
    s.errors.push_back(std::move(error));
  }
  s.e_stop = j.at("safetyState").at("eStop").get<std::string>();
  s.field_violation = j.at("safetyState").at("fieldViolation").get<bool>();
  return s;
}

Connection connection_from_json(const json& j) {
  return {get_header(j), j.at("connectionState").get<std::string>()};
}

std::string timestamp_now() {
  const auto now = std::chrono::system_clock::now();
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(now.time_since_epoch()).count() % 1000000;
  return fmt::format("{:%Y-%m-%dT%H:%M:%S}.{:06d}Z", fmt::gmtime(std::chrono::system_clock::to_time_t(now)), us);
}

}  // namespace agvroute::vda5050
