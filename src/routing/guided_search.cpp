#include "routing/guided_search.hpp"

#include <algorithm>
#include <limits>

namespace agvroute {

void ArcSurcharges::add(int arc, long weight) {
  if (weight <= 0) return;
  if (extra_[arc] == 0) touched_.push_back(arc);
  extra_[arc] += weight;
}

void ArcSurcharges::raise_to(int arc, long weight) {
  if (weight <= extra_[arc]) return;
  if (extra_[arc] == 0) touched_.push_back(arc);
  extra_[arc] = weight;
}

void ArcSurcharges::clear() {
  for (int a : touched_) extra_[a] = 0;
  touched_.clear();
}

namespace {

struct Item {
  long f, g;
  int v;
};
// Lower priority first for std::push_heap: least f, then deepest (largest g), then lowest node.
bool lower_priority(const Item& a, const Item& b) {
  if (a.f != b.f) return a.f > b.f;
  if (a.g != b.g) return a.g < b.g;
  return a.v > b.v;
}

// Per-thread scratch arrays, valid where their stamp is the current search's.
struct Scratch {
  std::vector<unsigned> seen, settled, judged, known_at;
  std::vector<long> g, known;  // known: exact distance to the goal, found by an earlier search of the session
  std::vector<int> via, next;
  std::vector<char> clean;
  std::vector<Item> heap;
  std::vector<std::pair<int, int>> stack;  // (node, next out-arc to try)
  unsigned now = 0, memo = 0;  // stamps: this search; this session (same goal and weights)

  void begin(int n, bool same_session) {
    if (static_cast<int>(seen.size()) != n || now == std::numeric_limits<unsigned>::max() ||
        memo == std::numeric_limits<unsigned>::max()) {
      seen.assign(n, 0);
      settled.assign(n, 0);
      judged.assign(n, 0);
      known_at.assign(n, 0);
      known.assign(n, 0);
      memo = 0;
      same_session = false;
      g.assign(n, 0);
      via.assign(n, -1);
      next.assign(n, -1);
      clean.assign(n, 0);
      now = 0;
    }
    ++now;
    if (!same_session) ++memo;
    heap.clear();
  }
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// With no extra weight: the shortest path a Dijkstra search from `from` would return (each
// node reached from its lowest-numbered predecessor on a shortest path), found in the table's
// shortest-path DAG from `from` alone.
GuidedPath dag_path(const Plant& plant, const int* row, int from, int goal, int max_nodes, Scratch& s) {
  GuidedPath result;
  result.length = row[from];
  s.stack.assign(1, {from, 0});
  s.seen[from] = s.now;
  while (!s.stack.empty()) {  // marks the DAG: nodes on some shortest path from `from` to `goal`
    const int u = s.stack.back().first;
    s.stack.pop_back();
    for (int a : plant.out_arcs(u)) {
      const int w = plant.arc(a).to;
      if (row[w] == row[u] - 1 && s.seen[w] != s.now) {
        s.seen[w] = s.now;
        s.stack.push_back({w, 0});
      }
    }
  }
  std::vector<int>& nodes = result.nodes;
  for (int w = goal; w != from;) {
    nodes.push_back(w);
    int pred = -1;
    for (int a : plant.in_arcs(w)) {
      const int u = plant.arc(a).from;
      if (s.seen[u] == s.now && row[u] == row[w] + 1 && (pred < 0 || u < pred)) pred = u;
    }
    w = pred;
  }
  nodes.push_back(from);
  std::reverse(nodes.begin(), nodes.end());
  if (static_cast<int>(nodes.size()) > max_nodes) nodes.resize(std::max(max_nodes, 0));
  return result;
}

}  // namespace

namespace {

// The search; `session`: same goal and weights as the previous call on this thread, whose
// findings (clean nodes, exact distances) then still hold.
GuidedPath search(const Plant& plant, const DistanceTable& distances, int from, int goal, const ArcSurcharges& extra,
                  int max_nodes, bool session) {
  GuidedPath result;
  const int* row = distances.row(goal);
  if (row[from] >= DistanceTable::kUnreachable) return result;
  if (extra.arcs().empty() && max_nodes <= 0) return {row[from], {}};
  Scratch& s = scratch();
  s.begin(plant.num_nodes(), session);
  if (extra.arcs().empty()) return dag_path(plant, row, from, goal, max_nodes, s);
  const int n = plant.num_nodes();  // heap items v >= n: reach the goal from v - n at its known distance
  // A node is clean when some shortest path from it (by the table) takes no dearer arc: then
  // the table's distance is exact from there. Nodes closer to the goal than every dearer arc's
  // tail are clean by the preferred path; the others are judged by a depth-first search of the
  // table's shortest-path DAG, remembered for the rest of this search (next: the way on).
  int nearest_dear = std::numeric_limits<int>::max();
  for (int a : extra.arcs()) nearest_dear = std::min(nearest_dear, row[plant.arc(a).from]);
  auto plainly_clean = [&](int v) { return v == goal || row[v] < nearest_dear; };
  auto is_clean = [&](int v) {
    if (plainly_clean(v)) return true;
    if (s.judged[v] == s.memo) return s.clean[v] != 0;
    s.judged[v] = s.memo;
    s.clean[v] = 0;
    s.stack.assign(1, {v, 0});
    while (!s.stack.empty()) {
      auto& [u, k] = s.stack.back();
      const std::vector<int>& out = plant.out_arcs(u);
      if (k == static_cast<int>(out.size())) {
        s.stack.pop_back();  // stays judged not clean
        continue;
      }
      const int a = out[k++];
      const int w = plant.arc(a).to;
      if (row[w] != row[u] - 1 || extra.extra(a) > 0) continue;
      const bool w_clean = plainly_clean(w) || (s.judged[w] == s.memo && s.clean[w]);
      if (w_clean) {
        s.next[u] = w;
        for (std::size_t i = 0; i < s.stack.size(); ++i) {
          const int x = s.stack[i].first;
          s.clean[x] = 1;
          if (i + 1 < s.stack.size()) s.next[x] = s.stack[i + 1].first;
        }
        s.stack.clear();
        return true;
      }
      if (s.judged[w] == s.memo) continue;
      s.judged[w] = s.memo;
      s.clean[w] = 0;
      s.stack.push_back({w, 0});
    }
    return false;
  };
  int end = -1;
  s.seen[from] = s.now;
  s.g[from] = 0;
  s.via[from] = -1;
  s.heap.push_back({row[from], 0, from});
  while (!s.heap.empty()) {
    std::pop_heap(s.heap.begin(), s.heap.end(), lower_priority);
    const Item item = s.heap.back();
    s.heap.pop_back();
    if (item.v >= n) {
      end = item.v - n;
      result.length = item.f;
      break;
    }
    const int v = item.v;
    if (s.settled[v] == s.now || item.g != s.g[v]) continue;
    s.settled[v] = s.now;
    if (max_nodes > 0 && v == goal) {  // a path is wanted: settle every node with f <= L, below
      end = v;
      result.length = item.g;
      break;
    }
    if (max_nodes == 0 && is_clean(v)) {
      end = v;
      result.length = item.g + row[v];
      break;
    }
    if (s.known_at[v] == s.memo && max_nodes == 0) {  // known from an earlier search: a way to the goal
      s.heap.push_back({item.g + s.known[v], item.g + s.known[v], v + n});
      std::push_heap(s.heap.begin(), s.heap.end(), lower_priority);
    }
    for (int a : plant.out_arcs(v)) {
      const int w = plant.arc(a).to;
      if (row[w] >= DistanceTable::kUnreachable || s.settled[w] == s.now) continue;
      const long ng = item.g + 1 + extra.extra(a);
      if (s.seen[w] != s.now || ng < s.g[w]) {
        s.seen[w] = s.now;
        s.g[w] = ng;
        s.via[w] = v;
        s.heap.push_back({ng + row[w], ng, w});
        std::push_heap(s.heap.begin(), s.heap.end(), lower_priority);
      }
    }
  }
  if (end < 0) return result;  // cannot happen while the table says the goal is reachable
  for (int u = end; u >= 0; u = s.via[u]) {  // exact distances for the rest of the session
    if (u == end && s.known_at[u] == s.memo) continue;
    s.known_at[u] = s.memo;
    s.known[u] = result.length - s.g[u];
  }
  if (max_nodes == 0) return result;
  // The path a Dijkstra search from `from` would return: settle every node with f <= L (the
  // nodes of every shortest path among them), then walk back from the goal, each node reached
  // from the predecessor on a shortest path with the least distance from `from`, then the
  // lowest number (the order in which Dijkstra settles nodes).
  const long L = result.length;
  while (!s.heap.empty() && s.heap.front().f <= L) {
    std::pop_heap(s.heap.begin(), s.heap.end(), lower_priority);
    const Item item = s.heap.back();
    s.heap.pop_back();
    const int v = item.v;
    if (s.settled[v] == s.now || item.g != s.g[v]) continue;
    s.settled[v] = s.now;
    for (int a : plant.out_arcs(v)) {
      const int w = plant.arc(a).to;
      if (row[w] >= DistanceTable::kUnreachable || s.settled[w] == s.now) continue;
      const long ng = item.g + 1 + extra.extra(a);
      if (ng + row[w] > L) continue;
      if (s.seen[w] != s.now || ng < s.g[w]) {
        s.seen[w] = s.now;
        s.g[w] = ng;
        s.heap.push_back({ng + row[w], ng, w});
        std::push_heap(s.heap.begin(), s.heap.end(), lower_priority);
      }
    }
  }
  std::vector<int>& nodes = result.nodes;
  for (int w = goal; w != from;) {
    nodes.push_back(w);
    int pred = -1;
    for (int a : plant.in_arcs(w)) {
      const int u = plant.arc(a).from;
      if (s.settled[u] != s.now || s.g[u] + 1 + extra.extra(a) != s.g[w]) continue;
      if (pred < 0 || std::pair(s.g[u], u) < std::pair(s.g[pred], pred)) pred = u;
    }
    w = pred;
  }
  nodes.push_back(from);
  std::reverse(nodes.begin(), nodes.end());
  if (static_cast<int>(nodes.size()) > max_nodes) nodes.resize(max_nodes);
  return result;
}

}  // namespace

GuidedPath guided_shortest_path(const Plant& plant, const DistanceTable& distances, int from, int goal,
                                const ArcSurcharges& extra, int max_nodes) {
  return search(plant, distances, from, goal, extra, max_nodes, false);
}

std::vector<long> guided_distances(const Plant& plant, const DistanceTable& distances, const std::vector<int>& from,
                                   int goal, const ArcSurcharges& extra) {
  std::vector<long> out;
  for (std::size_t k = 0; k < from.size(); ++k)
    out.push_back(search(plant, distances, from[k], goal, extra, 0, k > 0).length);
  return out;
}

}  // namespace agvroute
