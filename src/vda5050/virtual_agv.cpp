#include "vda5050/virtual_agv.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "vda5050/validator.hpp"

namespace agvroute::vda5050 {

namespace {
constexpr std::size_t kMaxActionStates = 64;  // older finished ones are dropped
}

VirtualAgv::VirtualAgv(const Plant& plant, std::string manufacturer, std::string serial, int node, std::string map_id)
    : plant_(&plant), manufacturer_(std::move(manufacturer)), serial_(std::move(serial)), map_id_(std::move(map_id)),
      node_(node) {}

bool VirtualAgv::take_changed() { return std::exchange(changed_, false); }

void VirtualAgv::reject(const std::string& type, const std::string& why, const Order* order) {
  Error e{type, "WARNING", why, {}};
  if (order) {
    e.references.push_back({"orderId", order->order_id});
    e.references.push_back({"orderUpdateId", std::to_string(order->order_update_id)});
  }
  errors_.erase(std::remove_if(errors_.begin(), errors_.end(), [](const Error& x) { return x.level != "FATAL"; }),
                errors_.end());
  errors_.push_back(std::move(e));
  changed_ = true;
}

void VirtualAgv::set_status(const std::string& id, const std::string& status, const std::string& result) {
  for (ActionState& a : actions_)
    if (a.action_id == id) {
      a.status = status;
      a.result_description = result;
      changed_ = true;
      return;
    }
}

void VirtualAgv::add_waiting(const std::vector<Action>& actions) {
  for (const Action& a : actions) actions_.push_back({a.action_id, a.action_type, "WAITING", {}});
  while (actions_.size() > kMaxActionStates) {
    auto done = std::find_if(actions_.begin(), actions_.end(),
                             [](const ActionState& s) { return s.status == "FINISHED" || s.status == "FAILED"; });
    if (done == actions_.end()) break;
    actions_.erase(done);
  }
}

void VirtualAgv::do_actions(const std::vector<Action>& actions) {
  for (const Action& a : actions) {
    if (a.action_type == "pick" || a.action_type == "drop") set_status(a.action_id, "FINISHED");
    else set_status(a.action_id, "FAILED", "unsupported actionType " + a.action_type);
  }
}

bool VirtualAgv::released_left() const {
  return std::any_of(nodes_.begin(), nodes_.end(), [](const OrderNode& n) { return n.released; });
}

bool VirtualAgv::receive_order(const nlohmann::json& message) {
  if (const auto problems = validate_order(message); !problems.empty()) {
    reject("validationError", problems.front(), nullptr);
    return false;
  }
  const Order order = order_from_json(message);
  for (const OrderNode& n : order.nodes)
    if (plant_->find_text(n.node_id) < 0) {
      reject("noRouteError", "unknown node " + n.node_id, &order);
      return false;
    }
  for (const OrderEdge& e : order.edges)
    if (plant_->arc_between(plant_->find_text(e.start_node_id), plant_->find_text(e.end_node_id)) < 0) {
      reject("noRouteError", "no road for edge " + e.edge_id, &order);
      return false;
    }
  if (order.order_id != order_id_) {
    if (released_left()) {
      reject("orderUpdateError", fmt::format("order {} is still under way", order_id_), &order);
      return false;
    }
    if (plant_->find_text(order.nodes.front().node_id) != node_) {
      reject("noRouteError", fmt::format("the first node {} is not where the AGV is", order.nodes.front().node_id), &order);
      return false;
    }
    order_id_ = order.order_id;
    update_id_ = order.order_update_id;
    actions_.clear();
    errors_.erase(std::remove_if(errors_.begin(), errors_.end(), [](const Error& x) { return x.level != "FATAL"; }),
                  errors_.end());
    nodes_.assign(order.nodes.begin() + 1, order.nodes.end());
    edges_.assign(order.edges.begin(), order.edges.end());
    last_seq_ = order.nodes.front().sequence_id;
    for (const OrderNode& n : order.nodes) add_waiting(n.actions);
    for (const OrderEdge& e : order.edges) add_waiting(e.actions);
    do_actions(order.nodes.front().actions);
    changed_ = true;
    return true;
  }
  if (order.order_update_id < update_id_) {
    reject("orderUpdateError", fmt::format("orderUpdateId {} is older than {}", order.order_update_id, update_id_), &order);
    return false;
  }
  if (order.order_update_id == update_id_) return true;  // a repeat: nothing to do
  // The stitching node: the last released node still ahead, else the node it stands on.
  std::string end_id = plant_->id_text(node_);
  std::uint32_t end_seq = last_seq_;
  std::size_t keep = 0;  // released nodes ahead
  for (std::size_t i = 0; i < nodes_.size() && nodes_[i].released; ++i) {
    end_id = nodes_[i].node_id;
    end_seq = nodes_[i].sequence_id;
    keep = i + 1;
  }
  const OrderNode& first = order.nodes.front();
  if (first.node_id != end_id || first.sequence_id != end_seq) {
    reject("orderUpdateError",
           fmt::format("the update starts on {} ({}), the base ends on {} ({})", first.node_id, first.sequence_id, end_id,
                       end_seq),
           &order);
    return false;
  }
  update_id_ = order.order_update_id;
  nodes_.resize(keep);
  edges_.resize(keep);
  nodes_.insert(nodes_.end(), order.nodes.begin() + 1, order.nodes.end());
  edges_.insert(edges_.end(), order.edges.begin(), order.edges.end());
  for (std::size_t i = 1; i < order.nodes.size(); ++i) add_waiting(order.nodes[i].actions);
  for (const OrderEdge& e : order.edges) add_waiting(e.actions);
  changed_ = true;
  return true;
}

void VirtualAgv::receive_instant_actions(const nlohmann::json& message) {
  if (const auto problems = validate_instant_actions(message); !problems.empty()) {
    reject("validationError", problems.front(), nullptr);
    return;
  }
  for (const Action& a : instant_actions_from_json(message).actions) {
    actions_.push_back({a.action_id, a.action_type, "RUNNING", {}});
    if (a.action_type == "cancelOrder") {
      for (const OrderNode& n : nodes_)
        for (const Action& na : n.actions) set_status(na.action_id, "FAILED", "order cancelled");
      nodes_.clear();
      edges_.clear();
      set_status(a.action_id, "FINISHED");
    } else if (a.action_type == "startPause" || a.action_type == "stopPause") {
      paused_ = a.action_type == "startPause";
      set_status(a.action_id, "FINISHED");
    } else {
      do_actions({a});
    }
    changed_ = true;
  }
}

void VirtualAgv::set_broken(bool broken) {
  if (broken == broken_) return;
  broken_ = broken;
  changed_ = true;
  errors_.erase(std::remove_if(errors_.begin(), errors_.end(), [](const Error& x) { return x.level == "FATAL"; }),
                errors_.end());
  if (broken) errors_.push_back({"breakdown", "FATAL", "the vehicle has broken down", {}});
}

bool VirtualAgv::wants_to_move() const {
  return !paused_ && !broken_ && !nodes_.empty() && nodes_.front().released && !edges_.empty() &&
         edges_.front().released && plant_->find_text(edges_.front().start_node_id) == node_;
}

int VirtualAgv::next_node() const { return wants_to_move() ? plant_->find_text(nodes_.front().node_id) : -1; }

void VirtualAgv::set_blocked(bool blocked) {
  if (blocked != blocked_) changed_ = true;
  blocked_ = blocked;
}

bool VirtualAgv::step(bool delayed) {
  if (!wants_to_move() || delayed) return false;
  const OrderNode next = nodes_.front();
  nodes_.pop_front();
  edges_.pop_front();
  node_ = plant_->find_text(next.node_id);
  last_seq_ = next.sequence_id;
  do_actions(next.actions);
  changed_ = true;
  return true;
}

State VirtualAgv::state() const {
  State s;
  s.header.manufacturer = manufacturer_;
  s.header.serial_number = serial_;
  s.order_id = order_id_;
  s.order_update_id = update_id_;
  s.last_node_id = plant_->id_text(node_);
  s.last_node_sequence_id = last_seq_;
  for (const OrderNode& n : nodes_) s.node_states.push_back({n.node_id, n.sequence_id, n.released});
  for (const OrderEdge& e : edges_) s.edge_states.push_back({e.edge_id, e.sequence_id, e.released});
  s.position = AgvPosition{plant_->node(node_).x, plant_->node(node_).y, 0, map_id_, true};
  s.driving = wants_to_move();
  s.paused = paused_;
  s.action_states = actions_;
  s.errors = errors_;
  s.field_violation = blocked_;
  return s;
}

}  // namespace agvroute::vda5050
