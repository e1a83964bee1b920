#include "vda5050/fleet_sim.hpp"

#include <fmt/format.h>

#include "control/simulator.hpp"
#include "vda5050/topics.hpp"

namespace agvroute::vda5050 {

std::string serial_of(int agv) { return fmt::format("agv{:03d}", agv); }

std::string connection_payload(const std::string& manufacturer, const std::string& serial, const std::string& state,
                               std::uint32_t header_id) {
  Connection c;
  c.header = {header_id, timestamp_now(), kVersion, manufacturer, serial};
  c.connection_state = state;
  return to_json(c).dump();
}

namespace {

std::vector<int> starts(const Plant& plant, const FleetSimConfig& config) {
  if (!config.start_nodes.empty()) return config.start_nodes;
  SimulationConfig sim;
  sim.agvs = config.agvs;
  sim.seed = config.seed;
  return choose_start_nodes(plant, sim);
}

}  // namespace

FleetSim::FleetSim(const Plant& plant, const FleetSimConfig& config)
    : plant_(plant), config_(config), faults_(config_.faults, plant, config.agvs, config.seed, 1.0 / config.speed_mps) {
  const std::vector<int> nodes = starts(plant, config);
  for (int i = 0; i < config.agvs; ++i)
    agvs_.emplace_back(plant, config.manufacturer, serial_of(i), nodes[i], config.map_id);
  seen_reconnections_.assign(config.agvs, 0);
  last_published_.assign(config.agvs, 0);
  state_ids_.assign(config.agvs, 0);
  connection_ids_.assign(config.agvs, 0);
}

LastWill FleetSim::last_will(int agv) const {
  return {topic_name({config_.interface_name, config_.manufacturer, serial_of(agv), TopicKind::connection}),
          connection_payload(config_.manufacturer, serial_of(agv), "CONNECTIONBROKEN", 0), 1, true};
}

void FleetSim::attach(std::vector<Link*> links) { links_ = std::move(links); }

void FleetSim::publish_state(int i) {
  State s = agvs_[i].state();
  s.header.header_id = state_ids_[i]++;
  s.header.timestamp = timestamp_now();
  links_[i]->publish(topic_name({config_.interface_name, config_.manufacturer, serial_of(i), TopicKind::state}),
                     to_json(s).dump(), 0, false);
  last_published_[i] = t_;
  ++published_;
}

void FleetSim::publish_connection(int i, const std::string& state) {
  links_[i]->publish(topic_name({config_.interface_name, config_.manufacturer, serial_of(i), TopicKind::connection}),
                     connection_payload(config_.manufacturer, serial_of(i), state, connection_ids_[i]++), 1, true);
  ++published_;
}

void FleetSim::start() {
  for (int i = 0; i < size(); ++i) {
    links_[i]->subscribe(topic_name({config_.interface_name, config_.manufacturer, serial_of(i), TopicKind::order}), 0);
    links_[i]->subscribe(
        topic_name({config_.interface_name, config_.manufacturer, serial_of(i), TopicKind::instant_actions}), 0);
    seen_reconnections_[i] = links_[i]->reconnections();
    publish_connection(i, "ONLINE");
    agvs_[i].take_changed();
    publish_state(i);
  }
}

void FleetSim::receive() {
  for (int i = 0; i < size(); ++i) {
    if (links_[i]->reconnections() != seen_reconnections_[i]) {
      seen_reconnections_[i] = links_[i]->reconnections();
      publish_connection(i, "ONLINE");
      publish_state(i);
    }
    for (const Message& m : links_[i]->take()) {
      const auto topic = parse_topic(m.topic);
      if (!topic) continue;
      const nlohmann::json j = nlohmann::json::parse(m.payload, nullptr, false);
      if (topic->kind == TopicKind::order) agvs_[i].receive_order(j);
      else if (topic->kind == TopicKind::instant_actions) agvs_[i].receive_instant_actions(j);
    }
    if (agvs_[i].take_changed()) publish_state(i);
  }
}

void FleetSim::step() {
  ++t_;
  faults_.draw(t_, log_);
  // Who drives: an AGV whose next node is free, or is left in this step by the AGV on it (it
  // follows); one that sees a vehicle still there waits. Moves are made in that order and the
  // states published in it, so the reports never show two AGVs on one node.
  std::vector<int> at(plant_.num_nodes(), -1), target(size(), -1), order;
  for (int i = 0; i < size(); ++i) {
    at[agvs_[i].node()] = i;
    agvs_[i].set_broken(faults_.broken(i, t_));
    if (!agvs_[i].wants_to_move()) continue;
    if (faults_.delayed(i)) {
      log_.delays.emplace_back(t_, i);
      continue;
    }
    target[i] = agvs_[i].next_node();
  }
  for (bool progress = true; progress;) {
    progress = false;
    for (int i = 0; i < size(); ++i) {
      if (target[i] < 0 || at[target[i]] >= 0) continue;
      at[agvs_[i].node()] = -1;
      at[target[i]] = i;
      agvs_[i].step(false);
      target[i] = -1;
      order.push_back(i);
      progress = true;
    }
  }
  for (int i = 0; i < size(); ++i) agvs_[i].set_blocked(target[i] >= 0);
  for (int i : order) {
    agvs_[i].take_changed();
    publish_state(i);
  }
  for (int i = 0; i < size(); ++i)
    if (agvs_[i].take_changed() || t_ - last_published_[i] >= config_.heartbeat_steps) publish_state(i);
}

void FleetSim::stop() {
  for (int i = 0; i < size(); ++i) publish_connection(i, "OFFLINE");
}

}  // namespace agvroute::vda5050
