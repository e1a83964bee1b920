// `agvroute fleet-sim`: virtual AGVs speaking VDA 5050 2.x over MQTT (vda5050/fleet_sim.hpp),
// one MQTT connection (and last will) per AGV.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <csignal>
#include <fstream>
#include <memory>
#include <thread>

#include <fmt/format.h>
#include <unistd.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "util/errors.hpp"
#include "vda5050/fleet_sim.hpp"
#include "vda5050/mqtt_link.hpp"
#include "vda5050/topics.hpp"

namespace agvroute::cli {

namespace {

std::atomic<bool> stop_requested{false};
void request_stop(int) { stop_requested = true; }

struct FleetSimFlags {
  std::string plant_file, broker, map_id, trace_file;
  vda5050::FleetSimConfig config;
  double time_scale = 1;
  double heartbeat_s = 30;
  long steps = 0;
  double seconds = 0;
  FaultFlags faults;
};

void run_fleet_sim(FleetSimFlags flags) {
  const Plant plant = flags.plant_file.empty() ? Plant::default_plant() : Plant::load(flags.plant_file);
  vda5050::paho_uri(flags.broker);
  if (!vda5050::valid_level(flags.config.interface_name))
    fail_input("--interface", "cannot be an MQTT topic level (empty, or has /, + or #)");
  if (!vda5050::valid_level(flags.config.manufacturer))
    fail_input("--manufacturer", "cannot be an MQTT topic level (empty, or has /, + or #)");
  vda5050::FleetSimConfig config = flags.config;
  if (config.agvs > plant.num_nodes())
    fail_input("--agvs", fmt::format("{} AGVs do not fit on a plant of {} nodes", config.agvs, plant.num_nodes()));
  config.faults = fault_config(flags.faults, plant, config.agvs);
  // The floor's other faults belong to the master's side or to the plant, not to the vehicles.
  const char* why = "fleet-sim models delays and breakdowns only";
  if (config.faults.latency_steps > 0) fail_input("--latency-steps", why);
  if (!config.faults.manual_moves.empty()) fail_input("--manual-move", why);
  if (!flags.faults.blocked_file.empty()) fail_input("--blocked", why);
  if (config.faults.person_rate > 0) fail_input("--person-rate", why);
  config.map_id = !flags.map_id.empty() ? flags.map_id : plant.name().empty() ? "plant" : plant.name();
  config.heartbeat_steps = std::max(1, static_cast<int>(flags.heartbeat_s * config.speed_mps));
  const double step_ms = 1000.0 / config.speed_mps / flags.time_scale;

  std::ofstream trace;
  if (!flags.trace_file.empty()) {
    const std::filesystem::path folder = std::filesystem::absolute(flags.trace_file).parent_path();
    if (!std::filesystem::is_directory(folder)) fail_input("--trace", fmt::format("folder {} does not exist", folder.string()));
  }
  vda5050::FleetSim fleet(plant, config);
  auto write_trace = [&] {
    if (!trace.is_open()) return;
    nlohmann::json nodes = nlohmann::json::array();
    for (int i = 0; i < fleet.size(); ++i) nodes.push_back(plant.id_json(fleet.agv(i).node()));
    trace << nlohmann::json{{"t", fleet.time()}, {"nodes", nodes}}.dump() << '\n';
  };
  std::vector<vda5050::LastWill> wills;
  for (int i = 0; i < fleet.size(); ++i) wills.push_back(fleet.last_will(i));
  std::vector<vda5050::MqttOptions> options;
  for (int i = 0; i < fleet.size(); ++i)
    options.push_back({flags.broker, fmt::format("agvroute-sim-{}-{}", ::getpid(), vda5050::serial_of(i)), &wills[i], 5});
  std::vector<std::unique_ptr<vda5050::Link>> links = vda5050::connect_mqtt_all(options);
  std::vector<vda5050::Link*> raw;
  for (auto& link : links) raw.push_back(link.get());
  if (!flags.trace_file.empty()) {  // only once the broker is there: a refused run writes nothing
    trace.open(flags.trace_file, std::ios::trunc);
    if (!trace) fail_input("--trace", fmt::format("cannot write {}", flags.trace_file));
  }
  fleet.attach(raw);
  fleet.start();
  write_trace();
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed_ms = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  while (!stop_requested) {
    if (flags.seconds > 0 && elapsed_ms() >= flags.seconds * 1000) break;
    if (flags.steps > 0 && fleet.time() >= flags.steps) break;
    fleet.receive();
    if (elapsed_ms() >= (fleet.time() + 1) * step_ms) {
      fleet.step();
      write_trace();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  fleet.receive();
  fleet.stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the OFFLINE messages out
  const nlohmann::json summary = {{"steps", fleet.time()},
                                  {"agvs", fleet.size()},
                                  {"published", fleet.published()},
                                  {"delays", fleet.faults().delays.size()},
                                  {"breakdowns", fleet.faults().breakdowns.size()}};
  fmt::print("{}\n", summary.dump());
}

void add_fleet_sim_command(CLI::App& app) {
  auto flags = std::make_shared<FleetSimFlags>();
  CLI::App* cmd = app.add_subcommand("fleet-sim", "virtual AGVs that speak VDA 5050 2.x over MQTT (docs/vda5050.md)");
  cmd->add_option("--plant", flags->plant_file, "plant file (JSON); default: the built-in factory floor")
      ->check(CLI::ExistingFile);
  cmd->add_option("--broker", flags->broker, "MQTT broker, mqtt://HOST:PORT")->required();
  cmd->add_option("--agvs", flags->config.agvs, "number of AGVs")->capture_default_str()->check(whole_number(1, kMaxAgvs));
  cmd->add_option("--time-scale", flags->time_scale, "simulated seconds per wall-clock second")
      ->capture_default_str()->check(finite_number(0, 1000, true));
  cmd->add_option("--interface", flags->config.interface_name, "VDA 5050 interfaceName")->capture_default_str();
  cmd->add_option("--manufacturer", flags->config.manufacturer, "the AGVs' manufacturer")->capture_default_str();
  cmd->add_option("--seed", flags->config.seed, "seed for start nodes and faults (as simulate's)")
      ->capture_default_str()->check(seed_number());
  cmd->add_option("--heartbeat-s", flags->heartbeat_s, "publish state at least this often (simulated seconds)")
      ->capture_default_str()->check(finite_number(0, 3600, true));
  cmd->add_option("--map-id", flags->map_id, "mapId in positions (default: the plant's name)");
  cmd->add_option("--steps", flags->steps, "stop after this many steps (0: run until stopped)")
      ->capture_default_str()->check(whole_number(0, kMaxIterations));
  cmd->add_option("--seconds", flags->seconds, "stop after this many wall-clock seconds (0: run until stopped)")
      ->capture_default_str()->check(finite_number(0, 1e7));
  cmd->add_option("--trace", flags->trace_file, "write every AGV's node after every step here, one JSON object a line")
      ->check(output_file());
  add_fault_options(*cmd, flags->faults);
  cmd->callback([flags] { run_fleet_sim(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(76, add_fleet_sim_command);

}  // namespace agvroute::cli
