#pragma once
// A fleet of virtual AGVs (vda5050/virtual_agv.hpp) on one plant, each on its own Link (so
// each has its own MQTT connection and last will). Time goes in steps of one 1 m arc at the
// AGVs' speed; in each step the fault model (control/faults.hpp) draws delays and breakdowns,
// and each AGV that may drives one arc. An AGV publishes its state when it changes and at
// least every `heartbeat_steps` steps, and `connection` ONLINE when it (re)connects; its last
// will is CONNECTIONBROKEN.
#include <cstdint>
#include <string>
#include <vector>

#include "control/faults.hpp"
#include "plant/plant.hpp"
#include "vda5050/link.hpp"
#include "vda5050/virtual_agv.hpp"

namespace agvroute::vda5050 {

struct FleetSimConfig {
  std::string interface_name = "uagv";
  std::string manufacturer = "agvroute-sim";
  std::string map_id = "plant";
  int agvs = 20;
  std::uint64_t seed = 1;
  std::vector<int> start_nodes;  // node indices, one per AGV; empty: drawn from the seed as `simulate` does
  FaultConfig faults;
  double speed_mps = 0.5;
  int heartbeat_steps = 15;  // 30 s at 0.5 m/s
};

// "agv007": the serial number of AGV i.
std::string serial_of(int agv);
// The connection message of an AGV (header id given).
std::string connection_payload(const std::string& manufacturer, const std::string& serial, const std::string& state,
                               std::uint32_t header_id);

class FleetSim {
 public:
  // `links[i]` carries AGV i (the caller connects it with last_will(i) as its will).
  FleetSim(const Plant& plant, const FleetSimConfig& config);
  LastWill last_will(int agv) const;
  void attach(std::vector<Link*> links);
  int size() const { return static_cast<int>(agvs_.size()); }
  int time() const { return t_; }
  const VirtualAgv& agv(int i) const { return agvs_[i]; }

  // Subscribes every AGV to its order and instantActions topics, publishes connection ONLINE
  // and its first state.
  void start();
  // Hands every AGV what has arrived on its link; republishes after a reconnection.
  void receive();
  // One step of time.
  void step();
  // connection OFFLINE for every AGV (a clean shutdown).
  void stop();
  const FaultLog& faults() const { return log_; }
  long published() const { return published_; }

 private:
  void publish_state(int agv);
  void publish_connection(int agv, const std::string& state);

  const Plant& plant_;
  FleetSimConfig config_;
  FaultModel faults_;
  FaultLog log_;
  std::vector<VirtualAgv> agvs_;
  std::vector<Link*> links_;
  std::vector<int> seen_reconnections_, last_published_;
  std::vector<std::uint32_t> state_ids_, connection_ids_;
  int t_ = 0;
  long published_ = 0;
};

}  // namespace agvroute::vda5050
