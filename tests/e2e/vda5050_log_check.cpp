// Checks a `serve --log` file independently of the master control: every message that was
// not marked ignored must pass its VDA 5050 validator, and the AGVs' reported positions,
// replayed in the order of their timestamps, must show no collision by the step checker
// (control/checker.hpp). Prints one JSON object:
//   {"messages", "invalid", "ignored", "states", "collisions", "drops_finished", "first_invalid",
//    "first_collision", "last_drop_ms": [ms of each finished drop]}
// With a `fleet-sim --trace` file it also replays the AGVs' positions step by step
// ("trace_collisions", "trace_steps"): exact even where reports were lost to a broker restart.
// Usage: vda5050_log_check LOG [FLEET_TRACE]
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/checker.hpp"
#include "plant/plant.hpp"
#include "vda5050/topics.hpp"
#include "vda5050/validator.hpp"

using namespace agvroute;
using nlohmann::json;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: vda5050_log_check LOG [FLEET_TRACE]\n";
    return 2;
  }
  const Plant plant = Plant::default_plant();
  std::ifstream in(argv[1]);
  json report = {{"messages", 0}, {"invalid", 0}, {"ignored", 0}, {"states", 0}, {"collisions", 0}, {"drops_finished", 0}};
  std::vector<std::tuple<std::string, std::string, int>> states;  // timestamp, serial, node
  std::set<std::string> drops;
  json drop_ms = json::array();
  std::string line;
  while (std::getline(in, line)) {
    const json m = json::parse(line, nullptr, false);
    if (m.is_discarded()) continue;
    report["messages"] = report["messages"].get<int>() + 1;
    if (m.value("ignored", false)) {
      report["ignored"] = report["ignored"].get<int>() + 1;
      continue;
    }
    const auto topic = vda5050::parse_topic(m.value("topic", ""));
    const json p = json::parse(m.value("payload", ""), nullptr, false);
    std::vector<std::string> problems = {"not a VDA 5050 topic or not JSON"};
    if (topic && !p.is_discarded()) problems = vda5050::validate(topic->kind, p);
    if (!problems.empty()) {
      report["invalid"] = report["invalid"].get<int>() + 1;
      if (!report.contains("first_invalid")) report["first_invalid"] = m.value("topic", "") + ": " + problems.front();
      continue;
    }
    if (topic->kind != vda5050::TopicKind::state) continue;
    report["states"] = report["states"].get<int>() + 1;
    states.emplace_back(p["timestamp"], p["serialNumber"], plant.find_text(p["lastNodeId"].get<std::string>()));
    for (const json& a : p["actionStates"])
      if (a.value("actionType", "") == "drop" && a["actionStatus"] == "FINISHED" &&
          drops.insert(a["actionId"].get<std::string>()).second)
        drop_ms.push_back(m["ms"]);
  }
  std::stable_sort(states.begin(), states.end(),
                   [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
  std::map<std::string, int> index;
  std::vector<int> at;
  int collisions = 0;
  for (const auto& [time, serial, node] : states) {
    if (node < 0) continue;
    auto it = index.find(serial);
    if (it == index.end()) {
      index[serial] = static_cast<int>(at.size());
      std::vector<int> before = at;
      at.push_back(node);
      before.push_back(node);
      collisions += count_step_violations(plant, before, at);
      continue;
    }
    if (at[it->second] == node) continue;
    std::vector<int> after = at;
    after[it->second] = node;
    const int v = count_step_violations(plant, at, after);
    if (v > 0 && !report.contains("first_collision"))
      report["first_collision"] = time + " " + serial + " -> " + plant.id_text(node);
    collisions += v;
    at = std::move(after);
  }
  report["collisions"] = collisions;
  if (argc > 2) {
    std::ifstream t(argv[2]);
    std::vector<int> before;
    int steps = 0, trace_collisions = 0;
    while (std::getline(t, line)) {
      const json step = json::parse(line, nullptr, false);
      if (step.is_discarded()) continue;
      std::vector<int> now;
      for (const json& id : step["nodes"]) now.push_back(plant.find(id));
      if (!before.empty()) trace_collisions += count_step_violations(plant, before, now);
      before = std::move(now);
      ++steps;
    }
    report["trace_steps"] = steps;
    report["trace_collisions"] = trace_collisions;
  }
  report["drops_finished"] = static_cast<int>(drops.size());
  report["drop_ms"] = drop_ms;
  std::cout << report.dump() << "\n";
  return 0;
}
