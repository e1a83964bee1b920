#pragma once
// What goes wrong on a real floor, as the world simulates it (docs/faults.md). Every part is
// off by default, seeded and reproducible:
//   - delays: in each step each AGV fails to advance with probability `delay_prob` (it brakes
//     for a person, loses a step on a turn);
//   - breakdowns: each working AGV breaks down at `breakdown_rate` per AGV-hour of simulated
//     time and stays where it is for a number of steps drawn uniformly from
//     [breakdown_min_steps, breakdown_max_steps], blocking its node until repaired;
//   - blocked nodes and road segments for time windows (a pallet in the aisle), from a file, and
//     random "person in the aisle" events: at `person_rate` per hour of simulated time a random
//     node is blocked for a number of steps drawn from [person_min_steps, person_max_steps];
//   - plan latency: the plan for a period is computed from the fleet as it was `latency_steps`
//     steps earlier, as when plans reach the vehicles late;
//   - manual moves: at step t an operator puts AGV i down on another (free) node.
// The paper's closing remark names these as the test a practical controller must pass
// (Haba, Ohzeki & Tanaka, Sci. Rep. 2022, Discussion).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/fleet_snapshot.hpp"
#include "plant/plant.hpp"

namespace agvroute {

// A node (segment < 0) or a road segment (node < 0) that cannot be used in steps [from, to).
struct BlockedWindow {
  int node = -1;     // node index
  int segment = -1;  // physical road segment
  int from = 0, to = 0;
};

struct ScheduledBreakdown {
  int t = 1;      // breaks down in step t
  int agv = 0;
  int steps = 1;  // for this many steps
};

struct ManualMove {
  int t = 0;     // after step t (t >= 1)
  int agv = 0;
  int node = 0;  // node index
};

struct FaultConfig {
  double delay_prob = 0;
  double breakdown_rate = 0;  // per AGV-hour
  int breakdown_min_steps = 60, breakdown_max_steps = 300;
  std::vector<ScheduledBreakdown> scheduled_breakdowns;  // on top of the random ones
  std::vector<BlockedWindow> blocked;
  double person_rate = 0;  // random blocked-node events per hour over the whole plant
  int person_min_steps = 5, person_max_steps = 30;
  int latency_steps = 0;
  std::vector<ManualMove> manual_moves;
  // A broken-down AGV that has not picked up its task yet gives it back after this many steps
  // (a loaded one keeps its load); 0 = never.
  int release_after_steps = 30;
  bool any() const {
    return delay_prob > 0 || breakdown_rate > 0 || !scheduled_breakdowns.empty() || !blocked.empty() ||
           person_rate > 0 || latency_steps > 0 || !manual_moves.empty();
  }
};

// The random "person in the aisle" windows of a run of `steps` steps, drawn from the seed.
std::vector<BlockedWindow> person_windows(const FaultConfig& faults, const Plant& plant, int steps,
                                          std::uint64_t seed, double step_seconds);

// Checks the values (InputError naming the flag); `agvs` for manual moves.
void check_faults(const FaultConfig& faults, const Plant& plant, int agvs);

// Blocked-windows file (JSON):
//   {"blocked": [{"node": 17, "from": 100, "to": 250},
//                {"edge": [4, 5], "from": 0, "to": 60}]}
// "node" names a node, "edge" the road segment between two adjacent nodes (either direction);
// "from" (default 0) and "to" are steps, from < to. Node ids as in the plant file.
std::vector<BlockedWindow> load_blocked_windows(const std::filesystem::path& path, const Plant& plant);

// `t,agv,steps` as given to --break-down.
ScheduledBreakdown parse_breakdown(const std::string& text);
// `t,agv,node` (node by id) as given to --manual-move.
ManualMove parse_manual_move(const std::string& text, const Plant& plant);

// What the faults did in a run (trace.json's "faults", summary.json's counts).
struct FaultLog {
  struct Breakdown {
    int agv, from, to;  // broken in steps from..to-1
  };
  struct Move {
    int t, agv, node;  // node index
    bool done;         // false: the node was taken
  };
  std::vector<std::pair<int, int>> delays;  // (step, AGV) that wanted to move and failed to
  std::vector<std::pair<int, int>> holds;   // (step, AGV) the interlock kept where it was
  std::vector<Breakdown> breakdowns;
  std::vector<Move> manual_moves;
  int released_tasks = 0;
  // The longest stall of an AGV whose waiting no fault explains (docs/faults.md, "Measurements"):
  // it is not broken down, every way from its node to its goal is open (avoids broken-down AGVs'
  // nodes, blocked nodes and blocked segments), and it is not queued in a single lane behind an
  // AGV that is fault-bound in this sense. A controller that fails to route round shows here.
  int max_stall_not_fault_bound = 0;
  // The earlier, looser measure: not broken down and not waiting right behind a broken-down AGV
  // or a blocked node (its preferred next node is neither); an AGV with a way round counts as
  // bound, one queued further back does not.
  int max_stall_not_next_to_fault = 0;
};

// The faults of one run, drawn step by step from the seed: the same for a seed whatever the
// controller does.
class FaultModel {
 public:
  FaultModel(const FaultConfig& config, const Plant& plant, int agvs, std::uint64_t seed, double step_seconds);
  // Draws step t's delays and breakdowns (t >= 1, in order); records breakdowns in `log`.
  void draw(int t, FaultLog& log);
  bool delayed(int agv) const { return delayed_[agv]; }
  bool broken(int agv, int t) const { return t < broken_until_[agv]; }
  int broken_steps(int agv, int t) const { return broken(agv, t) ? broken_until_[agv] - t : 0; }
  int broken_since(int agv) const { return broken_from_[agv]; }
  // What is blocked in step t, per node and per segment, and as a list with steps left.
  const std::vector<bool>& node_blocked(int t);
  const std::vector<bool>& segment_blocked(int t);
  std::vector<BlockedResource> blocked_at(int t) const;

 private:
  void update_blocked(int t);

  const FaultConfig& config_;
  std::uint64_t seed_;
  double breakdown_per_step_;
  std::vector<bool> delayed_;
  std::vector<int> broken_until_, broken_from_;
  std::vector<bool> node_blocked_, segment_blocked_;
  int blocked_for_ = -1;
};

// summary.json's "faults" object: the settings as used and what happened.
nlohmann::json faults_json(const FaultConfig& faults, const FaultLog& log, const Plant& plant);
// trace.json's "faults" object: every delay, hold, breakdown, blocked window and manual move.
nlohmann::json fault_trace_json(const FaultConfig& faults, const FaultLog& log, const Plant& plant);

}  // namespace agvroute
