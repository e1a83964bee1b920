#include "control/deadlock.hpp"

#include <algorithm>
#include <map>
#include <numeric>


namespace agvroute {

std::vector<int> wait_for_graph(const FleetSnapshot& fleet, const std::vector<bool>& moved) {
  std::vector<int> waits_for(fleet.size(), -1);
  for (int i = 0; i < fleet.size(); ++i) {
    if (fleet.agv(i).goal < 0 || moved[i]) continue;
    const int next = fleet.preferred_next(i);
    if (next >= 0 && fleet.standing(next) >= 0) waits_for[i] = fleet.standing(next);
  }
  return waits_for;
}

std::vector<bool> deadlocked_agvs(const std::vector<int>& waits_for, const std::vector<int>& goals,
                                  const std::vector<int>& stall_periods, int long_wait) {
  const int n = static_cast<int>(waits_for.size());
  std::vector<bool> on_cycle(n, false), deadlocked(n, false);
  // Out-degree <= 1: follow each chain; a node seen again in the same walk closes a cycle.
  std::vector<int> walk_of(n, -1);
  for (int start = 0; start < n; ++start) {
    int v = start;
    while (v >= 0 && walk_of[v] < 0) {
      walk_of[v] = start;
      v = waits_for[v];
    }
    if (v >= 0 && walk_of[v] == start)
      for (int u = v; !on_cycle[u]; u = waits_for[u]) on_cycle[u] = true;
  }
  for (int i = 0; i < n; ++i) {
    if (on_cycle[i]) {
      deadlocked[i] = true;
      continue;
    }
    if (waits_for[i] < 0 || stall_periods[i] < long_wait) continue;
    int end = i;  // the chain's end: a cycle member or an AGV that waits for nobody
    while (waits_for[end] >= 0 && !on_cycle[end]) end = waits_for[end];
    deadlocked[i] = on_cycle[end] || goals[end] < 0;
  }
  return deadlocked;
}

std::vector<int> DeadlockTracker::update(const std::vector<int>& waits_for, const std::vector<bool>& deadlocked) {
  const int n = static_cast<int>(waits_for.size());
  // Groups: deadlocked AGVs linked through wait-for edges (a parked AGV at a chain's end
  // links the chains that end at it).
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (int i = 0; i < n; ++i)
    if (deadlocked[i]) parent[find(i)] = find(waits_for[i]);
  std::map<int, std::vector<int>> groups;
  for (int i = 0; i < n; ++i)
    if (deadlocked[i]) groups[find(i)].push_back(i);

  std::vector<int> next_episode(n, -1);
  std::vector<bool> continued(merged_count_.size(), false);
  for (const auto& [root, members] : groups) {
    int episode = -1;
    for (int i : members)
      if (episode_of_[i] >= 0 && (episode < 0 || episode_of_[i] < episode)) episode = episode_of_[i];
    if (episode < 0) {
      episode = static_cast<int>(merged_count_.size());
      merged_count_.push_back(1);
      measured_count_.push_back(measuring_ ? 1 : 0);
      started_.push_back(updates_);
      continued.push_back(false);
      detected_ += measuring_;
    }
    for (int i : members) {
      const int old = episode_of_[i];
      if (old >= 0 && old != episode && merged_count_[old] > 0) {  // two deadlocks became one
        merged_count_[episode] += merged_count_[old];
        measured_count_[episode] += measured_count_[old];
        merged_count_[old] = measured_count_[old] = 0;
        started_[episode] = std::min(started_[episode], started_[old]);
      }
      next_episode[i] = episode;
    }
    continued[episode] = true;
  }
  for (int e = 0; e < static_cast<int>(merged_count_.size()); ++e)
    if (!continued[e] && merged_count_[e] > 0) {
      resolved_ += measured_count_[e];
      merged_count_[e] = measured_count_[e] = 0;
    }
  episode_of_ = std::move(next_episode);
  ++updates_;
  std::vector<int> involved;
  for (int i = 0; i < n; ++i)
    if (deadlocked[i]) involved.push_back(i);
  return involved;
}

int DeadlockTracker::oldest_open() const {
  int oldest = 0;
  for (std::size_t e = 0; e < merged_count_.size(); ++e)
    if (measured_count_[e] > 0) oldest = std::max(oldest, updates_ - started_[e]);
  return oldest;
}

bool DeadlockTracker::open_measured() const {
  return std::any_of(measured_count_.begin(), measured_count_.end(), [](int count) { return count > 0; });
}

}  // namespace agvroute
