#pragma once
// Deadlock detection, a metric of the world (docs/deadlocks.md).
//
// Each period the controller builds a wait-for graph: AGV i waits for AGV j when i has a
// task, did not move in the whole period, and the node it would take first towards its goal
// (routing/candidates.hpp, preferred_next) is where j stands at the end of the period. A
// wait-for graph has out-degree at most one, so every chain ends in a cycle or at an AGV
// that waits for nobody. Deadlocked, in a period, are
//   - the AGVs on a cycle (nobody on it can ever move first: a deadlock at once), and
//   - the AGVs that have waited `long_wait` periods or more on a chain that ends in such a
//     cycle or at a parked AGV (one without a task, which will not move by itself).
// Deadlocked AGVs linked through the graph form one deadlock. A deadlock is *detected* in
// the first period it appears (a group that overlaps an open one continues it), and
// *resolved* in the first period in which none of its AGVs is deadlocked any more.
//
// A run that ends is censored: a deadlock detected in its last periods has had no time to be
// resolved. After close_measurement() the tracker goes on following the deadlocks detected
// so far (the *measured* ones) but counts no new ones; the simulator runs settling periods
// until every measured deadlock is resolved or a bound passes (SimulationConfig::settle_periods).
#include <vector>

#include "control/fleet_snapshot.hpp"

namespace agvroute {

// waits_for[i] = j, or -1. `fleet` is the fleet at the end of the period, `moved` whether
// each AGV moved in the period.
std::vector<int> wait_for_graph(const FleetSnapshot& fleet, const std::vector<bool>& moved);

// Which AGVs are deadlocked this period (see above). `stall_periods` counts consecutive
// periods each AGV has had a task and not moved (this one included).
std::vector<bool> deadlocked_agvs(const std::vector<int>& waits_for, const std::vector<int>& goals,
                                  const std::vector<int>& stall_periods, int long_wait);

class DeadlockTracker {
 public:
  explicit DeadlockTracker(int agvs) : episode_of_(agvs, -1) {}
  // Feeds one period; returns the AGVs deadlocked in it (sorted), empty when none.
  std::vector<int> update(const std::vector<int>& waits_for, const std::vector<bool>& deadlocked);
  int detected() const { return detected_; }
  int resolved() const { return resolved_; }
  // Periods the oldest deadlock still open has lasted (0: none open). A deadlock open when a
  // run ends is not a jam if it is younger than the stall bound: the rescue acts on stalls.
  int oldest_open() const;
  // From now on, detected() and resolved() count only the deadlocks detected so far, and
  // oldest_open() looks only at those; open_measured() says whether one is still open.
  void close_measurement() { measuring_ = false; }
  bool open_measured() const;

 private:
  std::vector<int> started_;       // per deadlock id: the update that detected it
  int updates_ = 0;
  std::vector<int> episode_of_;    // open deadlock each AGV belongs to, or -1
  std::vector<int> merged_count_;  // per deadlock id: how many detections it stands for
  std::vector<int> measured_count_;  // per deadlock id: how many of those were made while measuring
  int detected_ = 0, resolved_ = 0;
  bool measuring_ = true;
};

}  // namespace agvroute
