#pragma once
// VDA 5050 2.0 messages as this project sends and reads them: order, instantActions, state and
// connection (VDA/VDMA, "VDA 5050 - Interface for the communication between automated guided
// vehicles (AGV) and a master control", version 2.0, sections 6.2-6.13). Only the fields the
// master control and the virtual AGVs use are modelled; to_json writes what the standard
// requires for each, and the *_from_json readers expect a message that passed its validator
// (vda5050/validator.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace agvroute::vda5050 {

inline constexpr const char* kVersion = "2.0.0";

struct Header {
  std::uint32_t header_id = 0;
  std::string timestamp;  // ISO 8601, UTC ("2026-01-01T12:00:00.000000Z")
  std::string version = kVersion;
  std::string manufacturer, serial_number;
};

struct ActionParameter {
  std::string key;
  nlohmann::json value;
};

struct Action {
  std::string action_type, action_id;
  std::string blocking_type = "HARD";  // NONE | SOFT | HARD
  std::vector<ActionParameter> parameters;
};

struct NodePosition {
  double x = 0, y = 0;
  std::string map_id;
};

struct OrderNode {
  std::string node_id;
  std::uint32_t sequence_id = 0;
  bool released = false;
  std::optional<NodePosition> position;
  std::vector<Action> actions;
};

struct OrderEdge {
  std::string edge_id;
  std::uint32_t sequence_id = 0;
  bool released = false;
  std::string start_node_id, end_node_id;
  std::optional<double> max_speed, length;
  std::vector<Action> actions;
};

struct Order {
  Header header;
  std::string order_id;
  std::uint32_t order_update_id = 0;
  std::vector<OrderNode> nodes;
  std::vector<OrderEdge> edges;
};

struct InstantActions {
  Header header;
  std::vector<Action> actions;
};

struct NodeState {
  std::string node_id;
  std::uint32_t sequence_id = 0;
  bool released = false;
};

struct EdgeState {
  std::string edge_id;
  std::uint32_t sequence_id = 0;
  bool released = false;
};

struct ActionState {
  std::string action_id, action_type;
  std::string status = "WAITING";  // WAITING | INITIALIZING | RUNNING | PAUSED | FINISHED | FAILED
  std::string result_description;
};

struct ErrorReference {
  std::string key, value;
};

struct Error {
  std::string type;
  std::string level = "WARNING";  // WARNING | FATAL
  std::string description;
  std::vector<ErrorReference> references;
};

struct AgvPosition {
  double x = 0, y = 0, theta = 0;
  std::string map_id;
  bool initialized = true;
};

struct State {
  Header header;
  std::string order_id;
  std::uint32_t order_update_id = 0;
  std::string last_node_id;
  std::uint32_t last_node_sequence_id = 0;
  std::vector<NodeState> node_states;
  std::vector<EdgeState> edge_states;
  std::optional<AgvPosition> position;
  bool driving = false, paused = false;
  std::vector<ActionState> action_states;
  double battery_charge = 100;
  bool charging = false;
  std::string operating_mode = "AUTOMATIC";
  std::vector<Error> errors;
  std::string e_stop = "NONE";
  bool field_violation = false;
};

struct Connection {
  Header header;
  std::string connection_state = "ONLINE";  // ONLINE | OFFLINE | CONNECTIONBROKEN
};

nlohmann::json to_json(const Order& order);
nlohmann::json to_json(const InstantActions& actions);
nlohmann::json to_json(const State& state);
nlohmann::json to_json(const Connection& connection);

Order order_from_json(const nlohmann::json& j);
InstantActions instant_actions_from_json(const nlohmann::json& j);
State state_from_json(const nlohmann::json& j);
Connection connection_from_json(const nlohmann::json& j);

// The current UTC time as the header's timestamp wants it, to the microsecond (so that the
// reports of one step can be put in the order they were made).
std::string timestamp_now();

}  // namespace agvroute::vda5050
