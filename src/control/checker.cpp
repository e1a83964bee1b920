#include "control/checker.hpp"

#include <map>
#include <set>

#include <fmt/format.h>

namespace agvroute {

int count_step_violations(const Plant& plant, const std::vector<int>& before, const std::vector<int>& after) {
  int violations = 0;
  std::map<int, int> at_node;
  std::map<int, int> on_segment;
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (++at_node[after[i]] == 2) ++violations;
    if (before[i] == after[i]) continue;
    const int arc = plant.arc_between(before[i], after[i]);
    if (arc < 0) {
      ++violations;
      continue;
    }
    if (++on_segment[plant.arc(arc).segment] == 2) ++violations;
  }
  return violations;
}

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
  long moved = 0;
  for (std::size_t t = 1; t < at.size(); ++t) {
    report.collisions += count_step_violations(plant, at[t - 1], at[t]);
    for (std::size_t i = 0; i < agvs; ++i) moved += at[t][i] != at[t - 1][i];
  }
  report.working_rate = report.steps == 0 ? 0 : static_cast<double>(moved) / (static_cast<double>(agvs) * report.steps);

  std::map<int, std::pair<int, int>> task_nodes;  // id -> (pickup, dropoff) node indices
  for (const auto& task : trace.at("tasks"))
    task_nodes[task.at("id").get<int>()] = {plant.find(task.at("pickup")), plant.find(task.at("dropoff"))};
  // Walk each AGV's positions through the tasks it was handed, in order: it picks up at the
  // first visit of the pick-up after being assigned, and completes at the first visit of the
  // drop-off after that. Then compare with the events the simulator wrote.
  std::vector<std::vector<std::pair<int, int>>> handed(agvs);  // (time, task)
  std::set<std::tuple<int, int, std::string, int>> recorded;
  for (const auto& event : trace.at("events")) {
    const int t = event.at("t"), agv = event.at("agv"), task = event.at("task");
    const std::string type = event.at("type");
    recorded.insert({t, agv, type, task});
    if (type == "assigned") handed.at(agv).push_back({t, task});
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
      while (t < static_cast<int>(at.size()) && at[t][i] != pickup) ++t;
      if (t >= static_cast<int>(at.size())) break;
      derived.insert({t, static_cast<int>(i), "picked_up", task});
      while (t < static_cast<int>(at.size()) && at[t][i] != dropoff) ++t;
      if (t >= static_cast<int>(at.size())) break;
      derived.insert({t, static_cast<int>(i), "completed", task});
      ++report.completed_tasks;
      if (k + 1 < handed[i].size() && handed[i][k + 1].first != t)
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
