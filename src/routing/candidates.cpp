#include "routing/candidates.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <thread>

#include "routing/guided_search.hpp"
#include "routing/priced_closures.hpp"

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
  std::vector<bool> on_path(plant.num_nodes(), false);
  for (int v : keep_clear) on_path[v] = true;
  std::vector<int> via(plant.num_nodes(), -2), depth(plant.num_nodes(), 0);
  std::queue<int> queue;
  via[from] = -1;
  queue.push(from);
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop();
    if (!on_path[v] && v != from) {
      std::vector<int> path;
      for (int u = v; u >= 0; u = via[u]) path.push_back(u);
      std::reverse(path.begin(), path.end());
      return path;
    }
    if (depth[v] == max_length) continue;
    for (int a : plant.out_arcs(v)) {
      const int w = plant.arc(a).to;
      if (w == avoid || via[w] != -2) continue;
      via[w] = v;
      depth[w] = depth[v] + 1;
      queue.push(w);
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
class PrefixSet {
 public:
  PrefixSet(const Plant& plant, const AgvPlanState& agv, const ArcSurcharges& closed, bool restricted, bool aware)
      : plant_(plant), agv_(agv), closed_(closed), restricted_(restricted), aware_(aware), prefixes_{{agv.node}} {}
  void add(std::vector<int> path) {
    for (std::size_t s = 0; restricted_ && s + 1 < path.size(); ++s)
      if (path[s] != path[s + 1] && closed_.extra(plant_.arc_between(path[s], path[s + 1])) > 0) {
        path.resize(s + 1);
        break;
      }
    for (std::size_t len = 2; len <= path.size(); ++len) {
      if (path[len - 1] == path[len - 2]) continue;  // ends waiting: the shorter prefix holds its end
      if (aware_ && contains(agv_.restrictions.no_stop, path[len - 1])) continue;
      const bool seen = std::any_of(prefixes_.begin(), prefixes_.end(), [&](const std::vector<int>& p) {
        return p.size() == len && std::equal(p.begin(), p.end(), path.begin());
      });
      if (!seen) prefixes_.emplace_back(path.begin(), path.begin() + len);
    }
  }
  std::vector<std::vector<int>>& prefixes() { return prefixes_; }

 private:
  const Plant& plant_;
  const AgvPlanState& agv_;
  const ArcSurcharges& closed_;  // closed arcs carry a (huge) extra weight
  bool restricted_, aware_;
  std::vector<std::vector<int>> prefixes_;
};

// Route 1 is a shortest path to the goal; each further one a shortest path after the first H
// arcs of those found so far had their weight raised by `penalty`. Closed arcs are taken only
// where there is no way round (and the route is then cut before them). The searches are
// guided by the distance table (routing/guided_search.hpp): route 1 of an AGV without closed
// arcs is a walk down the table.
// With closed arcs, `row` is the goal's distance row under them (closed arcs at the route
// search's weight), the searches' exact heuristic: route 1 is then a walk down it.
void add_goal_routes(const Plant& plant, const DistanceTable& distances, const AgvPlanState& agv,
                     const CandidateOptions& options, const std::vector<RouteRestrictions::ClosedArc>& closed_arcs,
                     bool aware, WeightedRow* row, ArcSurcharges& extra, PrefixSet& routes) {
  if (agv.goal < 0 || agv.goal == agv.node) return;
  const int penalty = options.overlap_penalty > 0 ? options.overlap_penalty : 2 * options.horizon;
  extra.clear();
  // Priced closures: the searches weigh a closed arc as d* does (routing/priced_closures.hpp).
  for (const auto& c : closed_arcs) extra.raise_to(c.arc, closed_arc_search_weight(c, options));
  for (int k = 0; k < options.candidates; ++k) {
    std::vector<int> path =
        row ? guided_shortest_path(plant, *row, agv.node, extra, options.horizon + 1).nodes
            : guided_shortest_path(plant, distances, agv.node, agv.goal, extra, options.horizon + 1).nodes;
    if (path.size() < 2) break;
    // A pick-up reached before the period ends: the route goes on towards the drop-off, as the
    // AGV will, instead of standing out the period's last steps; likewise a drop-off towards the
    // reserved next pick-up (deadlock-aware objective).
    if (const int onward_to = aware ? onward_goal(agv, options) : -1;
        onward_to >= 0 && static_cast<int>(path.size()) <= options.horizon) {
      const std::vector<int> onward =
          guided_shortest_path(plant, distances, agv.goal, onward_to, extra, options.horizon + 1).nodes;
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
                                         WeightedRow* row, bool restricted, bool aware,
                                         std::vector<std::vector<int>>& prefixes) {
  std::vector<long> constrained;  // d* at each prefix's end with the closed arcs priced in
  if (restricted && agv.goal >= 0) {
    std::vector<int> ends;
    for (const auto& prefix : prefixes) ends.push_back(prefix.back());
    constrained = row ? guided_distances(plant, *row, ends, surcharge)
                      : guided_distances(plant, distances, ends, agv.goal, surcharge);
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
    const int length = static_cast<int>(prefix.size()) - 1;
    const bool ends_on_keep_clear = contains(r.keep_clear, prefix.back());
    const double cost = agv.goal < 0 ? (aware ? options.idle_move_cost : 0.0) * length : weight * remaining(prefix);
    group.push_back(make_route(plant, std::move(prefix), options.horizon, cost));
    // Giving way: ending on the path to keep clear costs extra, so the AGV clears it even
    // where its d* cannot tell a siding from waiting (both wait for the same block).
    if (aware && r.give_way && ends_on_keep_clear) group.back().cost += options.in_the_way_cost;
  }
  // Standing on a no-stop node (a block's exit) plugs it: waiting there costs more than any way round.
  if (aware && contains(r.no_stop, agv.node)) group[0].cost += std::max(weight, 1.0) * plant.num_nodes();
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
        extra(plant.num_arcs()), route_row(plant), surcharge_row(plant) {}
  ArcSurcharges closed, surcharge, route_closed, extra;
  WeightedRow route_row, surcharge_row;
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
  const bool restricted = aware && !r.closed_arcs.empty();
  const std::vector<RouteRestrictions::ClosedArc> none;
  const auto& closed_arcs = restricted ? r.closed_arcs : none;
  ArcSurcharges &closed = scratch.closed, &surcharge = scratch.surcharge, &extra = scratch.extra;
  for (const auto& c : closed_arcs) {
    closed.raise_to(c.arc, 1);
    surcharge.raise_to(c.arc, c.surcharge);
    scratch.route_closed.raise_to(c.arc, closed_arc_search_weight(c, options));
  }
  const bool rows = options.closure_rows && restricted && agv.goal >= 0;
  if (rows) scratch.surcharge_row.compute(agv.goal, surcharge, agv.node);
  WeightedRow* surcharge_row = rows ? &scratch.surcharge_row : nullptr;
  WeightedRow* route_row = nullptr;
  if (rows && !(aware && r.immobile) && agv.goal != agv.node) {
    if (options.priced_closures) {  // the searches weigh closed arcs as d* does: the same row
      route_row = surcharge_row;
    } else {
      scratch.route_row.compute(agv.goal, scratch.route_closed, agv.node);
      route_row = &scratch.route_row;
    }
  }
  PrefixSet routes(plant, agv, closed, restricted, aware);
  std::vector<CandidateRoute> group;
  if (aware && r.immobile) {  // broken down: it stays where it is
    group = priced_group(plant, distances, agv, options, surcharge, surcharge_row, restricted, aware, routes.prefixes());
  } else {
    add_goal_routes(plant, distances, agv, options, closed_arcs, aware, route_row, extra, routes);
    // Evasion and siding routes only where roads are two-way: on one-way roads nobody meets
    // head-on, and there the extra routes only cost tasks (docs/deadlocks.md).
    const bool near_two_way = aware && to_two_way[agv.node] >= 0 && to_two_way[agv.node] <= options.horizon;
    if (near_two_way && !r.keep_clear.empty()) {
      std::vector<int> siding =
          siding_path(plant, agv.node, r.pusher_node, r.keep_clear, siding_search_arcs(options.horizon));
      if (static_cast<int>(siding.size()) > options.horizon + 1) siding.resize(options.horizon + 1);
      if (siding.size() >= 2) routes.add(siding);
    }
    if (agv.suggested.size() >= 2) routes.add(agv.suggested);
    const bool needs_a_way_out = agv.goal >= 0 ? agv.blocked || agv.stall_periods > 0 : agv.in_the_way;
    if (near_two_way && options.evasion_routes && needs_a_way_out)
      for (const auto& path : evasion_paths(plant, distances, agv, occupied, options.horizon)) routes.add(path);
    group = priced_group(plant, distances, agv, options, surcharge, surcharge_row, restricted, aware, routes.prefixes());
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
