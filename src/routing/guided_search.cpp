#include "routing/guided_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace agvroute {

void ArcSurcharges::add(int arc, long weight) {
  if (weight <= 0) return;
  if (extra_[arc] == 0) {
    touched_.push_back(arc);
    weighted_[arc >> 6] |= std::uint64_t{1} << (arc & 63);
  }
  extra_[arc] += weight;
}

void ArcSurcharges::raise_to(int arc, long weight) {
  if (weight <= extra_[arc]) return;
  if (extra_[arc] == 0) {
    touched_.push_back(arc);
    weighted_[arc >> 6] |= std::uint64_t{1} << (arc & 63);
  }
  extra_[arc] = weight;
}

void ArcSurcharges::clear() {
  for (int a : touched_) {
    extra_[a] = 0;
    weighted_[a >> 6] = 0;
  }
  touched_.clear();
}

namespace {

// The heuristic's row: the plant's table (exact for unit arcs) or a WeightedRow (exact for arcs
// of weight 1 + base(a)). An arc is tight when it lies on a shortest path by the row.
// A WeightedRow is settled lazily, so the searches ask it only as much as they need:
// at_most(v, limit) is the row's value if that is at most `limit` (else some larger number),
// and lower_bound(v) what it knows without settling more (exact where known(v)).
struct Hop {
  int node, arc;
};
struct PlainRow {
  static constexpr long kNone = DistanceTable::kUnreachable;
  const Plant& plant;
  DistanceTable::Row row;
  int out_count(int v) const { return static_cast<int>(plant.out_arcs(v).size()); }
  Hop out(int v, int k) const {
    const int a = plant.out_arcs(v)[k];
    return {plant.arc(a).to, a};
  }
  int in_count(int v) const { return static_cast<int>(plant.in_arcs(v).size()); }
  Hop in(int v, int k) const {
    const int a = plant.in_arcs(v)[k];
    return {plant.arc(a).from, a};
  }
  long operator[](int v) const { return row[v]; }
  long at_most(int v, long) const { return row[v]; }
  long lower_bound(int v) const { return row[v]; }
  bool known(int) const { return true; }
  long base(int) const { return 0; }
  bool unreachable(int v) const { return row[v] >= kNone; }
};
struct WeightedRowView {
  static constexpr long kNone = WeightedRow::kUnreachable;
  WeightedRow* row;
  int out_count(int v) const { return row->out_end(v) - row->out_begin(v); }
  Hop out(int v, int k) const {
    const auto& h = row->out_hop(row->out_begin(v) + k);
    return {h.node, h.arc};
  }
  int in_count(int v) const { return row->in_end(v) - row->in_begin(v); }
  Hop in(int v, int k) const {
    const auto& h = row->in_hop(row->in_begin(v) + k);
    return {h.node, h.arc};
  }
  long operator[](int v) const { return row->at(v); }
  long at_most(int v, long limit) const { return row->at_most(v, limit); }
  long lower_bound(int v) const { return row->lower_bound(v); }
  bool known(int v) const { return row->known(v); }
  long base(int a) const { return row->base().extra(a); }
  bool unreachable(int v) const { return row->at(v) >= kNone; }
};

// f = g + the row's value at v, or with `lazy` only a lower bound of it (made exact, or
// raised and queued again, when the item comes to the top).
struct Item {
  long f, g;
  int v;
  bool lazy = false;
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
  // The session's dearer arcs: whether there are any, and the least row value at their tails.
  bool any_dear = false;
  long nearest_dear = 0;

  // Starts a search; returns whether the session's findings still hold.
  bool begin(int n, bool same_session) {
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
    return same_session;
  }
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// With no extra weight: the shortest path a Dijkstra search from `from` would return (each
// node reached from its lowest-numbered predecessor on a shortest path), found in the table's
// shortest-path DAG from `from` alone.
template <class Row>
GuidedPath dag_path(const Row& row, int from, int goal, int max_nodes, Scratch& s) {
  GuidedPath result;
  result.length = row[from];
  s.stack.assign(1, {from, 0});
  s.seen[from] = s.now;
  while (!s.stack.empty()) {  // marks the DAG: nodes on some shortest path from `from` to `goal`
    const int u = s.stack.back().first;
    s.stack.pop_back();
    for (int k = 0, m = row.out_count(u); k < m; ++k) {
      const auto [w, a] = row.out(u, k);
      if (s.seen[w] == s.now) continue;
      const long want = row[u] - 1 - row.base(a);
      if (want >= 0 && row.at_most(w, want) == want) {
        s.seen[w] = s.now;
        s.stack.push_back({w, 0});
      }
    }
  }
  std::vector<int>& nodes = result.nodes;
  for (int w = goal; w != from;) {
    nodes.push_back(w);
    int pred = -1;  // least distance from `from` (the largest row value), then the lowest number
    for (int k = 0, m = row.in_count(w); k < m; ++k) {
      const auto [u, a] = row.in(w, k);
      if (s.seen[u] == s.now && row[u] == row[w] + 1 + row.base(a) &&
          (pred < 0 || std::pair(-row[u], u) < std::pair(-row[pred], pred)))
        pred = u;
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
// findings (clean nodes, exact distances, the dearer arcs) then still hold.
template <class Row>
GuidedPath search(const Plant& plant, const Row& row, int from, int goal, const ArcSurcharges& extra, int max_nodes,
                  bool session) {
  GuidedPath result;
  if (row.unreachable(from)) return result;
  Scratch& s = scratch();
  if (!s.begin(plant.num_nodes(), session)) {
    // Dearer arcs: those whose weight exceeds what the row was computed with. A node is clean
    // when some shortest path from it (by the table) takes no dearer arc: then the table's
    // distance is exact from there. Nodes closer to the goal than every dearer arc's tail are
    // clean by the preferred path; the others are judged by a depth-first search of the table's
    // shortest-path DAG, remembered for the rest of the session (next: the way on).
    s.any_dear = false;
    s.nearest_dear = std::numeric_limits<long>::max();
    for (int a : extra.arcs())
      if (extra.extra(a) > row.base(a)) {
        s.any_dear = true;
        s.nearest_dear = std::min(s.nearest_dear, row[plant.arc(a).from]);
      }
  }
  if (!s.any_dear && max_nodes <= 0) return {row[from], {}};
  if (!s.any_dear) return dag_path(row, from, goal, max_nodes, s);
  const int n = plant.num_nodes();  // heap items v >= n: reach the goal from v - n at its known distance
  const long nearest_dear = s.nearest_dear;
  auto plainly_clean = [&](int v) { return v == goal || row[v] < nearest_dear; };
  auto is_clean = [&](int v) {
    if (plainly_clean(v)) return true;
    if (s.judged[v] == s.memo) return s.clean[v] != 0;
    s.judged[v] = s.memo;
    s.clean[v] = 0;
    s.stack.assign(1, {v, 0});
    while (!s.stack.empty()) {
      auto& [u, k] = s.stack.back();
      if (k == row.out_count(u)) {
        s.stack.pop_back();  // stays judged not clean
        continue;
      }
      const auto [w, a] = row.out(u, k++);
      if (extra.extra(a) > row.base(a)) continue;
      const long want = row[u] - 1 - row.base(a);
      if (want < 0 || row.at_most(w, want) != want) continue;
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
  // A lazy item at the top: exact if the row's value is its bound; else queued again with the
  // bound the row now gives (larger), unless the node cannot reach the goal.
  auto exact_item = [&](const Item& item) {
    const long h = item.f - item.g;
    if (row.at_most(item.v, h) <= h) return true;
    const long raised = row.lower_bound(item.v);
    if (raised < Row::kNone) {
      s.heap.push_back({item.g + raised, item.g, item.v, !row.known(item.v)});
      std::push_heap(s.heap.begin(), s.heap.end(), lower_priority);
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
    if (item.lazy && !exact_item(item)) continue;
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
    for (int k = 0, m = row.out_count(v); k < m; ++k) {
      const auto [w, a] = row.out(v, k);
      if (s.settled[w] == s.now) continue;
      const long h = row.lower_bound(w);
      if (h >= Row::kNone) continue;
      const long ng = item.g + 1 + extra.extra(a);
      if (s.seen[w] != s.now || ng < s.g[w]) {
        s.seen[w] = s.now;
        s.g[w] = ng;
        s.via[w] = v;
        s.heap.push_back({ng + h, ng, w, !row.known(w)});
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
    if (item.lazy && !exact_item(item)) continue;
    s.settled[v] = s.now;
    for (int k = 0, m = row.out_count(v); k < m; ++k) {
      const auto [w, a] = row.out(v, k);
      if (s.settled[w] == s.now) continue;
      const long ng = item.g + 1 + extra.extra(a);
      if (ng > L) continue;
      const long h = row.at_most(w, L - ng);
      if (h > L - ng) continue;
      if (s.seen[w] != s.now || ng < s.g[w]) {
        s.seen[w] = s.now;
        s.g[w] = ng;
        s.heap.push_back({ng + h, ng, w});
        std::push_heap(s.heap.begin(), s.heap.end(), lower_priority);
      }
    }
  }
  std::vector<int>& nodes = result.nodes;
  for (int w = goal; w != from;) {
    nodes.push_back(w);
    int pred = -1;
    for (int k = 0, m = row.in_count(w); k < m; ++k) {
      const auto [u, a] = row.in(w, k);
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
  return search(plant, PlainRow{plant, distances.row(goal)}, from, goal, extra, max_nodes, false);
}

std::vector<long> guided_distances(const Plant& plant, const DistanceTable& distances, const std::vector<int>& from,
                                   int goal, const ArcSurcharges& extra) {
  std::vector<long> out;
  const PlainRow row{plant, distances.row(goal)};
  for (std::size_t k = 0; k < from.size(); ++k) out.push_back(search(plant, row, from[k], goal, extra, 0, k > 0).length);
  return out;
}

GuidedPath guided_shortest_path(const Plant& plant, WeightedRow& row, int from, const ArcSurcharges& extra,
                                int max_nodes) {
  return search(plant, WeightedRowView{&row}, from, row.goal(), extra, max_nodes, false);
}

std::vector<long> guided_distances(const Plant& plant, WeightedRow& row, const std::vector<int>& from,
                                   const ArcSurcharges& extra) {
  std::vector<long> out;
  const WeightedRowView view{&row};
  for (std::size_t k = 0; k < from.size(); ++k) out.push_back(search(plant, view, from[k], row.goal(), extra, 0, k > 0).length);
  return out;
}

// Dial's buckets (Dial 1969) for keys up to kNear ahead, a binary heap for the rest (closed
// arcs), each node settled once at its least distance. The key is distance + bound: the bound
// changes by at most 1 along an arc and never overestimates, so keys never decrease along the
// search and every node settled is exact.
namespace {
constexpr long kNear = 62, kBuckets = kNear + 2;
bool far_later(const std::pair<long, int>& x, const std::pair<long, int>& y) { return x > y; }
double manhattan(const Node& a, const Node& b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y); }
}  // namespace

WeightedRow::WeightedRow(const Plant& plant) : plant_(plant) {
  const int n = plant.num_nodes();
  in_begin_.assign(1, 0);
  out_begin_.assign(1, 0);
  for (int v = 0; v < n; ++v) {
    for (int a : plant.in_arcs(v)) {
      in_.push_back({plant.arc(a).from, a});
      reach_ = std::max(reach_, manhattan(plant.node(plant.arc(a).from), plant.node(v)));
    }
    in_begin_.push_back(static_cast<int>(in_.size()));
    for (int a : plant.out_arcs(v)) out_.push_back({plant.arc(a).to, a});
    out_begin_.push_back(static_cast<int>(out_.size()));
    xy_.push_back(plant.node(v).x);
    xy_.push_back(plant.node(v).y);
  }
  scale_ = (1 - 1e-9) / reach_;
  buckets_.resize(kBuckets);
}

long WeightedRow::bound(int node) const {
  if (toward_ < 0) return 0;
  // Every arc covers at most reach_; scale_ is shaved so that rounding never makes the bound too large.
  return static_cast<long>((std::abs(xy_[2 * node] - tx_) + std::abs(xy_[2 * node + 1] - ty_)) * scale_);
}

void WeightedRow::compute(int goal, const ArcSurcharges& base, int toward) {
  goal_ = goal;
  toward_ = toward;
  base_ = &base;
  const int n = plant_.num_nodes();
  if (static_cast<int>(row_.size()) != n || now_ >= std::numeric_limits<unsigned>::max() - 2) {
    row_.assign(n, kUnreachable);
    seen_.assign(n, 0);
    now_ = 0;
  }
  now_ += 2;  // seen_[v] == now_: row_[v] is an upper bound; now_ + 1: exact (settled)
  for (auto& b : buckets_) b.clear();
  far_.clear();
  if (toward >= 0) {
    tx_ = plant_.node(toward).x;
    ty_ = plant_.node(toward).y;
  }
  key_ = bound(goal);
  exhausted_ = false;
  cursor_ = 0;
  row_[goal] = 0;
  seen_[goal] = now_;
  buckets_[key_ % kBuckets].push_back(goal);
}

bool WeightedRow::settle_next() {
  while (true) {
    std::vector<int>& bucket = buckets_[key_ % kBuckets];
    int v = -1;
    while (v < 0 && cursor_ < bucket.size()) {  // the bucket may grow meanwhile: an arc can keep the key
      const int u = bucket[cursor_++];
      if (seen_[u] == now_ && row_[u] + bound(u) == key_) v = u;
    }
    while (v < 0 && !far_.empty() && far_.front().first == key_) {
      std::pop_heap(far_.begin(), far_.end(), far_later);
      const int u = far_.back().second;
      far_.pop_back();
      if (seen_[u] == now_ && row_[u] + bound(u) == key_) v = u;
    }
    if (v >= 0) {
      seen_[v] = now_ + 1;
      const long dv = row_[v];
      for (int k = in_begin_[v]; k < in_begin_[v + 1]; ++k) {
        const int u = in_[k].node;
        const long nd = dv + 1 + base_->extra(in_[k].arc);
        if (seen_[u] == now_ + 1 || (seen_[u] == now_ && nd >= row_[u])) continue;
        row_[u] = nd;
        seen_[u] = now_;
        const long key = nd + bound(u);  // in [key_, key_ + weight + 1]
        if (key - key_ <= kNear) {
          buckets_[key % kBuckets].push_back(u);
        } else {
          far_.push_back({key, u});
          std::push_heap(far_.begin(), far_.end(), far_later);
        }
      }
      return true;
    }
    bucket.clear();
    cursor_ = 0;
    long next = -1;  // the next key with anything queued: a bucket within kNear, else the heap's least
    for (long k = 1; k <= kNear; ++k)
      if (!buckets_[(key_ + k) % kBuckets].empty()) {
        next = key_ + k;
        break;
      }
    if (!far_.empty() && (next < 0 || far_.front().first < next)) next = far_.front().first;
    if (next < 0) {
      exhausted_ = true;
      return false;
    }
    key_ = next;
  }
}

long WeightedRow::at(int node) {
  while (seen_[node] != now_ + 1)
    if (!settle_next()) return kUnreachable;
  return row_[node];
}

long WeightedRow::at_most(int node, long limit) {
  const long b = bound(node);
  while (seen_[node] != now_ + 1) {
    if (key_ > limit + b) return limit + 1;  // its distance is at least key_ - b
    if (!settle_next()) return kUnreachable;
  }
  return row_[node];
}

long WeightedRow::lower_bound(int node) const {
  if (seen_[node] == now_ + 1) return row_[node];
  if (exhausted_) return kUnreachable;
  return std::max(0L, key_ - bound(node));
}

}  // namespace agvroute
