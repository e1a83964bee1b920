#include "control/checker.hpp"

#include <algorithm>

#include <map>
#include <set>

#include <fmt/format.h>

namespace agvroute {

int count_step_violations(const Plant& plant, const std::vector<int>& before, const std::vector<int>& after,
                          const std::vector<bool>* jumped) {
  int violations = 0;
  std::map<int, int> at_node;
  std::map<int, int> on_segment;
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (++at_node[after[i]] == 2) ++violations;
    if (before[i] == after[i] || (jumped && (*jumped)[i])) continue;
    const int arc = plant.arc_between(before[i], after[i]);
    if (arc < 0) {
      ++violations;
      continue;
    }
    if (++on_segment[plant.arc(arc).segment] == 2) ++violations;
  }
  return violations;
}

namespace {

// [t][agv]: whether the AGV was put down by hand after step t (trace "faults".manual_moves).
std::vector<std::vector<bool>> manual_jumps(const nlohmann::json& trace, std::size_t steps, std::size_t agvs) {
  std::vector<std::vector<bool>> jumped(steps, std::vector<bool>(agvs, false));
  if (!trace.contains("faults")) return jumped;
  for (const auto& m : trace["faults"].value("manual_moves", nlohmann::json::array())) {
    const int t = m.at("t"), agv = m.at("agv");
    if (m.value("done", false) && t >= 0 && t < static_cast<int>(steps) && agv >= 0 && agv < static_cast<int>(agvs))
      jumped[t][agv] = true;
  }
  return jumped;
}

// Broken-down AGVs stand still; nobody enters a blocked node or uses a blocked segment.
void check_fault_windows(const Plant& plant, const nlohmann::json& trace, const std::vector<std::vector<int>>& at,
                         const std::vector<std::vector<bool>>& jumped, ReplayReport& report) {
  if (!trace.contains("faults")) return;
  const auto& faults = trace["faults"];
  const int last = static_cast<int>(at.size()) - 1;
  for (const auto& b : faults.value("breakdowns", nlohmann::json::array())) {
    const int agv = b.at("agv"), from = b.at("from"), to = b.at("to");
    for (int t = std::max(1, from); t < to && t <= last; ++t)
      if (at[t][agv] != at[t - 1][agv] && !jumped[t][agv])
        report.errors.push_back(fmt::format("AGV {} moved in step {} while broken down", agv, t));
  }
  for (const auto& w : faults.value("blocked", nlohmann::json::array())) {
    const int from = w.at("from"), to = w.at("to");
    const int node = w.contains("node") ? plant.find(w["node"]) : -1;
    const int segment = w.value("segment", -1);
    for (int t = std::max(1, from); t < to && t <= last; ++t)
      for (std::size_t i = 0; i < at[t].size(); ++i) {
        if (at[t][i] == at[t - 1][i] || jumped[t][i]) continue;
        const int arc = plant.arc_between(at[t - 1][i], at[t][i]);
        if (at[t][i] == node || (arc >= 0 && plant.arc(arc).segment == segment))
          report.errors.push_back(fmt::format("AGV {} used a blocked {} in step {}", i, node >= 0 ? "node" : "segment", t));
      }
  }
}

// When an AGV that finishes a task at t takes its next one: at once, or, when it has broken
// down by then and stays broken in the next step, in the last step of its breakdown (trace
// "faults".breakdowns; a breakdown is known from the step it starts in).
int free_after(const nlohmann::json& trace, int agv, int t) {
  if (!trace.contains("faults")) return t;
  for (bool moved = true; moved;) {
    moved = false;
    for (const auto& b : trace["faults"].value("breakdowns", nlohmann::json::array()))
      if (b.at("agv") == agv && b.at("from").get<int>() <= t && t + 1 < b.at("to").get<int>()) {
        t = b.at("to").get<int>() - 1;
        moved = true;
      }
  }
  return t;
}

}  // namespace

ReplayReport replay_trace(const Plant& plant, const nlohmann::json& trace) {
  ReplayReport report;
  const auto& positions = trace.at("positions");
  std::vector<std::vector<int>> at;  // node indices
  for (const auto& row : positions) {
    std::vector<int> step;
    for (const auto& id : row) {
      const int index = plant.find(id);
      if (index < 0) {
        report.errors.push_back(fmt::format("unknown node id {} in positions", id.dump()));
        return report;
      }
      step.push_back(index);
    }
    at.push_back(std::move(step));
  }
  if (at.empty()) return report;
  const std::size_t agvs = at.front().size();
  report.steps = static_cast<int>(at.size()) - 1;
  const auto jumped = manual_jumps(trace, at.size(), agvs);
  long moved = 0;
  for (std::size_t t = 1; t < at.size(); ++t) {
    report.collisions += count_step_violations(plant, at[t - 1], at[t], &jumped[t]);
    for (std::size_t i = 0; i < agvs; ++i) moved += at[t][i] != at[t - 1][i];
  }
  check_fault_windows(plant, trace, at, jumped, report);
  report.working_rate = report.steps == 0 ? 0 : static_cast<double>(moved) / (static_cast<double>(agvs) * report.steps);

  std::map<int, std::pair<int, int>> task_nodes;  // id -> (pickup, dropoff) node indices
  for (const auto& task : trace.at("tasks"))
    task_nodes[task.at("id").get<int>()] = {plant.find(task.at("pickup")), plant.find(task.at("dropoff"))};
  // Walk each AGV's positions through the tasks it was handed, in order: it picks up at the
  // first visit of the pick-up after being assigned, and completes at the first visit of the
  // drop-off after that. Then compare with the events the simulator wrote.
  std::vector<std::vector<std::pair<int, int>>> handed(agvs);  // (time, task)
  std::map<std::pair<int, int>, std::vector<int>> released;      // (agv, task) -> times handed back
  std::set<std::tuple<int, int, std::string, int>> recorded;
  for (const auto& event : trace.at("events")) {
    const int t = event.at("t"), agv = event.at("agv"), task = event.at("task");
    const std::string type = event.at("type");
    recorded.insert({t, agv, type, task});
    if (type == "assigned") handed.at(agv).push_back({t, task});
    if (type == "released") released[{agv, task}].push_back(t);
  }
  std::set<std::tuple<int, int, std::string, int>> derived;
  for (std::size_t i = 0; i < agvs; ++i) {
    int t = handed[i].empty() ? 0 : handed[i].front().first;
    for (std::size_t k = 0; k < handed[i].size(); ++k) {
      const auto [assigned_at, task] = handed[i][k];
      derived.insert({assigned_at, static_cast<int>(i), "assigned", task});
      if (assigned_at < t) report.errors.push_back(fmt::format("AGV {} was handed task {} before finishing its last", i, task));
      t = std::max(t, assigned_at);
      const auto [pickup, dropoff] = task_nodes.at(task);
      // A task handed back (its AGV broke down) ends there, not picked up.
      auto& backs = released[{static_cast<int>(i), task}];
      const auto back = std::find_if(backs.begin(), backs.end(), [&](int r) { return r >= assigned_at; });
      const int end = back == backs.end() ? static_cast<int>(at.size()) : *back + 1;
      while (t < end && at[t][i] != pickup) ++t;
      if (back != backs.end() && t >= end) {
        derived.insert({*back, static_cast<int>(i), "released", task});
        t = end - 1;
        backs.erase(back);
        continue;
      }
      if (t >= static_cast<int>(at.size())) break;
      derived.insert({t, static_cast<int>(i), "picked_up", task});
      while (t < static_cast<int>(at.size()) && at[t][i] != dropoff) ++t;
      if (t >= static_cast<int>(at.size())) break;
      derived.insert({t, static_cast<int>(i), "completed", task});
      ++report.completed_tasks;
      if (k + 1 < handed[i].size() && handed[i][k + 1].first != free_after(trace, static_cast<int>(i), t))
        report.errors.push_back(fmt::format("AGV {} completed task {} at t={} but got its next task at t={}", i, task, t,
                                            handed[i][k + 1].first));
    }
  }
  for (const auto& e : recorded)
    if (!derived.count(e))
      report.errors.push_back(fmt::format("event t={} agv={} {} task {} is not borne out by the positions",
                                          std::get<0>(e), std::get<1>(e), std::get<2>(e), std::get<3>(e)));
  for (const auto& e : derived)
    if (!recorded.count(e))
      report.errors.push_back(fmt::format("positions show t={} agv={} {} task {} but the trace has no such event",
                                          std::get<0>(e), std::get<1>(e), std::get<2>(e), std::get<3>(e)));
  return report;
}

}  // namespace agvroute
