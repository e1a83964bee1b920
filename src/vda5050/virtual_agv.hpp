#pragma once
// One virtual AGV that speaks VDA 5050 2.0 as the standard asks of a vehicle (section 6.6.3,
// "order acceptance and rejection"; 6.8 instant actions; 6.10 state):
//   - an order that fails validation, or names a node or edge the plant does not have, is
//     rejected with a validationError / noRouteError in state;
//   - a new orderId is accepted only when the previous base is done (nothing released is left)
//     and its first node is the node the AGV stands on; otherwise orderUpdateError;
//   - an update (same orderId) with a lower orderUpdateId is rejected (orderUpdateError), the
//     same one is ignored, a greater one must start on the current base's last node with the
//     same sequenceId, and replaces the horizon;
//   - it drives along released edges only, one 1 m arc per step, and stops at the base end; it
//     also stops while its safety field sees a vehicle on the next node (fieldViolation);
//   - actions on a node are done on arrival (pick and drop take no time here); instant actions
//     cancelOrder, startPause, stopPause, pick and drop.
#include <deque>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plant/plant.hpp"
#include "vda5050/messages.hpp"

namespace agvroute::vda5050 {

class VirtualAgv {
 public:
  VirtualAgv(const Plant& plant, std::string manufacturer, std::string serial, int node, std::string map_id);

  const std::string& manufacturer() const { return manufacturer_; }
  const std::string& serial() const { return serial_; }
  int node() const { return node_; }
  bool paused() const { return paused_; }
  const std::string& order_id() const { return order_id_; }

  // An order message; returns whether it was accepted (a rejection shows in state's errors).
  bool receive_order(const nlohmann::json& message);
  void receive_instant_actions(const nlohmann::json& message);
  // Broken down (a FATAL error in state; it does not move) or repaired.
  void set_broken(bool broken);
  // Whether it has a released edge to drive and may drive it, and the node it leads to (-1: none).
  bool wants_to_move() const;
  int next_node() const;
  // Its safety field sees another vehicle on the next node: it waits (state's fieldViolation).
  void set_blocked(bool blocked);
  // One step: along the next released edge unless it cannot or is `delayed`. True if it moved.
  bool step(bool delayed);

  // The state as it is now (the header is the caller's).
  State state() const;
  // Whether the state changed since the last call.
  bool take_changed();

 private:
  void reject(const std::string& type, const std::string& why, const Order* order);
  void do_actions(const std::vector<Action>& actions);
  void add_waiting(const std::vector<Action>& actions);
  void set_status(const std::string& action_id, const std::string& status, const std::string& result = {});
  bool released_left() const;

  const Plant* plant_;
  std::string manufacturer_, serial_, map_id_;
  int node_;
  std::uint32_t last_seq_ = 0;
  std::string order_id_;
  std::uint32_t update_id_ = 0;
  std::deque<OrderNode> nodes_;  // still to reach (base, then horizon)
  std::deque<OrderEdge> edges_;
  std::vector<ActionState> actions_;
  std::vector<Error> errors_;
  bool paused_ = false, broken_ = false, blocked_ = false, changed_ = true;
};

}  // namespace agvroute::vda5050
