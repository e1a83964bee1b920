#pragma once
// The orders one AGV gets from the master control (VDA 5050 2.0, section 6.6). The first order
// starts on the node the AGV stands on; after it, each update (same orderId, orderUpdateId + 1)
// starts on the last node of the base released so far, with that node's sequenceId (the
// stitching node), adds newly released nodes and edges to the base and replaces the horizon.
// Nodes carry even sequenceIds and the edges between them the odd ones in between, counting on
// from the stitching node, so every released node keeps its sequenceId for good.
#include <cstdint>
#include <string>
#include <vector>

#include "plant/plant.hpp"
#include "vda5050/messages.hpp"

namespace agvroute::vda5050 {

// A node of the plant (index) with the actions to take there.
struct RouteNode {
  int node = 0;
  std::vector<Action> actions;
};

// The nodeId of a plant node (its id as text) and the edgeId of the arc between two.
std::string node_id(const Plant& plant, int node);
std::string edge_id(const Plant& plant, int from, int to);

class OrderBuilder {
 public:
  OrderBuilder(const Plant& plant, std::string map_id) : plant_(&plant), map_id_(std::move(map_id)) {}

  // Whether an order is under way (start() was called and not reset()).
  bool active() const { return active_; }
  const std::string& order_id() const { return order_id_; }
  std::uint32_t order_update_id() const { return update_id_; }
  // The last released node and its sequenceId.
  int base_end() const { return base_end_; }
  std::uint32_t base_end_sequence() const { return base_end_seq_; }

  // A new order from `node` (released, with `first_actions`): `base` released after it, then
  // `horizon` unreleased. Consecutive nodes must be joined by an arc.
  Order start(const std::string& order_id, int node, const std::vector<Action>& first_actions,
              const std::vector<RouteNode>& base, const std::vector<int>& horizon);
  // The next update: from the base end, `base` released, then `horizon`. Requires active().
  Order update(const std::vector<RouteNode>& base, const std::vector<int>& horizon);
  // The sequenceIds that update() / start() gave to `base`, in order.
  const std::vector<std::uint32_t>& last_base_sequences() const { return last_base_seqs_; }
  // Forget the order (it was cancelled, rejected or lost): the next one is a new order.
  void reset() { active_ = false; }

 private:
  Order build(int first, std::uint32_t first_seq, const std::vector<Action>& first_actions,
              const std::vector<RouteNode>& base, const std::vector<int>& horizon);

  const Plant* plant_;
  std::string map_id_;
  bool active_ = false;
  std::string order_id_;
  std::uint32_t update_id_ = 0;
  int base_end_ = -1;
  std::uint32_t base_end_seq_ = 0;
  std::vector<std::uint32_t> last_base_seqs_;
};

}  // namespace agvroute::vda5050
