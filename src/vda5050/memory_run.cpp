#include "vda5050/memory_run.hpp"

#include "control/checker.hpp"
#include "vda5050/topics.hpp"
#include "vda5050/validator.hpp"

namespace agvroute::vda5050 {

MemoryRunResult run_in_memory(const Plant& plant, const MasterConfig& master_config, const FleetSimConfig& fleet_config,
                              int periods, int drop_agv, int drop_step) {
  MemoryHub hub;
  FleetSim fleet(plant, fleet_config);
  std::vector<std::unique_ptr<Link>> agv_links;
  std::vector<Link*> raw;
  for (int i = 0; i < fleet.size(); ++i) {
    const LastWill will = fleet.last_will(i);
    agv_links.push_back(hub.connect(&will));
    raw.push_back(agv_links.back().get());
  }
  fleet.attach(raw);
  std::unique_ptr<Link> master_link = hub.connect();
  MasterControl master(plant, master_config, *master_link);
  master.start();
  fleet.start();
  const double ms_per_step = 1000.0 / fleet_config.speed_mps;
  long now = 0;
  auto settle = [&] {
    for (int round = 0; round < 1000; ++round) {
      int moved = hub.deliver();
      for (const Message& m : master_link->take()) master.receive(m, now);
      master.release(now);
      fleet.receive();
      moved += hub.deliver();
      if (moved == 0) break;
    }
    for (const Message& m : master_link->take()) master.receive(m, now);
  };
  MemoryRunResult result;
  auto record = [&] {
    std::vector<int> at;
    for (int i = 0; i < fleet.size(); ++i) at.push_back(fleet.agv(i).node());
    if (!result.positions.empty()) result.collisions += count_step_violations(plant, result.positions.back(), at);
    result.positions.push_back(std::move(at));
  };
  settle();
  record();
  const int horizon = master_config.candidates.horizon;
  for (int p = 0; p < periods; ++p) {
    master.period(now);
    settle();
    for (int s = 0; s < horizon; ++s) {
      fleet.step();
      now = static_cast<long>(fleet.time() * ms_per_step);
      if (fleet.time() == drop_step && drop_agv >= 0) hub.drop(drop_agv);
      settle();
      record();
    }
  }
  for (const Message& m : hub.published()) {
    ++result.messages;
    const auto topic = parse_topic(m.topic);
    const nlohmann::json j = nlohmann::json::parse(m.payload, nullptr, false);
    if (!topic || j.is_discarded() || !validate(topic->kind, j).empty()) ++result.invalid_messages;
  }
  result.master = master.stats();
  result.faults = fleet.faults();
  return result;
}

}  // namespace agvroute::vda5050
