#include "control/task_assignment.hpp"

#include <algorithm>
#include <limits>

namespace agvroute {

std::vector<int> min_cost_assignment(const std::vector<std::vector<std::int64_t>>& cost) {
  const int n = static_cast<int>(cost.size());
  if (n == 0) return {};
  const int m = static_cast<int>(cost.front().size());
  constexpr std::int64_t kInf = std::numeric_limits<std::int64_t>::max() / 4;
  // Rows 1..n and columns 1..m; column 0 is where each new row's augmenting path starts.
  // Potentials u, v keep every reduced cost cost - u - v >= 0, and 0 on the matched pairs.
  std::vector<std::int64_t> u(n + 1, 0), v(m + 1, 0);
  std::vector<int> row_of(m + 1, 0);  // the row matched to a column (0: none)
  std::vector<int> came_from(m + 1, 0);
  for (int row = 1; row <= n; ++row) {
    row_of[0] = row;
    int column = 0;
    std::vector<std::int64_t> least(m + 1, kInf);  // least reduced cost into each column so far
    std::vector<bool> in_tree(m + 1, false);
    // Dijkstra over reduced costs from the new row until a free column is reached.
    do {
      in_tree[column] = true;
      const int r = row_of[column];
      std::int64_t delta = kInf;
      int next = 0;
      for (int c = 1; c <= m; ++c) {
        if (in_tree[c]) continue;
        const std::int64_t reduced = cost[r - 1][c - 1] - u[r] - v[c];
        if (reduced < least[c]) {
          least[c] = reduced;
          came_from[c] = column;
        }
        if (least[c] < delta) {
          delta = least[c];
          next = c;
        }
      }
      for (int c = 0; c <= m; ++c) {
        if (in_tree[c]) {
          u[row_of[c]] += delta;
          v[c] -= delta;
        } else {
          least[c] -= delta;
        }
      }
      column = next;
    } while (row_of[column] != 0);
    // Flip the matching along the path back to the start.
    while (column != 0) {
      const int before = came_from[column];
      row_of[column] = row_of[before];
      column = before;
    }
  }
  std::vector<int> column_of(n, -1);
  for (int c = 1; c <= m; ++c)
    if (row_of[c] != 0) column_of[row_of[c] - 1] = c - 1;
  return column_of;
}

std::vector<std::optional<Task>> TaskPool::assign(const std::vector<Request>& requests, int t, const Plant& plant,
                                                  const DistanceTable& distances) {
  std::vector<std::optional<Task>> given(requests.size());
  if (requests.empty()) return given;
  while (source_.has_returned())  // handed back: open at once, whatever the window holds
    open_.push_back({*source_.next(), t});
  while (static_cast<int>(open_.size()) < static_cast<int>(requests.size()) + lookahead_) {
    const std::optional<Task> task = source_.next();
    if (!task) break;
    open_.push_back({*task, t});
  }
  if (open_.empty()) return given;
  const int n = static_cast<int>(requests.size()), m = static_cast<int>(open_.size());
  // Rows must not outnumber columns: with more requests than tasks, the tasks choose.
  const bool by_task = n > m;
  std::vector<std::vector<std::int64_t>> cost(by_task ? m : n, std::vector<std::int64_t>(by_task ? n : m));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < m; ++k) {
      const Open& o = open_[k];
      const std::int64_t arcs =
          static_cast<std::int64_t>(requests[i].ahead) + distances.to_station(requests[i].from, plant.index_of(o.task.pickup));
      const std::int64_t c = 10 * arcs - (t - o.since);
      (by_task ? cost[k][i] : cost[i][k]) = c;
    }
  const std::vector<int> match = min_cost_assignment(cost);
  std::vector<bool> taken(m, false);
  for (int row = 0; row < static_cast<int>(match.size()); ++row) {
    const int i = by_task ? match[row] : row, k = by_task ? row : match[row];
    given[i] = open_[k].task;
    taken[k] = true;
  }
  std::vector<Open> left;
  for (int k = 0; k < m; ++k)
    if (!taken[k]) left.push_back(open_[k]);
  open_ = std::move(left);
  return given;
}

}  // namespace agvroute
