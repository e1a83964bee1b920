#include "control/interlock.hpp"

#include <unordered_map>

namespace agvroute {

InterlockResult interlock(const Plant& plant, const InterlockInput& in) {
  const std::vector<int>& before = *in.before;
  const std::vector<int>& wanted = *in.wanted;
  const int n = static_cast<int>(before.size());
  InterlockResult result{before, std::vector<bool>(n, false)};
  std::vector<int> segment(n, -1);  // segment each mover uses
  for (int i = 0; i < n; ++i) {
    if (wanted[i] == before[i] || !(*in.may_move)[i]) continue;
    const int arc = plant.arc_between(before[i], wanted[i]);
    const bool blocked = arc < 0 || (in.node_blocked && (*in.node_blocked)[wanted[i]]) ||
                         (in.segment_blocked && (*in.segment_blocked)[plant.arc(arc).segment]);
    if (blocked) {
      result.held[i] = true;
      continue;
    }
    result.after[i] = wanted[i];
    segment[i] = plant.arc(arc).segment;
  }
  auto stop = [&](int i) {
    result.after[i] = before[i];
    result.held[i] = true;
    segment[i] = -1;
  };
  for (bool changed = true; changed;) {
    changed = false;
    std::unordered_map<int, int> on_node, on_segment;  // how many AGVs after the step / use it
    for (int i = 0; i < n; ++i) {
      ++on_node[result.after[i]];
      if (segment[i] >= 0) ++on_segment[segment[i]];
    }
    for (int i = 0; i < n; ++i) {
      if (result.after[i] == before[i]) continue;
      if (on_node[result.after[i]] > 1 || on_segment[segment[i]] > 1) {
        stop(i);
        changed = true;
      }
    }
  }
  return result;
}

}  // namespace agvroute
