#pragma once
// Summary statistics used by every report (summary.json, benchmarks, experiments).
#include <algorithm>
#include <vector>

namespace agvroute {

// The p-quantile (p in [0, 1]) by linear interpolation between the two nearest order
// statistics (Hyndman & Fan's type 7, numpy's and R's default): rank p * (n - 1).
// 0 for no values.
inline double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double rank = p * static_cast<double>(values.size() - 1);
  const auto low = static_cast<std::size_t>(rank);
  const std::size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (values[high] - values[low]) * (rank - static_cast<double>(low));
}

}  // namespace agvroute
