#include "routing/candidates.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <set>

namespace agvroute {

namespace {

// Shortest path (node indices) from `from` to `goal` under per-arc weights 1 + extra[arc].
std::vector<int> shortest_path(const Plant& plant, int from, int goal, const std::vector<int>& extra) {
  const int n = plant.num_nodes();
  std::vector<long> dist(n, std::numeric_limits<long>::max());
  std::vector<int> via(n, -1);
  using Item = std::pair<long, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[from] = 0;
  queue.push({0, from});
  while (!queue.empty()) {
    auto [d, v] = queue.top();
    queue.pop();
    if (d != dist[v]) continue;
    if (v == goal) break;
    for (int a : plant.out_arcs(v)) {
      const int w = plant.arc(a).to;
      const long nd = d + 1 + extra[a];
      if (nd < dist[w]) {
        dist[w] = nd;
        via[w] = a;
        queue.push({nd, w});
      }
    }
  }
  std::vector<int> path;
  if (dist[goal] == std::numeric_limits<long>::max()) return path;
  for (int v = goal; v != from; v = plant.arc(via[v]).from) path.push_back(v);
  path.push_back(from);
  std::reverse(path.begin(), path.end());
  return path;
}

// Distance from every node to `goal` when arc a costs 1 + extra[a].
std::vector<long> distances_with_extra_cost(const Plant& plant, int goal, const std::vector<long>& extra) {
  std::vector<long> dist(plant.num_nodes(), std::numeric_limits<long>::max());
  using Item = std::pair<long, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[goal] = 0;
  queue.push({0, goal});
  while (!queue.empty()) {
    auto [d, v] = queue.top();
    queue.pop();
    if (d != dist[v]) continue;
    for (int a : plant.in_arcs(v)) {
      const int u = plant.arc(a).from;
      const long nd = d + 1 + extra[a];
      if (nd < dist[u]) {
        dist[u] = nd;
        queue.push({nd, u});
      }
    }
  }
  return dist;
}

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
    std::vector<int> next;
    for (int a : plant.out_arcs(v)) next.push_back(plant.arc(a).to);
    for (int a : plant.in_arcs(v)) next.push_back(plant.arc(a).from);
    for (int w : next)
      if (depth[w] < 0) {
        depth[w] = depth[v] + 1;
        queue.push(w);
      }
  }
  return depth;
}

CandidateRoute make_route(const Plant& plant, std::vector<int> nodes, int horizon, double cost) {
  CandidateRoute route;
  const int length = static_cast<int>(nodes.size()) - 1;
  route.cost = cost;
  for (int t = 1; t <= horizon; ++t) {
    const int at = nodes[std::min(t, length)];
    route.claims.push_back(static_cast<std::int64_t>(node_resource(at)) * horizon + t - 1);
    if (t <= length) {
      const int arc = plant.arc_between(nodes[t - 1], nodes[t]);
      route.claims.push_back(static_cast<std::int64_t>(segment_resource(plant, plant.arc(arc).segment)) * horizon + t - 1);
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
  if (agv.yielding && options.sidings) return options.yield_weight;
  return 1 + options.aging * std::min(agv.stall_periods, options.aging_cap) + options.priority * agv.rank;
}

RoutingProblem build_problem(const Plant& plant, const DistanceTable& distances,
                             const std::vector<AgvPlanState>& fleet, const CandidateOptions& options) {
  RoutingProblem problem;
  problem.horizon = options.horizon;
  const int penalty = options.overlap_penalty > 0 ? options.overlap_penalty : 2 * options.horizon;
  const bool aware = options.objective == Objective::deadlock_aware;
  std::vector<bool> occupied(plant.num_nodes(), false);
  for (const AgvPlanState& agv : fleet) occupied[agv.node] = true;
  std::vector<int> extra(plant.num_arcs(), 0);
  const long closed_arc_cost = options.closed_arc_cost > 0 ? options.closed_arc_cost : 2 * options.horizon;
  const std::vector<int> to_two_way = aware ? arcs_to_two_way_roads(plant) : std::vector<int>();
  std::vector<bool> closed(plant.num_arcs(), false);
  std::vector<long> arc_extra(plant.num_arcs(), 0);
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    const AgvPlanState& agv = fleet[i];
    problem.agv_ids.push_back(static_cast<int>(i));
    const bool blocks = aware && (!agv.closed_arcs.empty() || !agv.no_return_arcs.empty());
    std::fill(closed.begin(), closed.end(), false);
    std::fill(arc_extra.begin(), arc_extra.end(), 0);
    if (blocks) {
      for (int a : agv.closed_arcs) {
        closed[a] = true;
        arc_extra[a] = closed_arc_cost;
      }
      for (int a : agv.no_return_arcs) {
        closed[a] = true;
        arc_extra[a] = plant.num_nodes();
      }
    }
    std::vector<std::vector<int>> prefixes{{agv.node}};  // stay put comes first
    std::set<std::vector<int>> seen{{agv.node}};
    auto add_prefixes = [&](std::vector<int> path) {
      for (std::size_t s = 0; blocks && s + 1 < path.size(); ++s)
        if (closed[plant.arc_between(path[s], path[s + 1])]) {
          path.resize(s + 1);
          break;
        }
      for (std::size_t len = 2; len <= path.size(); ++len) {
        std::vector<int> prefix(path.begin(), path.begin() + len);
        if (aware && std::find(agv.no_stop.begin(), agv.no_stop.end(), prefix.back()) != agv.no_stop.end()) continue;
        if (seen.insert(prefix).second) prefixes.push_back(std::move(prefix));
      }
    };
    if (agv.goal >= 0 && agv.goal != agv.node) {
      std::fill(extra.begin(), extra.end(), 0);
      for (int a = 0; blocks && a < plant.num_arcs(); ++a)
        if (closed[a]) extra[a] = 1 << 20;  // taken only where there is no way round (and then cut)
      for (int k = 0; k < options.candidates; ++k) {
        std::vector<int> path = shortest_path(plant, agv.node, agv.goal, extra);
        if (path.size() < 2) break;
        if (static_cast<int>(path.size()) > options.horizon + 1) path.resize(options.horizon + 1);
        if (aware && agv.yielding) {  // stop short of the path the pusher needs
          auto onto = std::find_if(path.begin() + 1, path.end(), [&](int v) {
            return std::find(agv.keep_clear.begin(), agv.keep_clear.end(), v) != agv.keep_clear.end();
          });
          path.erase(onto, path.end());
          if (path.size() < 2) continue;
        }
        for (std::size_t s = 0; s + 1 < path.size(); ++s) extra[plant.arc_between(path[s], path[s + 1])] += penalty;
        add_prefixes(path);
      }
    }
    // Evasion and siding routes only where roads are two-way: on one-way roads nobody meets
    // head-on, and there the extra routes only cost tasks (docs/deadlocks.md).
    const bool near_two_way = aware && to_two_way[agv.node] >= 0 && to_two_way[agv.node] <= options.horizon;
    if (near_two_way && options.sidings && !agv.keep_clear.empty()) {
      std::vector<int> siding = siding_path(plant, agv.node, agv.pusher_node, agv.keep_clear, 4 * options.horizon);
      if (static_cast<int>(siding.size()) > options.horizon + 1) siding.resize(options.horizon + 1);
      if (siding.size() >= 2) add_prefixes(siding);
    }
    const bool needs_a_way_out = agv.goal >= 0 ? agv.blocked || agv.stall_periods > 0 : agv.in_the_way;
    if (near_two_way && options.evasion_routes && needs_a_way_out)
      for (const auto& path : evasion_paths(plant, distances, agv, occupied, options.horizon)) add_prefixes(path);
    // d*: from the table, or with the blocks' closed arcs priced in.
    std::vector<long> constrained;
    if (blocks && agv.goal >= 0) constrained = distances_with_extra_cost(plant, agv.goal, arc_extra);
    auto remaining = [&](int end) -> double {
      if (agv.goal < 0) return 0;
      return (constrained.empty() ? distances.to_station(end, agv.goal) : constrained[end]) + agv.after_goal;
    };
    const double weight = route_weight(agv, options);
    std::vector<CandidateRoute> group;
    for (auto& prefix : prefixes) {
      const int length = static_cast<int>(prefix.size()) - 1;
      const double cost = agv.goal < 0 ? (aware ? options.idle_move_cost : 0.0) * length : weight * remaining(prefix.back());
      group.push_back(make_route(plant, std::move(prefix), options.horizon, cost));
    }
    // A yielder pays for ending on the path of the AGV it yields to, so it clears the way
    // even where its d* cannot tell a siding from waiting (both wait for the same block).
    if (aware && agv.yielding)
      for (CandidateRoute& route : group)
        if (std::find(agv.keep_clear.begin(), agv.keep_clear.end(), plant.index_of(route.nodes.back())) !=
            agv.keep_clear.end())
          route.cost += options.in_the_way_cost;
    // Standing on a block's exit plugs it: waiting there costs more than any way round.
    if (aware && std::find(agv.no_stop.begin(), agv.no_stop.end(), agv.node) != agv.no_stop.end())
      group[0].cost += std::max(weight, 1.0) * plant.num_nodes();
    if (blocks) {  // same choice, smaller numbers (QUBO penalties grow with costs)
      double lowest = group[0].cost;
      for (const CandidateRoute& route : group) lowest = std::min(lowest, route.cost);
      for (CandidateRoute& route : group) route.cost -= lowest;
    }
    problem.routes.push_back(std::move(group));
  }
  problem.finalize();
  problem.node_ids = plant.id_table();
  return problem;
}

}  // namespace agvroute
