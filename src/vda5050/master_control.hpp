#pragma once
// agvroute as a VDA 5050 master control. It learns the fleet from `state` and `connection`
// messages, hands out transport tasks, and each period runs a controller (control/controller.hpp)
// on a FleetSnapshot made from the AGVs' reports, then turns the planned moves into orders
// (vda5050/order_builder.hpp):
//   - the period's planned nodes are released into the base as they become free: a node is
//     held by the AGV standing on it and by the AGV it is released to until that AGV reports it
//     has passed it, so no two AGVs are ever released the same node, whatever their delays;
//   - the horizon shows the rest of the route to the AGV's goal;
//   - pick and drop actions ride on the goal node (or go as an instant action when the AGV
//     already stands there); a finished drop completes the task.
// An AGV whose state is stale, that is not ONLINE, or that reports a FATAL error is a fault: the
// planner sees it broken down (an obstacle, control/faults.hpp) and it gets no orders. An AGV
// that lost or rejected an order is given a new one once it stands still; one that runs an order
// the master does not know, or that has waited behind a vehicle that does not move on for
// resync_ms, gets cancelOrder.
// Incoming messages that are oversize, not JSON, invalid (vda5050/validator.hpp), of another
// interface or manufacturer, replayed (headerId not above the last one), or that place an AGV
// off the plant are counted and ignored.
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "control/tasks.hpp"
#include "plant/plant.hpp"
#include "vda5050/link.hpp"
#include "vda5050/messages.hpp"
#include "vda5050/order_builder.hpp"
#include "vda5050/topics.hpp"

namespace agvroute::vda5050 {

struct MasterConfig {
  std::string interface_name = "uagv";
  std::string manufacturer;  // only this manufacturer's AGVs; empty: any
  std::string map_id = "plant";
  std::string solver = "greedy";
  SolverOptions solver_options;
  CandidateOptions candidates;  // candidates.horizon: steps planned per period
  TrafficPolicyOptions traffic;
  std::uint64_t seed = 1;
  std::optional<std::vector<Task>> tasks;  // a fixed list; none: endless from the seed, or from task_topic
  std::string task_topic;                  // tasks arrive here as JSON (docs/vda5050.md)
  long stale_ms = 60'000;    // a state older than this is a fault
  long resync_ms = 10'000;   // an order the AGV has not taken up after this long is given again
  std::size_t max_payload = 256 * 1024;
  int max_agvs = 10'000;
  int horizon_nodes = 12;    // route nodes shown beyond the base
  int fault_steps = 30;      // how long the planner takes a faulted AGV to stay put
};

struct MasterStats {
  long periods = 0, messages_in = 0, messages_out = 0, ignored = 0, send_failures = 0;
  long waiting_periods = 0;  // periods not planned: an AGV announced ONLINE had not reported where it is
  long cancels = 0;  // orders cancelled because the AGV waited behind one that did not move on
  long orders = 0, order_updates = 0, instant_actions = 0, rejections = 0, resyncs = 0;
  int completed_tasks = 0, assigned_tasks = 0;
  std::vector<double> plan_ms;  // per period: snapshot + controller + orders
};

class MasterControl {
 public:
  MasterControl(const Plant& plant, MasterConfig config, Link& link);
  ~MasterControl();

  // Subscribes to the fleet's state and connection topics (and the task topic).
  void start();
  // One incoming message at wall time now_ms; false when it was ignored (on_warning says why).
  bool receive(const Message& message, long now_ms);
  // Releases what has become free along the planned paths (call after a batch of receives).
  void release(long now_ms);
  // Plans one period and sends the orders.
  void period(long now_ms);

  // Stops (startPause) or resumes (stopPause) every AGV at once, by instant action; a paused
  // fleet keeps its orders.
  void pause_fleet(bool pause);

  int size() const { return static_cast<int>(agvs_.size()); }
  // AGV i's serial number and node (index) as last reported.
  const std::string& serial(int i) const;
  int node(int i) const;
  bool faulted(int i, long now_ms) const;
  const MasterStats& stats() const { return stats_; }

  // Hooks: every message sent (topic, payload), and every ignored message or other warning.
  std::function<void(const Message&)> on_send;
  std::function<void(const std::string&)> on_warning;

 private:
  struct Agv;
  bool ignore(const Message& m, const std::string& why);
  bool receive_state(const Message& m, const nlohmann::json& j, long now_ms);
  bool receive_connection(const Message& m, const nlohmann::json& j);
  bool receive_task(const Message& m);
  void send(Agv& agv, TopicKind kind, nlohmann::json body);
  std::vector<Action> goal_action(Agv& agv, int node);
  std::optional<Task> next_task();
  void restart_controller();
  std::vector<int> owners() const;

  const Plant& plant_;
  MasterConfig config_;
  Link& link_;
  DistanceTable distances_;
  std::unique_ptr<Controller> controller_;
  int controller_agvs_ = -1;
  TaskSource tasks_;
  std::deque<Task> queued_tasks_;
  int next_task_id_ = 1'000'000;
  std::vector<std::unique_ptr<Agv>> agvs_;
  std::map<std::string, std::pair<std::string, long>> early_connections_;  // manufacturer/serial -> (connectionState, when)
  MasterStats stats_;
  long now_ = 0;
};

}  // namespace agvroute::vda5050
