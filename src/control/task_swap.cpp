#include "control/task_swap.hpp"

namespace agvroute {

std::vector<std::pair<int, int>> uncrossing_swaps(std::vector<SwapCandidate> heading, const DistanceTable& distances) {
  std::vector<std::pair<int, int>> swaps;
  const int n = static_cast<int>(heading.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      SwapCandidate &x = heading[a], &y = heading[b];
      if (x.pickup == y.pickup) continue;
      const long now = static_cast<long>(distances.distance(x.node, x.pickup)) + distances.distance(y.node, y.pickup);
      const long swapped = static_cast<long>(distances.distance(x.node, y.pickup)) + distances.distance(y.node, x.pickup);
      if (swapped < now) {
        std::swap(x.pickup, y.pickup);
        swaps.emplace_back(a, b);
      }
    }
  return swaps;
}

}  // namespace agvroute
