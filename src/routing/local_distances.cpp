#include "routing/local_distances.hpp"

#include <algorithm>
#include <functional>

namespace agvroute {

Ball::Ball(const Plant& plant) : stamp_of_(plant.num_nodes(), 0), depth_(plant.num_nodes(), 0) {
  out_begin_.assign(1, 0);
  in_begin_.assign(1, 0);
  for (int v = 0; v < plant.num_nodes(); ++v) {
    for (int a : plant.out_arcs(v)) out_.push_back({plant.arc(a).to, a});
    for (int a : plant.in_arcs(v)) in_.push_back({plant.arc(a).from, a});
    out_begin_.push_back(static_cast<int>(out_.size()));
    in_begin_.push_back(static_cast<int>(in_.size()));
  }
}

void Ball::compute(int centre, int radius) {
  if (++stamp_ == 0) {
    std::fill(stamp_of_.begin(), stamp_of_.end(), 0);
    stamp_ = 1;
  }
  nodes_.assign(1, centre);
  stamp_of_[centre] = stamp_;
  depth_[centre] = 0;
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const int v = nodes_[k];
    if (depth_[v] == radius) continue;
    for (const Hop* h = out_begin(v); h != out_end(v); ++h) {
      if (stamp_of_[h->node] == stamp_) continue;
      stamp_of_[h->node] = stamp_;
      depth_[h->node] = depth_[v] + 1;
      nodes_.push_back(h->node);
    }
  }
}

void LocalDistances::compute(const Ball& ball, int goal, DistanceTable::Row row, const ArcSurcharges& extra) {
  ball_ = &ball;
  goal_ = goal;
  row_ = row;
  extra_ = &extra;
  settled_ = false;
}

void LocalDistances::settle() {
  settled_ = true;
  plain_ = true;
  if (extra_->arcs().empty()) return;
  const Ball& ball = *ball_;
  for (int v : ball.nodes())
    for (const Ball::Hop* h = ball.out_begin(v); h != ball.out_end(v); ++h) plain_ = plain_ && extra_->extra(h->arc) == 0;
  if (plain_) return;
  // Each ball node's way out of the ball (an arc to a node outside, then the table), or the
  // goal; then a reverse Dijkstra inside the ball on Dial's buckets (Dial 1969: the keys are
  // whole numbers, most arcs weigh 1), a heap for keys further ahead than the buckets reach.
  constexpr long kNone = DistanceTable::kUnreachable;
  long lowest = kNone;
  for (int v : ball.nodes()) {
    long best = v == goal_ ? 0 : kNone;
    for (const Ball::Hop* h = ball.out_begin(v); h != ball.out_end(v); ++h) {
      if (ball.contains(h->node)) continue;
      if (const long on = row_[h->node]; on < kNone) best = std::min(best, on + 1 + extra_->extra(h->arc));
    }
    value_[v] = best;
    lowest = std::min(lowest, best);
  }
  if (lowest >= kNone) return;
  for (auto& bucket : buckets_) bucket.clear();
  far_.clear();
  long key = lowest;
  auto push = [&](long k, int v) {
    if (k - key < kBuckets) buckets_[k % kBuckets].push_back(v);
    else far_.push_back({k, v}), std::push_heap(far_.begin(), far_.end(), std::greater<>());
  };
  for (int v : ball.nodes())
    if (value_[v] < kNone) push(value_[v], v);
  while (true) {
    std::vector<int>& bucket = buckets_[key % kBuckets];
    while (!far_.empty() && far_.front().first == key) {  // due now: into this key's bucket
      std::pop_heap(far_.begin(), far_.end(), std::greater<>());
      bucket.push_back(far_.back().second);
      far_.pop_back();
    }
    for (std::size_t k = 0; k < bucket.size(); ++k) {  // the bucket may grow meanwhile (no zero weights, but keep it general)
      const int w = bucket[k];
      if (value_[w] != key) continue;
      for (const Ball::Hop* h = ball.in_begin(w); h != ball.in_end(w); ++h) {
        const int u = h->node;
        if (!ball.contains(u)) continue;
        const long nd = key + 1 + extra_->extra(h->arc);
        if (nd < value_[u]) {
          value_[u] = nd;
          push(nd, u);
        }
      }
    }
    bucket.clear();
    long next = -1;  // the next key with anything queued
    for (long k = 1; k < kBuckets; ++k)
      if (!buckets_[(key + k) % kBuckets].empty()) {
        next = key + k;
        break;
      }
    if (!far_.empty() && (next < 0 || far_.front().first < next)) next = far_.front().first;
    if (next < 0) return;
    key = next;
  }
}

long LocalDistances::at(int v) {
  if (!settled_) settle();
  if (plain_ || !ball_->contains(v)) return row_[v];
  return value_[v];
}

}  // namespace agvroute
