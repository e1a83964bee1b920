#include "vda5050/order_builder.hpp"

namespace agvroute::vda5050 {

std::string node_id(const Plant& plant, int node) { return plant.id_text(node); }

std::string edge_id(const Plant& plant, int from, int to) { return plant.id_text(from) + "->" + plant.id_text(to); }

Order OrderBuilder::build(int first, std::uint32_t first_seq, const std::vector<Action>& first_actions,
                          const std::vector<RouteNode>& base, const std::vector<int>& horizon) {
  Order order;
  order.order_id = order_id_;
  order.order_update_id = update_id_;
  auto add_node = [&](int node, std::uint32_t seq, bool released, const std::vector<Action>& actions) {
    OrderNode n;
    n.node_id = node_id(*plant_, node);
    n.sequence_id = seq;
    n.released = released;
    n.position = NodePosition{plant_->node(node).x, plant_->node(node).y, map_id_};
    n.actions = actions;
    order.nodes.push_back(std::move(n));
  };
  auto add_edge = [&](int from, int to, std::uint32_t seq, bool released) {
    OrderEdge e;
    e.edge_id = edge_id(*plant_, from, to);
    e.sequence_id = seq;
    e.released = released;
    e.start_node_id = node_id(*plant_, from);
    e.end_node_id = node_id(*plant_, to);
    e.length = 1.0;
    order.edges.push_back(std::move(e));
  };
  add_node(first, first_seq, true, first_actions);
  int prev = first;
  std::uint32_t seq = first_seq;
  last_base_seqs_.clear();
  for (const RouteNode& r : base) {
    add_edge(prev, r.node, seq + 1, true);
    seq += 2;
    add_node(r.node, seq, true, r.actions);
    last_base_seqs_.push_back(seq);
    prev = r.node;
  }
  base_end_ = prev;
  base_end_seq_ = seq;
  for (int node : horizon) {
    add_edge(prev, node, seq + 1, false);
    seq += 2;
    add_node(node, seq, false, {});
    prev = node;
  }
  return order;
}

Order OrderBuilder::start(const std::string& order_id, int node, const std::vector<Action>& first_actions,
                          const std::vector<RouteNode>& base, const std::vector<int>& horizon) {
  active_ = true;
  order_id_ = order_id;
  update_id_ = 0;
  return build(node, 0, first_actions, base, horizon);
}

Order OrderBuilder::update(const std::vector<RouteNode>& base, const std::vector<int>& horizon) {
  ++update_id_;
  return build(base_end_, base_end_seq_, {}, base, horizon);
}

}  // namespace agvroute::vda5050
