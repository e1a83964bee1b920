#pragma once
// Independent checks of executed motion, written apart from the planner: they look only at
// where AGVs were, step by step, and at the plant's roads — not at routes, claims or solvers.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plant/plant.hpp"

namespace agvroute {

// Violations in one step from `before` to `after` (node indices, one per AGV): a move along
// no arc, two AGVs on one node, or two AGVs crossing one road segment (head-on swap). AGVs
// marked in `jumped` were put down by hand (a manual move): only their node is checked.
int count_step_violations(const Plant& plant, const std::vector<int>& before, const std::vector<int>& after,
                          const std::vector<bool>* jumped = nullptr);

struct ReplayReport {
  int steps = 0;
  int completed_tasks = 0;
  double working_rate = 0;
  int collisions = 0;
  std::vector<std::string> errors;  // events that the positions do not bear out
};

// Replays a trace (agvroute-trace/1) on the plant it was recorded on: recomputes the
// working rate and the tasks completed from the positions alone, using only the order in
// which tasks were handed out, and checks every event against what the positions show.
// With faults, it also checks that no broken-down AGV moved, that nobody entered a blocked
// node or segment, and that only the manual moves the trace lists jumped.
ReplayReport replay_trace(const Plant& plant, const nlohmann::json& trace);

}  // namespace agvroute
