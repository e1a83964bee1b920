#include "control/task_swap.hpp"

#include <set>

namespace agvroute {

std::vector<std::pair<int, int>> uncrossing_swaps(std::vector<SwapCandidate> heading, const DistanceTable& distances) {
  std::vector<std::pair<int, int>> swaps;
  const int n = static_cast<int>(heading.size());
  std::set<int> unsettled;
  for (int i = 0; i < n; ++i)
    if (!heading[i].settled) unsettled.insert(i);
  // The pair (a, b) as the full pass sees it; an exchange unsettles both for the rest of the pass.
  const auto consider = [&](int a, int b) {
    SwapCandidate &x = heading[a], &y = heading[b];
    if (x.pickup == y.pickup) return;
    const long now = static_cast<long>(distances.distance(x.node, x.pickup)) + distances.distance(y.node, y.pickup);
    const long swapped = static_cast<long>(distances.distance(x.node, y.pickup)) + distances.distance(y.node, x.pickup);
    if (swapped >= now) return;
    std::swap(x.pickup, y.pickup);
    x.settled = y.settled = false;
    unsettled.insert(a);
    unsettled.insert(b);
    swaps.emplace_back(a, b);
  };
  // Pairs in the order a < b, b < n, skipping those of two settled AGVs.
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (heading[a].settled) {
        const auto next = unsettled.lower_bound(b);
        if (next == unsettled.end()) break;
        b = *next;
      }
      consider(a, b);
    }
  return swaps;
}

}  // namespace agvroute
