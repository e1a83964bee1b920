#include "routing/candidates.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <thread>

#include "routing/guided_search.hpp"
#include "routing/local_distances.hpp"
#include "routing/priced_closures.hpp"
#include "routing/wait_variants.hpp"
#include "routing/windowed_routes.hpp"

namespace agvroute {

namespace {

// Arcs (either way) from each node to the nearest node on a two-way road; -1 if none.
std::vector<int> arcs_to_two_way_roads(const Plant& plant) {
  std::vector<int> depth(plant.num_nodes(), -1);
  std::queue<int> queue;
  for (int a = 0; a < plant.num_arcs(); ++a)
    if (plant.segment_is_two_way(plant.arc(a).segment))
      for (int v : {plant.arc(a).from, plant.arc(a).to})
        if (depth[v] < 0) {
          depth[v] = 0;
          queue.push(v);
        }
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop();
    auto reach = [&](int w) {
      if (depth[w] < 0) {
        depth[w] = depth[v] + 1;
        queue.push(w);
      }
    };
    for (int a : plant.out_arcs(v)) reach(plant.arc(a).to);
    for (int a : plant.in_arcs(v)) reach(plant.arc(a).from);
  }
  return depth;
}

CandidateRoute make_route(const Plant& plant, std::vector<int> nodes, int horizon, double cost) {
  CandidateRoute route;
  const int length = static_cast<int>(nodes.size()) - 1;
  route.cost = cost;
  for (int t = 1; t <= horizon; ++t) {
    const int at = nodes[std::min(t, length)];
    route.claims.push_back(claim_key(node_resource(at), t, horizon));
    if (t <= length && nodes[t - 1] != nodes[t]) {
      const int arc = plant.arc_between(nodes[t - 1], nodes[t]);
      route.claims.push_back(claim_key(segment_resource(plant, plant.arc(arc).segment), t, horizon));
    }
  }
  for (int& v : nodes) v = plant.node(v).id;
  route.nodes = std::move(nodes);
  return route;
}

// Routes that leave by an arc other than the preferred one and keep going for up to H arcs
// without turning back: into free nodes first, then the way that loses least distance to
// the goal. One per first arc, so a corridor gives one way back and a junction two or three.
std::vector<std::vector<int>> evasion_paths(const Plant& plant, const DistanceTable& distances,
                                            const AgvPlanState& agv, const std::vector<bool>& occupied,
                                            int horizon) {
  const int preferred = agv.goal >= 0 ? preferred_next(plant, distances, agv.node, agv.goal) : -1;
  auto loss = [&](int v) { return agv.goal < 0 ? 0 : distances.to_station(v, agv.goal); };
  std::vector<std::vector<int>> paths;
  for (int first_arc : plant.out_arcs(agv.node)) {
    const int first = plant.arc(first_arc).to;
    if (first == preferred) continue;
    std::vector<int> path{agv.node, first};
    while (static_cast<int>(path.size()) <= horizon) {
      int best = -1;
      for (int a : plant.out_arcs(path.back())) {
        const int v = plant.arc(a).to;
        if (std::find(path.begin(), path.end(), v) != path.end()) continue;
        if (best < 0 || std::tuple(occupied[v], loss(v), v) < std::tuple(occupied[best], loss(best), best)) best = v;
      }
      if (best < 0) break;
      path.push_back(best);
    }
    paths.push_back(std::move(path));
  }
  return paths;
}

}  // namespace

std::vector<int> siding_path(const Plant& plant, int from, int avoid, const std::vector<int>& keep_clear,
                             int max_length) {
  // Per-thread marks, valid where their stamp is this search's: a search costs what it visits,
  // not the plant's size (it runs for every AGV near a path to keep clear, every period).
  struct Marks {
    std::vector<unsigned> on_path, seen;
    std::vector<int> via, depth, queue;
    unsigned now = 0;
  };
  thread_local Marks m;
  const int n = plant.num_nodes();
  if (static_cast<int>(m.seen.size()) != n || m.now == std::numeric_limits<unsigned>::max()) {
    m.on_path.assign(n, 0);
    m.seen.assign(n, 0);
    m.via.assign(n, -1);
    m.depth.assign(n, 0);
    m.now = 0;
  }
  ++m.now;
  for (int v : keep_clear) m.on_path[v] = m.now;
  m.queue.assign(1, from);
  m.seen[from] = m.now;
  m.via[from] = -1;
  m.depth[from] = 0;
  for (std::size_t head = 0; head < m.queue.size(); ++head) {
    const int v = m.queue[head];
    if (m.on_path[v] != m.now && v != from) {
      std::vector<int> path;
      for (int u = v; u >= 0; u = m.via[u]) path.push_back(u);
      std::reverse(path.begin(), path.end());
      return path;
    }
    if (m.depth[v] == max_length) continue;
    for (int a : plant.out_arcs(v)) {
      const int w = plant.arc(a).to;
      if (w == avoid || m.seen[w] == m.now) continue;
      m.seen[w] = m.now;
      m.via[w] = v;
      m.depth[w] = m.depth[v] + 1;
      m.queue.push_back(w);
    }
  }
  return {};
}

int preferred_next(const Plant& plant, const DistanceTable& distances, int node, int goal) {
  if (goal < 0 || node == goal) return -1;
  int best = -1;
  for (int a : plant.out_arcs(node)) {
    const int v = plant.arc(a).to;
    if (best < 0 || std::pair(distances.to_station(v, goal), v) < std::pair(distances.to_station(best, goal), best))
      best = v;
  }
  return best;
}

double route_weight(const AgvPlanState& agv, const CandidateOptions& options) {
  if (options.objective == Objective::paper) return 1;
  if (agv.restrictions.give_way) return options.yield_weight;
  if (agv.parking) return options.parking_weight;
  return 1 + options.aging * std::min(agv.stall_periods, options.aging_cap) + options.priority * agv.rank;
}

std::vector<int> preferred_path(const Plant& plant, const DistanceTable& distances, int node, int goal) {
  std::vector<int> path{node};
  if (goal < 0) return path;
  for (int v = node; v != goal && static_cast<int>(path.size()) <= plant.num_nodes();) {
    v = preferred_next(plant, distances, v, goal);
    if (v < 0) break;
    path.push_back(v);
  }
  return path;
}

std::vector<long> distances_to(const Plant& plant, int goal, const std::vector<long>& extra) {
  constexpr long kUnreached = std::numeric_limits<long>::max();
  std::vector<long> dist(plant.num_nodes(), kUnreached);
  using Item = std::pair<long, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[goal] = 0;
  queue.push({0, goal});
  while (!queue.empty()) {
    auto [d, v] = queue.top();
    queue.pop();
    if (d != dist[v]) continue;
    for (int a : plant.in_arcs(v)) {
      const int w = plant.arc(a).from;
      const long nd = d + 1 + extra[a];
      if (nd < dist[w]) {
        dist[w] = nd;
        queue.push({nd, w});
      }
    }
  }
  return dist;
}

namespace {

bool contains(const std::vector<int>& values, int value) {
  return std::find(values.begin(), values.end(), value) != values.end();
}

// What a closed arc weighs in the route searches: more than any way round, or, with priced
// closures, its d* surcharge.
constexpr long kClosedRouteWeight = 1 << 20;
long closed_arc_search_weight(const RouteRestrictions::ClosedArc& c, const CandidateOptions& options) {
  return options.priced_closures ? priced_closure_weight(c.surcharge) : kClosedRouteWeight;
}

// Where a goal route goes on once it reaches the goal (deadlock-aware objective): the drop-off
// past a pick-up, the reserved next pick-up past a drop-off; -1: it stops there.
int onward_goal(const AgvPlanState& agv, const CandidateOptions& options) {
  if (agv.next_goal >= 0) return options.onward_past_pickup ? agv.next_goal : -1;
  return options.onward_past_dropoff ? agv.after_dropoff : -1;
}

// One AGV's candidate routes under construction: distinct prefixes of the paths offered,
// stay put first, each cut before a closed arc and never ending on a no-stop node. A group
// holds a few dozen short prefixes at most: a linear scan finds repeats.
// With `max_waits` > 0 (deadlock-aware objective, routing/wait_variants.hpp) every prefix also
// comes with its timings: the same arcs with up to that many waits put in before its last arc,
// listed after all the plain prefixes; never waiting on a no-stop node.
class PrefixSet {
 public:
  PrefixSet(const Plant& plant, const AgvPlanState& agv, const ArcSurcharges& closed, const std::vector<int>& no_stop,
            bool restricted, bool aware, int horizon, int max_waits)
      : plant_(plant), closed_(closed), no_stop_(no_stop), restricted_(restricted), aware_(aware),
        horizon_(horizon), max_waits_(max_waits), prefixes_{{agv.node}} {}
  // `suggested`: the path another planner suggests; suggested() is then the route it became.
  void add(std::vector<int> path, bool suggested = false) {
    for (std::size_t s = 0; restricted_ && s + 1 < path.size(); ++s)
      if (path[s] != path[s + 1] && closed_.extra(plant_.arc_between(path[s], path[s + 1])) > 0) {
        path.resize(s + 1);
        break;
      }
    if (suggested) {
      std::vector<int> route = path;
      while (route.size() >= 2 && route.back() == route[route.size() - 2]) route.pop_back();
      if (route.size() == 1 || !(aware_ && contains(no_stop_, route.back()))) suggested_ = std::move(route);
    }
    for (std::size_t len = 2; len <= path.size(); ++len) {
      if (path[len - 1] == path[len - 2]) continue;  // ends waiting: the shorter prefix holds its end
      if (aware_ && contains(no_stop_, path[len - 1])) continue;
      add_unique(prefixes_, std::vector<int>(path.begin(), path.begin() + len));
    }
    if (max_waits_ > 0) {
      std::vector<int> arcs_path{path.front()};  // the path's nodes without its waits
      for (std::size_t s = 1; s < path.size(); ++s)
        if (path[s] != path[s - 1]) arcs_path.push_back(path[s]);
      for (std::vector<int>& timed : wait_variants(arcs_path, horizon_, max_waits_, [&](int v) {
             return !(aware_ && contains(no_stop_, v));
           }))
        if (!(aware_ && contains(no_stop_, timed.back()))) add_unique(timed_, std::move(timed));
    }
  }
  // The plain prefixes, then the timed ones that are not among them.
  std::vector<std::vector<int>>& prefixes() {
    for (std::vector<int>& timed : timed_) add_unique(prefixes_, std::move(timed));
    timed_.clear();
    return prefixes_;
  }
  const std::optional<std::vector<int>>& suggested() const { return suggested_; }

 private:
  static void add_unique(std::vector<std::vector<int>>& list, std::vector<int> path) {
    if (std::none_of(list.begin(), list.end(), [&](const std::vector<int>& p) { return p == path; }))
      list.push_back(std::move(path));
  }
  const Plant& plant_;
  const ArcSurcharges& closed_;  // closed arcs carry a (huge) extra weight
  const std::vector<int>& no_stop_;
  bool restricted_, aware_;
  int horizon_, max_waits_;
  std::vector<std::vector<int>> prefixes_, timed_;
  std::optional<std::vector<int>> suggested_;
};

// Route 1 is a shortest path to the goal; each further one a shortest path after the first H
// arcs of those found so far had their weight raised by `penalty`. Closed arcs are taken only
// where there is no way round (and the route is then cut before them). The searches are
// guided by the distance table (routing/guided_search.hpp): route 1 of an AGV without closed
// arcs is a walk down the table.
// With closed arcs, `row` is the goal's distance row under them (closed arcs at the route
// search's weight), the searches' exact heuristic: route 1 is then a walk down it.
// RouteSearch::windowed: each route is a windowed path (routing/windowed_routes.hpp) whose end
// is priced by `to_goal` (and past the goal by `to_onward`), under the same penalties.
void add_goal_routes(const Plant& plant, const DistanceTable& distances, const AgvPlanState& agv,
                     const CandidateOptions& options, const ArcSurcharges& route_closed, bool aware, WeightedRow* row,
                     LocalDistances* to_goal, LocalDistances* to_onward, ArcSurcharges& extra, PrefixSet& routes) {
  if (agv.goal < 0 || agv.goal == agv.node) return;
  const int penalty = options.overlap_penalty > 0 ? options.overlap_penalty : 2 * options.horizon;
  extra.clear();
  // Priced closures: the searches weigh a closed arc as d* does (routing/priced_closures.hpp).
  for (int a : route_closed.arcs()) extra.raise_to(a, route_closed.extra(a));
  const bool windowed = options.route_search == RouteSearch::windowed;
  const int onward_to = aware ? onward_goal(agv, options) : -1;
  std::function<long(int)> beyond_goal, beyond_onward;
  if (windowed) {
    beyond_goal = [&](int v) { return to_goal->at(v); };
    beyond_onward = [&](int v) { return to_onward->at(v); };
  }
  for (int k = 0; k < options.candidates; ++k) {
    std::vector<int> path =
        windowed ? windowed_path(plant, agv.node, agv.goal, options.horizon, extra, to_goal->row(), beyond_goal)
        : row    ? guided_shortest_path(plant, *row, agv.node, extra, options.horizon + 1).nodes
                 : guided_shortest_path(plant, distances, agv.node, agv.goal, extra, options.horizon + 1).nodes;
    if (path.size() < 2) break;
    // A pick-up reached before the period ends: the route goes on towards the drop-off, as the
    // AGV will, instead of standing out the period's last steps; likewise a drop-off towards the
    // reserved next pick-up (deadlock-aware objective).
    if (onward_to >= 0 && static_cast<int>(path.size()) <= options.horizon && path.back() == agv.goal) {
      const int left = options.horizon + 1 - static_cast<int>(path.size());
      if (windowed && to_onward->goal() != onward_to)
        to_onward->compute(*to_goal->ball(), onward_to, distances.row(onward_to), to_goal->weights());
      const std::vector<int> onward =
          windowed ? windowed_path(plant, agv.goal, onward_to, left, extra, to_onward->row(), beyond_onward)
                   : guided_shortest_path(plant, distances, agv.goal, onward_to, extra, options.horizon + 1).nodes;
      if (onward.size() >= 2) path.insert(path.end(), onward.begin() + 1, onward.end());
      if (static_cast<int>(path.size()) > options.horizon + 1) path.resize(options.horizon + 1);
    }
    if (aware && agv.restrictions.give_way) {  // stop short of the path to keep clear
      auto onto = std::find_if(path.begin() + 1, path.end(),
                               [&](int v) { return contains(agv.restrictions.keep_clear, v); });
      path.erase(onto, path.end());
      if (path.size() < 2) continue;
    }
    for (std::size_t s = 0; s + 1 < path.size(); ++s) extra.add(plant.arc_between(path[s], path[s + 1]), penalty);
    routes.add(path);
  }
  extra.clear();
}

// The group's costs: weight * d* (with the closed arcs priced in), idle AGVs pay per arc moved;
// then what the restrictions add.
// With closed arcs, d* is a guided search per route end under the surcharges.
// `row`: the goal's distance row under the surcharges (so d* is a look-up), or null.
std::vector<CandidateRoute> priced_group(const Plant& plant, const DistanceTable& distances, const AgvPlanState& agv,
                                         const CandidateOptions& options, const ArcSurcharges& surcharge,
                                         WeightedRow* row, LocalDistances* local, const std::vector<int>& no_stop,
                                         bool restricted, bool aware, std::vector<std::vector<int>>& prefixes,
                                         const std::optional<std::vector<int>>& suggested) {
  std::vector<long> constrained;  // d* at each prefix's end with the closed arcs priced in
  if (restricted && agv.goal >= 0) {
    std::vector<int> ends;
    for (const auto& prefix : prefixes) ends.push_back(prefix.back());
    if (local) {
      for (int v : ends) constrained.push_back(local->at(v) >= DistanceTable::kUnreachable ? -1 : local->at(v));
    } else {
      constrained = row ? guided_distances(plant, *row, ends, surcharge)
                        : guided_distances(plant, distances, ends, agv.goal, surcharge);
    }
  }
  std::size_t next_end = 0;
  auto remaining = [&](const std::vector<int>& route) -> double {
    if (agv.goal < 0) return 0;
    const long d = restricted ? constrained[next_end++] : 0;
    // Past the goal (deadlock-aware routes go on to the drop-off, or to the reserved next
    // pick-up): what is left is the way there.
    const int onward_to = agv.next_goal >= 0 ? agv.next_goal : agv.after_dropoff;
    if (onward_to >= 0 && route.size() >= 3 && std::find(route.begin() + 1, route.end() - 1, agv.goal) != route.end() - 1)
      return distances.to_station(route.back(), onward_to);
    if (!restricted) return distances.to_station(route.back(), agv.goal) + agv.after_goal;
    return (d < 0 ? DistanceTable::kUnreachable : d) + agv.after_goal;
  };
  const double weight = route_weight(agv, options);
  const RouteRestrictions& r = agv.restrictions;
  std::vector<CandidateRoute> group;
  for (auto& prefix : prefixes) {
    int length = static_cast<int>(prefix.size()) - 1;
    int waits = 0;  // a timed route's waits before its last arc (routing/wait_variants.hpp)
    if (aware && options.max_waits > 0) {
      for (std::size_t s = 1; s < prefix.size(); ++s) waits += prefix[s] == prefix[s - 1];
      length -= waits;  // arcs moved
    }
    const bool ends_on_keep_clear = contains(r.keep_clear, prefix.back());
    double cost = agv.goal < 0 ? (aware ? options.idle_move_cost : 0.0) * length : weight * remaining(prefix);
    // Priced arcs taken within the period cost what they cost in d* (closed ones are never taken).
    if (agv.goal >= 0 && r.priced_arcs)
      for (std::size_t s = 0; s + 1 < prefix.size(); ++s)
        if (prefix[s] != prefix[s + 1]) cost += weight * surcharge.extra(plant.arc_between(prefix[s], prefix[s + 1]));
    cost += options.wait_cost * waits;
    if (suggested && prefix != *suggested) cost += options.suggestion_tie_cost;
    group.push_back(make_route(plant, std::move(prefix), options.horizon, cost));
    // Giving way: ending on the path to keep clear costs extra, so the AGV clears it even
    // where its d* cannot tell a siding from waiting (both wait for the same block).
    if (aware && r.give_way && ends_on_keep_clear) group.back().cost += options.in_the_way_cost;
  }
  // Standing on a no-stop node (a block's exit) plugs it: waiting there costs more than any way round.
  if (aware && contains(no_stop, agv.node)) group[0].cost += std::max(weight, 1.0) * plant.num_nodes();
  if (restricted) {  // same choice, smaller numbers (QUBO penalties grow with costs)
    double lowest = group[0].cost;
    for (const CandidateRoute& route : group) lowest = std::min(lowest, route.cost);
    for (CandidateRoute& route : group) route.cost -= lowest;
  }
  return group;
}

// One AGV's scratch, kept per thread: arcs closed to it, their d* surcharges and their route
// search weights, the searches' extra weights, and its goal's rows under those closures.
struct GroupScratch {
  explicit GroupScratch(const Plant& plant)
      : closed(plant.num_arcs()), surcharge(plant.num_arcs()), route_closed(plant.num_arcs()),
        extra(plant.num_arcs()), route_row(plant), surcharge_row(plant), ball(plant), to_goal(plant),
        to_onward(plant) {}
  ArcSurcharges closed, surcharge, route_closed, extra;
  WeightedRow route_row, surcharge_row;
  // RouteSearch::windowed: the AGV's ball, the closures and no-stop nodes in it, its distances.
  Ball ball;
  std::vector<int> no_stop;
  // Distances on to the goal and to the onward goal, closed arcs at their d* surcharge in the ball.
  LocalDistances to_goal, to_onward;
};

// One AGV's priced candidate routes. The scratch's surcharges are empty on entry and on return.
// An AGV with closed arcs gets its goal's distance rows under them (each a reverse search that
// goes only as far as asked: far cheaper than searches guided by a table that does not know the
// closures).
std::vector<CandidateRoute> agv_group(const Plant& plant, const DistanceTable& distances, const AgvPlanState& agv,
                                      const CandidateOptions& options, const std::vector<int>& to_two_way,
                                      const std::vector<bool>& occupied, GroupScratch& scratch) {
  const bool aware = options.objective == Objective::deadlock_aware;
  const RouteRestrictions& r = agv.restrictions;
  ArcSurcharges &closed = scratch.closed, &surcharge = scratch.surcharge, &extra = scratch.extra;
  // Priced arcs (expected waiting): the same extra weight in d* and in the searches, not closed.
  const bool priced = aware && agv.goal >= 0 && r.priced_arcs && !r.priced_arcs->empty();
  if (priced)
    for (const auto& p : *r.priced_arcs) {
      surcharge.raise_to(p.arc, p.surcharge);
      scratch.route_closed.raise_to(p.arc, p.surcharge);
    }
  const bool restricted = aware && (!r.closed_arcs.empty() || priced);
  const std::vector<RouteRestrictions::ClosedArc> none;
  const auto& closed_arcs = aware ? r.closed_arcs : none;
  // Windowed: only what lies in the AGV's ball counts (routing/local_distances.hpp), so only
  // that is looked at: the traffic policies close the same hundreds of arcs for every AGV.
  const bool windowed = options.route_search == RouteSearch::windowed;
  if (windowed) scratch.ball.compute(agv.node, window_radius(options));
  const std::vector<int>& no_stop = windowed ? scratch.no_stop : r.no_stop;
  if (windowed) {
    scratch.no_stop.clear();
    for (int v : r.no_stop)
      if (scratch.ball.contains(v)) scratch.no_stop.push_back(v);
  }
  for (const auto& c : closed_arcs) {
    if (windowed && !scratch.ball.contains(plant.arc(c.arc).from)) continue;
    closed.raise_to(c.arc, 1);
    surcharge.raise_to(c.arc, c.surcharge);
    scratch.route_closed.raise_to(c.arc, closed_arc_search_weight(c, options));
  }
  const bool rows = options.closure_rows && options.route_search != RouteSearch::windowed && restricted && agv.goal >= 0;
  if (rows) scratch.surcharge_row.compute(agv.goal, surcharge, agv.node);
  WeightedRow* surcharge_row = rows ? &scratch.surcharge_row : nullptr;
  WeightedRow* route_row = nullptr;
  if (rows && !(aware && r.immobile) && agv.goal != agv.node) {
    if (options.priced_closures || closed.arcs().empty()) {  // the searches weigh arcs as d* does: the same row
      route_row = surcharge_row;
    } else {
      scratch.route_row.compute(agv.goal, scratch.route_closed, agv.node);
      route_row = &scratch.route_row;
    }
  }
  LocalDistances* local = nullptr;
  if (windowed && agv.goal >= 0) {
    // Route ends are priced as d* prices them (closed arcs at their surcharge, as
    // --priced-closures does in the full search): measured better for the same cost than
    // pricing them with closed arcs forbidden, which needs a second search per AGV.
    scratch.to_goal.compute(scratch.ball, agv.goal, distances.row(agv.goal), surcharge);
    scratch.to_onward.compute(scratch.ball, -1, distances.row(agv.goal), surcharge);
    if (restricted) local = &scratch.to_goal;
  }
  PrefixSet routes(plant, agv, closed, no_stop, restricted, aware, options.horizon,
                   aware ? options.max_waits : 0);
  std::vector<CandidateRoute> group;
  if (aware && r.immobile) {  // broken down: it stays where it is
    group = priced_group(plant, distances, agv, options, surcharge, surcharge_row, local, no_stop, restricted, aware,
                         routes.prefixes(), std::nullopt);
  } else {
    add_goal_routes(plant, distances, agv, options, scratch.route_closed, aware, route_row, &scratch.to_goal,
                    &scratch.to_onward, extra, routes);
    // Evasion and siding routes only where roads are two-way: on one-way roads nobody meets
    // head-on, and there the extra routes only cost tasks (docs/deadlocks.md).
    const bool near_two_way = aware && to_two_way[agv.node] >= 0 && to_two_way[agv.node] <= options.horizon;
    if (near_two_way && !r.keep_clear.empty()) {
      std::vector<int> siding =
          siding_path(plant, agv.node, r.pusher_node, r.keep_clear, siding_search_arcs(options.horizon));
      if (static_cast<int>(siding.size()) > options.horizon + 1) siding.resize(options.horizon + 1);
      if (siding.size() >= 2) routes.add(siding);
    }
    if (agv.suggested.size() >= 2) routes.add(agv.suggested, true);
    const bool needs_a_way_out = agv.goal >= 0 ? agv.blocked || agv.stall_periods > 0 : agv.in_the_way;
    if (near_two_way && options.evasion_routes && needs_a_way_out)
      for (const auto& path : evasion_paths(plant, distances, agv, occupied, options.horizon)) routes.add(path);
    // Ties go to PIBT's path only on one-way roads, where nobody meets head-on: near two-way
    // roads the traffic policies' choices stand (docs/deadlocks.md, "Ties go to PIBT").
    group = priced_group(plant, distances, agv, options, surcharge, surcharge_row, local, no_stop, restricted, aware,
                         routes.prefixes(), aware && !near_two_way ? routes.suggested() : std::nullopt);
  }
  closed.clear();
  surcharge.clear();
  scratch.route_closed.clear();
  return group;
}

}  // namespace

RoutingProblem build_problem(const Plant& plant, const DistanceTable& distances,
                             const std::vector<AgvPlanState>& fleet, const CandidateOptions& options) {
  RoutingProblem problem;
  problem.horizon = options.horizon;
  const bool aware = options.objective == Objective::deadlock_aware;
  std::vector<bool> occupied(plant.num_nodes(), false);
  for (const AgvPlanState& agv : fleet) occupied[agv.node] = true;
  const std::vector<int> to_two_way = aware ? arcs_to_two_way_roads(plant) : std::vector<int>();
  const int n = static_cast<int>(fleet.size());
  problem.routes.resize(n);
  for (int i = 0; i < n; ++i) problem.agv_ids.push_back(i);
  // Every AGV's group depends on the fleet alone, so any split over threads gives the same problem.
  auto build_range = [&](int begin, int end) {
    GroupScratch scratch(plant);
    for (int i = begin; i < end; ++i)
      problem.routes[i] = agv_group(plant, distances, fleet[i], options, to_two_way, occupied, scratch);
  };
  const int threads = std::clamp(options.threads, 1, std::max(1, n / 64));
  if (threads == 1) {
    build_range(0, n);
  } else {
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t) workers.emplace_back(build_range, n * t / threads, n * (t + 1) / threads);
    for (std::thread& w : workers) w.join();
  }
  problem.finalize();
  problem.node_ids = plant.id_table();
  return problem;
}

}  // namespace agvroute
