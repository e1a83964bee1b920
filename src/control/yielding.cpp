#include "control/yielding.hpp"

#include <algorithm>
#include <numeric>

namespace agvroute {

void YieldRule::apply(const Plant& plant, const DistanceTable& distances, std::vector<AgvPlanState>& fleet, int period,
                      int horizon, const TrafficBlocks* blocks) {
  const CorridorMap* corridors = blocks ? &blocks->corridors() : nullptr;
  const int n = static_cast<int>(fleet.size());
  std::vector<int> standing(plant.num_nodes(), -1), next(n, -1);
  std::vector<std::vector<int>> path(n);
  for (int i = 0; i < n; ++i) standing[fleet[i].node] = i;
  for (int i = 0; i < n; ++i) {
    next[i] = preferred_next(plant, distances, fleet[i].node, fleet[i].goal);
    path[i] = preferred_path(plant, distances, fleet[i].node, fleet[i].goal);
  }
  auto on_path = [&](int k, int v) { return std::find(path[k].begin(), path[k].end(), v) != path[k].end(); };
  auto still_in_the_way = [&](int i, int k) {
    if (on_path(k, fleet[i].node)) return true;
    for (int a : plant.out_arcs(fleet[i].node))
      if (on_path(k, plant.arc(a).to)) return true;
    return false;
  };
  for (int i = 0; i < n; ++i) {
    const int k = yield_to_[i];
    if (k < 0) continue;
    if (fleet[k].goal != partner_goal_[i] || fleet[i].goal < 0 || period - since_[i] >= max_periods_ ||
        !still_in_the_way(i, k))
      yield_to_[i] = -1;
  }
  const int search = 4 * horizon;
  auto siding_distance = [&](int i, int k) {
    const auto siding = siding_path(plant, fleet[i].node, fleet[k].node, path[k], search);
    return siding.empty() ? search + 1 : static_cast<int>(siding.size()) - 1;
  };
  // Whom each AGV waits for: the one on its preferred next node, else the holder of the block
  // it is heading into.
  auto waits_on = [&](int i) {
    if (fleet[i].goal < 0 || next[i] < 0) return -1;
    if (standing[next[i]] >= 0) return standing[next[i]];
    return blocks ? blocks->holder_ahead(i) : -1;
  };
  for (int i = 0; i < n; ++i) {
    const int k = waits_on(i);
    if (k < 0 || k < i || fleet[k].goal < 0 || waits_on(k) != i) continue;  // each pair once
    if (yield_to_[i] == k || yield_to_[k] == i) continue;
    const int si = siding_distance(i, k), sk = siding_distance(k, i);
    const int ci = corridors ? corridors->corridor_of(fleet[i].node) : -1;
    const int ck = corridors ? corridors->corridor_of(fleet[k].node) : -1;
    const bool i_yields = (ci < 0) != (ck < 0) ? ci < 0 : si != sk ? si < sk : fleet[i].rank < fleet[k].rank;
    const int yielder = i_yields ? i : k, other = i_yields ? k : i;
    yield_to_[yielder] = other;
    yield_to_[other] = yield_to_[other] == yielder ? -1 : yield_to_[other];
    since_[yielder] = period;
    partner_goal_[yielder] = fleet[other].goal;
  }
  // Whom each AGV must let through: the AGV it yields to, else the highest-ranked AGV whose
  // preferred next node is its node.
  std::vector<int> pusher(n, -1);
  for (int k = 0; k < n; ++k) {
    if (fleet[k].goal < 0 || next[k] < 0) continue;
    const int i = standing[next[k]];
    if (i >= 0 && (pusher[i] < 0 || fleet[k].rank > fleet[pusher[i]].rank)) pusher[i] = k;
  }
  for (int i = 0; i < n; ++i) {
    const int k = yield_to_[i] >= 0 ? yield_to_[i] : pusher[i];
    if (k < 0) continue;
    fleet[i].keep_clear = path[k];
    fleet[i].pusher_node = fleet[k].node;
    fleet[i].yielding = yield_to_[i] >= 0;
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (fleet[a].yielding != fleet[b].yielding) return fleet[a].yielding;
    return fleet[a].rank < fleet[b].rank;
  });
  for (int pos = 0; pos < n; ++pos) fleet[order[pos]].rank = static_cast<double>(pos) / n;
}

}  // namespace agvroute
