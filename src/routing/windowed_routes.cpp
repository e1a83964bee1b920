#include "routing/windowed_routes.hpp"

#include <algorithm>
#include <limits>
#include <tuple>

namespace agvroute {

namespace {

constexpr long kNoWay = DistanceTable::kUnreachable;

struct WindowSearch {
  const Plant& plant;
  int goal, depth;
  const ArcSurcharges& extra;
  const DistanceTable::Row& lower;
  const std::function<long(int)>& beyond;
  int budget;
  std::vector<int> path, best;
  long best_cost = std::numeric_limits<long>::max();
  int expanded = 0;

  void leaf(long cost) {
    const long rest = beyond(path.back());
    if (rest >= kNoWay) return;
    if (cost + rest < best_cost) {
      best_cost = cost + rest;
      best = path;
    }
  }

  void visit(long cost) {
    const int v = path.back();
    if (v == goal || static_cast<int>(path.size()) - 1 == depth) return leaf(cost);
    if (!best.empty() && ++expanded > budget) return;
    struct Next {
      long key, cost;
      int node;
    };
    std::vector<Next> many;  // more than 16 out-arcs: rare
    Next few[16];
    int count = 0;
    bool can_go_on = false;
    for (int a : plant.out_arcs(v)) {
      const int w = plant.arc(a).to;
      if (std::find(path.begin(), path.end(), w) != path.end()) continue;
      can_go_on = true;
      const long lw = lower[w];
      if (lw >= kNoWay) continue;
      const long c = cost + 1 + extra.extra(a);
      const Next item{c + lw, c, w};
      if (count < 16) few[count++] = item; else many.push_back(item);
    }
    if (!can_go_on) return leaf(cost);
    Next* first = few;
    Next* last = few + count;
    if (!many.empty()) {
      many.insert(many.begin(), few, few + count);
      first = many.data();
      last = first + many.size();
    }
    std::sort(first, last, [](const Next& x, const Next& y) { return std::tie(x.key, x.node) < std::tie(y.key, y.node); });
    for (const Next* item = first; item != last; ++item) {
      if (item->key >= best_cost) break;  // sorted by key: the rest cannot do better
      path.push_back(item->node);
      visit(item->cost);
      path.pop_back();
    }
  }
};

}  // namespace

std::vector<int> windowed_path(const Plant& plant, int from, int goal, int depth, const ArcSurcharges& extra,
                               const DistanceTable::Row& lower, const std::function<long(int)>& beyond, int budget) {
  WindowSearch search{plant, goal, depth, extra, lower, beyond, budget, {from}, {}};
  search.visit(0);
  return search.best;
}

}  // namespace agvroute
