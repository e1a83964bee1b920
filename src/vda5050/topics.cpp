#include "vda5050/topics.hpp"

#include <array>
#include <utility>
#include <vector>

namespace agvroute::vda5050 {

namespace {
constexpr std::array<std::pair<TopicKind, const char*>, 6> kKinds = {{{TopicKind::order, "order"},
                                                                       {TopicKind::instant_actions, "instantActions"},
                                                                       {TopicKind::state, "state"},
                                                                       {TopicKind::visualization, "visualization"},
                                                                       {TopicKind::connection, "connection"},
                                                                       {TopicKind::factsheet, "factsheet"}}};
}  // namespace

std::string kind_name(TopicKind kind) {
  for (const auto& [k, name] : kKinds)
    if (k == kind) return name;
  return "";
}

bool valid_level(const std::string& level) {
  return !level.empty() && level.find_first_of("/+#") == std::string::npos;
}

std::string topic_name(const Topic& t) {
  return t.interface_name + "/" + kMajorVersion + "/" + t.manufacturer + "/" + t.serial_number + "/" + kind_name(t.kind);
}

std::string fleet_filter(const std::string& interface_name, const std::string& manufacturer, TopicKind kind) {
  return interface_name + "/" + kMajorVersion + "/" + (manufacturer.empty() ? "+" : manufacturer) + "/+/" +
         kind_name(kind);
}

std::optional<Topic> parse_topic(const std::string& name) {
  std::vector<std::string> levels;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = name.find('/', start);
    levels.push_back(name.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  if (levels.size() != 5 || levels[1] != kMajorVersion) return std::nullopt;
  for (const std::string& level : levels)
    if (!valid_level(level)) return std::nullopt;
  for (const auto& [kind, kname] : kKinds)
    if (levels[4] == kname) return Topic{levels[0], levels[2], levels[3], kind};
  return std::nullopt;
}

}  // namespace agvroute::vda5050
