#include "vda5050/validator.hpp"

#include <cctype>
#include <cstdint>
#include <initializer_list>
#include <set>

#include <fmt/format.h>

namespace agvroute::vda5050 {

using nlohmann::json;

namespace {

constexpr std::uint64_t kUint32Max = 4294967295ULL;

// Collects problems while walking a message.
class Check {
 public:
  std::vector<std::string> problems;

  void fail(const std::string& path, const std::string& what) { problems.push_back(path + ": " + what); }

  static std::string at(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

  // The member `key` of object `j`, or null (a problem if `required`).
  const json* member(const json& j, const std::string& path, const std::string& key, bool required) {
    const auto it = j.find(key);
    if (it == j.end()) {
      if (required) fail(at(path, key), "missing");
      return nullptr;
    }
    return &*it;
  }
  bool object(const json& j, const std::string& path) {
    if (j.is_object()) return true;
    fail(path.empty() ? "message" : path, "must be an object");
    return false;
  }
  const json* string(const json& j, const std::string& path, const std::string& key, bool required = true,
                     bool non_empty = false) {
    const json* v = member(j, path, key, required);
    if (!v) return nullptr;
    if (!v->is_string()) {
      fail(at(path, key), "must be a string");
      return nullptr;
    }
    if (non_empty && v->get_ref<const std::string&>().empty()) fail(at(path, key), "must not be empty");
    return v;
  }
  const json* uint32(const json& j, const std::string& path, const std::string& key, bool required = true) {
    const json* v = member(j, path, key, required);
    if (!v) return nullptr;
    const bool in_range = v->is_number_unsigned() ? v->get<std::uint64_t>() <= kUint32Max
                          : v->is_number_integer() ? v->get<std::int64_t>() >= 0 &&
                                                         v->get<std::int64_t>() <= static_cast<std::int64_t>(kUint32Max)
                                                   : false;
    if (!in_range) {
      fail(at(path, key), "must be an integer from 0 to 4294967295");
      return nullptr;
    }
    return v;
  }
  const json* number(const json& j, const std::string& path, const std::string& key, bool required = true) {
    const json* v = member(j, path, key, required);
    if (!v) return nullptr;
    if (!v->is_number()) {
      fail(at(path, key), "must be a number");
      return nullptr;
    }
    return v;
  }
  void number_in(const json& j, const std::string& path, const std::string& key, bool required, double lo, double hi) {
    const json* v = number(j, path, key, required);
    if (v && (v->get<double>() < lo || v->get<double>() > hi)) fail(at(path, key), fmt::format("must be in [{}, {}]", lo, hi));
  }
  const json* boolean(const json& j, const std::string& path, const std::string& key, bool required = true) {
    const json* v = member(j, path, key, required);
    if (!v) return nullptr;
    if (!v->is_boolean()) {
      fail(at(path, key), "must be true or false");
      return nullptr;
    }
    return v;
  }
  void one_of(const json& j, const std::string& path, const std::string& key, bool required,
              std::initializer_list<const char*> values) {
    const json* v = string(j, path, key, required);
    if (!v) return;
    for (const char* value : values)
      if (v->get_ref<const std::string&>() == value) return;
    std::string list;
    for (const char* value : values) list += (list.empty() ? "" : ", ") + std::string(value);
    fail(at(path, key), "must be one of " + list);
  }
  const json* array(const json& j, const std::string& path, const std::string& key, bool required = true) {
    const json* v = member(j, path, key, required);
    if (!v) return nullptr;
    if (!v->is_array()) {
      fail(at(path, key), "must be an array");
      return nullptr;
    }
    return v;
  }
  // Each element an object, checked by `item(element, its path)`.
  template <typename F>
  void objects(const json& j, const std::string& path, const std::string& key, bool required, F item) {
    const json* list = array(j, path, key, required);
    if (!list) return;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string p = fmt::format("{}[{}]", at(path, key), i);
      if (object((*list)[i], p)) item((*list)[i], p);
    }
  }
};

// YYYY-MM-DDTHH:MM:SS, optional fraction, then Z or +hh:mm / -hh:mm (ISO 8601 as the standard uses it).
bool iso8601(const std::string& s) {
  auto digits = [&](std::size_t from, std::size_t n) {
    if (from + n > s.size()) return false;
    for (std::size_t i = from; i < from + n; ++i)
      if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    return true;
  };
  if (!digits(0, 4) || s.size() < 20 || s[4] != '-' || !digits(5, 2) || s[7] != '-' || !digits(8, 2) || s[10] != 'T' ||
      !digits(11, 2) || s[13] != ':' || !digits(14, 2) || s[16] != ':' || !digits(17, 2))
    return false;
  std::size_t i = 19;
  if (i < s.size() && s[i] == '.') {
    ++i;
    const std::size_t start = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    if (i == start) return false;
  }
  if (i < s.size() && s[i] == 'Z') return i + 1 == s.size();
  return i + 6 == s.size() && (s[i] == '+' || s[i] == '-') && digits(i + 1, 2) && s[i + 3] == ':' && digits(i + 4, 2);
}

void header(Check& c, const json& j) {
  c.uint32(j, "", "headerId");
  if (const json* t = c.string(j, "", "timestamp"); t && !iso8601(t->get<std::string>()))
    c.fail("timestamp", "must be an ISO 8601 time (YYYY-MM-DDTHH:MM:SS.sssZ)");
  if (const json* v = c.string(j, "", "version", true, true); v && v->get<std::string>().rfind("2.", 0) != 0)
    c.fail("version", "must be a 2.x version");
  c.string(j, "", "manufacturer", true, true);
  c.string(j, "", "serialNumber", true, true);
}

void action(Check& c, const json& a, const std::string& path, std::set<std::string>* ids) {
  c.string(a, path, "actionType", true, true);
  if (const json* id = c.string(a, path, "actionId", true, true); id && ids && !ids->insert(id->get<std::string>()).second)
    c.fail(Check::at(path, "actionId"), "is used twice");
  c.string(a, path, "actionDescription", false);
  c.one_of(a, path, "blockingType", true, {"NONE", "SOFT", "HARD"});
  c.objects(a, path, "actionParameters", false, [&](const json& p, const std::string& pp) {
    c.string(p, pp, "key", true, true);
    if (const json* v = c.member(p, pp, "value", true); v && v->is_null()) c.fail(Check::at(pp, "value"), "must not be null");
  });
}

void node_position(Check& c, const json& n, const std::string& path) {
  const json* p = c.member(n, path, "nodePosition", false);
  if (!p) return;
  const std::string pp = Check::at(path, "nodePosition");
  if (!c.object(*p, pp)) return;
  c.number(*p, pp, "x");
  c.number(*p, pp, "y");
  c.number_in(*p, pp, "theta", false, -3.14159266, 3.14159266);
  c.number_in(*p, pp, "allowedDeviationXY", false, 0, 1e300);
  c.number_in(*p, pp, "allowedDeviationTheta", false, 0, 3.14159266);
  c.string(*p, pp, "mapId", true, true);
  c.string(*p, pp, "mapDescription", false);
}

std::uint64_t seq(const json& item) {
  const auto it = item.find("sequenceId");
  if (it == item.end() || !it->is_number_integer()) return ~0ULL;
  return it->is_number_unsigned() ? it->get<std::uint64_t>() : static_cast<std::uint64_t>(it->get<std::int64_t>());
}

bool released(const json& item) {
  const auto it = item.find("released");
  return it != item.end() && it->is_boolean() && it->get<bool>();
}

std::string text(const json& item, const char* key) {
  const auto it = item.find(key);
  return it != item.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// Section 6.6's graph rules, on nodes and edges whose fields passed the type checks.
void order_graph(Check& c, const json& nodes, const json& edges) {
  if (nodes.empty()) {
    c.fail("nodes", "must hold at least one node");
    return;
  }
  if (edges.size() + 1 != nodes.size()) {
    c.fail("edges", fmt::format("{} edges for {} nodes (must be one fewer)", edges.size(), nodes.size()));
    return;
  }
  if (!released(nodes[0])) c.fail("nodes[0].released", "the first node must be released");
  bool horizon = false;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::uint64_t s = seq(nodes[i]);
    if (s != ~0ULL && s % 2 != 0) c.fail(fmt::format("nodes[{}].sequenceId", i), "must be even");
    if (i > 0 && s != ~0ULL && seq(nodes[i - 1]) != ~0ULL && s <= seq(nodes[i - 1]))
      c.fail(fmt::format("nodes[{}].sequenceId", i), "must be greater than the node before");
    if (!released(nodes[i])) horizon = true;
    else if (horizon) c.fail(fmt::format("nodes[{}].released", i), "a released node after an unreleased one");
  }
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const json& e = edges[k];
    const std::string p = fmt::format("edges[{}]", k);
    const std::uint64_t s = seq(e);
    if (s != ~0ULL && s % 2 != 1) c.fail(p + ".sequenceId", "must be odd");
    if (s != ~0ULL && (s != seq(nodes[k]) + 1 || s + 1 != seq(nodes[k + 1])))
      c.fail(p + ".sequenceId", "must lie between the sequenceIds of the nodes it joins");
    if (text(e, "startNodeId") != text(nodes[k], "nodeId"))
      c.fail(p + ".startNodeId", fmt::format("must be nodes[{}].nodeId", k));
    if (text(e, "endNodeId") != text(nodes[k + 1], "nodeId"))
      c.fail(p + ".endNodeId", fmt::format("must be nodes[{}].nodeId", k + 1));
    if (released(e) != released(nodes[k + 1]))
      c.fail(p + ".released", "an edge is released exactly when the node it leads to is (the base ends on a node)");
  }
}

}  // namespace

std::vector<std::string> validate_order(const json& j) {
  Check c;
  if (!c.object(j, "")) return c.problems;
  header(c, j);
  c.string(j, "", "orderId", true, true);
  c.uint32(j, "", "orderUpdateId");
  c.string(j, "", "zoneSetId", false);
  std::set<std::string> action_ids;
  c.objects(j, "", "nodes", true, [&](const json& n, const std::string& p) {
    c.string(n, p, "nodeId", true, true);
    c.uint32(n, p, "sequenceId");
    c.string(n, p, "nodeDescription", false);
    c.boolean(n, p, "released");
    node_position(c, n, p);
    c.objects(n, p, "actions", true, [&](const json& a, const std::string& ap) { action(c, a, ap, &action_ids); });
  });
  c.objects(j, "", "edges", true, [&](const json& e, const std::string& p) {
    c.string(e, p, "edgeId", true, true);
    c.uint32(e, p, "sequenceId");
    c.string(e, p, "edgeDescription", false);
    c.boolean(e, p, "released");
    c.string(e, p, "startNodeId", true, true);
    c.string(e, p, "endNodeId", true, true);
    c.number_in(e, p, "maxSpeed", false, 0, 1e300);
    c.number(e, p, "maxHeight", false);
    c.number(e, p, "minHeight", false);
    c.number_in(e, p, "orientation", false, -3.14159266, 3.14159266);
    c.one_of(e, p, "orientationType", false, {"GLOBAL", "TANGENTIAL"});
    c.string(e, p, "direction", false);
    c.boolean(e, p, "rotationAllowed", false);
    c.number_in(e, p, "maxRotationSpeed", false, 0, 1e300);
    c.number_in(e, p, "length", false, 0, 1e300);
    if (const json* t = c.member(e, p, "trajectory", false); t && !t->is_object()) c.fail(p + ".trajectory", "must be an object");
    c.objects(e, p, "actions", true, [&](const json& a, const std::string& ap) { action(c, a, ap, &action_ids); });
  });
  if (c.problems.empty()) order_graph(c, j["nodes"], j["edges"]);
  return c.problems;
}

std::vector<std::string> validate_instant_actions(const json& j) {
  Check c;
  if (!c.object(j, "")) return c.problems;
  header(c, j);
  std::set<std::string> ids;
  c.objects(j, "", "actions", true, [&](const json& a, const std::string& p) { action(c, a, p, &ids); });
  return c.problems;
}

std::vector<std::string> validate_state(const json& j) {
  Check c;
  if (!c.object(j, "")) return c.problems;
  header(c, j);
  c.string(j, "", "orderId");  // empty when the AGV has had no order
  c.uint32(j, "", "orderUpdateId");
  c.string(j, "", "zoneSetId", false);
  c.string(j, "", "lastNodeId");  // empty until the AGV has passed a node
  c.uint32(j, "", "lastNodeSequenceId");
  c.objects(j, "", "nodeStates", true, [&](const json& n, const std::string& p) {
    c.string(n, p, "nodeId", true, true);
    if (const json* s = c.uint32(n, p, "sequenceId"); s && s->get<std::uint64_t>() % 2 != 0)
      c.fail(p + ".sequenceId", "must be even");
    c.string(n, p, "nodeDescription", false);
    c.boolean(n, p, "released");
    node_position(c, n, p);
  });
  c.objects(j, "", "edgeStates", true, [&](const json& e, const std::string& p) {
    c.string(e, p, "edgeId", true, true);
    if (const json* s = c.uint32(e, p, "sequenceId"); s && s->get<std::uint64_t>() % 2 != 1)
      c.fail(p + ".sequenceId", "must be odd");
    c.string(e, p, "edgeDescription", false);
    c.boolean(e, p, "released");
  });
  if (const json* p = c.member(j, "", "agvPosition", false); p && c.object(*p, "agvPosition")) {
    c.number(*p, "agvPosition", "x");
    c.number(*p, "agvPosition", "y");
    c.number_in(*p, "agvPosition", "theta", true, -3.14159266, 3.14159266);
    c.string(*p, "agvPosition", "mapId", true, true);
    c.boolean(*p, "agvPosition", "positionInitialized");
    c.number_in(*p, "agvPosition", "localizationScore", false, 0, 1);
    c.number_in(*p, "agvPosition", "deviationRange", false, 0, 1e300);
  }
  if (const json* v = c.member(j, "", "velocity", false); v && c.object(*v, "velocity")) {
    c.number(*v, "velocity", "vx", false);
    c.number(*v, "velocity", "vy", false);
    c.number(*v, "velocity", "omega", false);
  }
  c.array(j, "", "loads", false);
  c.boolean(j, "", "driving");
  c.boolean(j, "", "paused", false);
  c.boolean(j, "", "newBaseRequest", false);
  c.number_in(j, "", "distanceSinceLastNode", false, 0, 1e300);
  c.objects(j, "", "actionStates", true, [&](const json& a, const std::string& p) {
    c.string(a, p, "actionId", true, true);
    c.string(a, p, "actionType", false);
    c.string(a, p, "actionDescription", false);
    c.one_of(a, p, "actionStatus", true, {"WAITING", "INITIALIZING", "RUNNING", "PAUSED", "FINISHED", "FAILED"});
    c.string(a, p, "resultDescription", false);
  });
  if (const json* b = c.member(j, "", "batteryState", true); b && c.object(*b, "batteryState")) {
    c.number_in(*b, "batteryState", "batteryCharge", true, 0, 100);
    c.number(*b, "batteryState", "batteryVoltage", false);
    c.number_in(*b, "batteryState", "batteryHealth", false, 0, 100);
    c.boolean(*b, "batteryState", "charging");
    c.number_in(*b, "batteryState", "reach", false, 0, 1e300);
  }
  c.one_of(j, "", "operatingMode", true, {"AUTOMATIC", "SEMIAUTOMATIC", "MANUAL", "SERVICE", "TEACHIN"});
  c.objects(j, "", "errors", true, [&](const json& e, const std::string& p) {
    c.string(e, p, "errorType", true, true);
    c.objects(e, p, "errorReferences", false, [&](const json& r, const std::string& rp) {
      c.string(r, rp, "referenceKey", true, true);
      c.string(r, rp, "referenceValue");
    });
    c.string(e, p, "errorDescription", false);
    c.one_of(e, p, "errorLevel", true, {"WARNING", "FATAL"});
  });
  c.objects(j, "", "information", false, [&](const json& i, const std::string& p) {
    c.string(i, p, "infoType", true, true);
    c.string(i, p, "infoDescription", false);
    c.one_of(i, p, "infoLevel", true, {"DEBUG", "INFO"});
  });
  if (const json* s = c.member(j, "", "safetyState", true); s && c.object(*s, "safetyState")) {
    c.one_of(*s, "safetyState", "eStop", true, {"AUTOACK", "MANUAL", "REMOTE", "NONE"});
    c.boolean(*s, "safetyState", "fieldViolation");
  }
  return c.problems;
}

std::vector<std::string> validate_connection(const json& j) {
  Check c;
  if (!c.object(j, "")) return c.problems;
  header(c, j);
  c.one_of(j, "", "connectionState", true, {"ONLINE", "OFFLINE", "CONNECTIONBROKEN"});
  return c.problems;
}

std::vector<std::string> validate(TopicKind kind, const json& j) {
  switch (kind) {
    case TopicKind::order: return validate_order(j);
    case TopicKind::instant_actions: return validate_instant_actions(j);
    case TopicKind::state: return validate_state(j);
    case TopicKind::connection: return validate_connection(j);
    case TopicKind::visualization:
    case TopicKind::factsheet: {
      Check c;
      if (c.object(j, "")) header(c, j);
      return c.problems;
    }
  }
  return {"message: unknown topic"};
}

}  // namespace agvroute::vda5050
