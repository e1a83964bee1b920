#include "control/policies/yield_rule.hpp"

#include <algorithm>
#include <numeric>

#include "routing/candidates.hpp"

namespace agvroute {

bool YieldRule::gives_way(int si, int sk, int ci, int ck, double rank_i, double rank_k) {
  if ((ci < 0) != (ck < 0)) return ci < 0;  // the one outside lets the one in the corridor out
  if (si != sk) return si < sk;             // the nearer siding
  return rank_i < rank_k;                   // the lower priority
}

int YieldRule::siding_distance(const FleetSnapshot& fleet, int i, int k) const {
  const int search = siding_search_arcs(horizon_);
  const auto siding =
      siding_path(fleet.plant(), fleet.agv(i).node, fleet.agv(k).node, fleet.preferred_path(k), search);
  return siding.empty() ? search + 1 : static_cast<int>(siding.size()) - 1;
}

void YieldRule::forget_finished(const FleetSnapshot& fleet) {
  auto on_path = [&](int k, int v) {
    const auto& path = fleet.preferred_path(k);
    return std::find(path.begin(), path.end(), v) != path.end();
  };
  auto still_in_the_way = [&](int i, int k) {
    if (on_path(k, fleet.agv(i).node)) return true;
    for (int a : fleet.plant().out_arcs(fleet.agv(i).node))
      if (on_path(k, fleet.plant().arc(a).to)) return true;
    return false;
  };
  for (int i = 0; i < fleet.size(); ++i) {
    const int k = yield_to_[i];
    if (k < 0) continue;
    if (fleet.agv(k).goal != partner_goal_[i] || fleet.agv(i).goal < 0 || fleet.period() - since_[i] >= max_periods_ ||
        !still_in_the_way(i, k))
      yield_to_[i] = -1;
  }
}

void YieldRule::decide_meetings(const FleetSnapshot& fleet, const TrafficDecisions& decisions) {
  // Whom each AGV waits for: the one on its preferred next node, else the holder of the block
  // it is heading into.
  auto waits_on = [&](int i) {
    const int next = fleet.preferred_next(i);
    if (fleet.agv(i).goal < 0 || next < 0) return -1;
    return fleet.standing(next) >= 0 ? fleet.standing(next) : decisions.holder_ahead[i];
  };
  for (int i = 0; i < fleet.size(); ++i) {
    const int k = waits_on(i);
    if (k < 0 || k < i || fleet.agv(k).goal < 0 || waits_on(k) != i) continue;  // each pair once
    if (yield_to_[i] == k || yield_to_[k] == i) continue;
    const int ci = corridors_ ? corridors_->corridor_of(fleet.agv(i).node) : -1;
    const int ck = corridors_ ? corridors_->corridor_of(fleet.agv(k).node) : -1;
    const bool i_yields =
        gives_way(siding_distance(fleet, i, k), siding_distance(fleet, k, i), ci, ck, decisions.rank[i], decisions.rank[k]);
    const int yielder = i_yields ? i : k, other = i_yields ? k : i;
    yield_to_[yielder] = other;
    yield_to_[other] = yield_to_[other] == yielder ? -1 : yield_to_[other];
    since_[yielder] = fleet.period();
    partner_goal_[yielder] = fleet.agv(other).goal;
  }
}

void YieldRule::apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) {
  const int n = fleet.size();
  forget_finished(fleet);
  decide_meetings(fleet, decisions);
  // Whom each AGV must let through: the AGV it yields to, else the highest-ranked AGV whose
  // preferred next node is its node.
  std::vector<int> pusher(n, -1);
  for (int k = 0; k < n; ++k) {
    const int next = fleet.preferred_next(k);
    if (fleet.agv(k).goal < 0 || next < 0) continue;
    const int i = fleet.standing(next);
    if (i >= 0 && (pusher[i] < 0 || decisions.rank[k] > decisions.rank[pusher[i]])) pusher[i] = k;
  }
  for (int i = 0; i < n; ++i) {
    const int k = yield_to_[i] >= 0 ? yield_to_[i] : pusher[i];
    if (k < 0) continue;
    RouteRestrictions& r = decisions.restrictions[i];
    r.keep_clear = fleet.preferred_path(k);
    r.pusher_node = fleet.agv(k).node;
    r.give_way = yield_to_[i] >= 0;
  }
  // Yielders go to the bottom of the priority order.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const bool ya = decisions.restrictions[a].give_way, yb = decisions.restrictions[b].give_way;
    if (ya != yb) return ya;
    return decisions.rank[a] < decisions.rank[b];
  });
  for (int pos = 0; pos < n; ++pos) decisions.rank[order[pos]] = static_cast<double>(pos) / n;
}

}  // namespace agvroute
