#pragma once
// MQTT topics of VDA 5050 2.0 (section 6.1):
//   <interfaceName>/<majorVersion>/<manufacturer>/<serialNumber>/<topic>
// with majorVersion "v2" and topic one of order, instantActions, state, visualization,
// connection, factsheet. The topic levels may not contain '/', '+' or '#'.
#include <optional>
#include <string>

namespace agvroute::vda5050 {

enum class TopicKind { order, instant_actions, state, visualization, connection, factsheet };

inline constexpr const char* kMajorVersion = "v2";

struct Topic {
  std::string interface_name, manufacturer, serial_number;
  TopicKind kind = TopicKind::state;
};

std::string topic_name(const Topic& topic);
// "order", "instantActions", ...
std::string kind_name(TopicKind kind);
// The topic a string names, or nothing when it is not a VDA 5050 2.x topic.
std::optional<Topic> parse_topic(const std::string& name);
// Whether `level` may be one topic level (non-empty, no '/', '+', '#').
bool valid_level(const std::string& level);
// "<interface>/v2/<manufacturer or +>/+/<topic>": a subscription to that topic of every AGV.
std::string fleet_filter(const std::string& interface_name, const std::string& manufacturer, TopicKind kind);

}  // namespace agvroute::vda5050
