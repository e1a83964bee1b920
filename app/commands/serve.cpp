// `agvroute serve`: agvroute as a VDA 5050 master control over MQTT (vda5050/master_control.hpp).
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
#include "util/statistics.hpp"
#include "vda5050/master_control.hpp"
#include "vda5050/mqtt_link.hpp"
#include "vda5050/topics.hpp"

namespace agvroute::cli {

namespace {

std::atomic<bool> stop_requested{false};
std::atomic<int> pause_requested{0};  // 1: pause the fleet, 2: resume it
void request_stop(int) { stop_requested = true; }
void request_pause(int signal) { pause_requested = signal == SIGUSR1 ? 1 : 2; }

struct ServeFlags {
  std::string plant_file, broker, interface_name = "uagv", manufacturer, solver = "greedy", tasks_file, task_topic,
      log_file, map_id;
  vda5050::MasterConfig config;
  long period_ms = 6000;
  long periods = 0;
  double seconds = 0;
};

// One JSON line per message in and out ("in", "out"; "ignored" marks what the master dropped).
class MessageLog {
 public:
  explicit MessageLog(const std::string& path) {
    if (path.empty()) return;
    out_.open(path, std::ios::trunc);
    if (!out_) fail_input("--log", fmt::format("cannot write {}", path));
  }
  void write(long ms, const char* dir, const vda5050::Message& m, bool ignored = false) {
    if (!out_.is_open()) return;
    nlohmann::json line = {{"ms", ms}, {"dir", dir}, {"topic", m.topic}, {"payload", m.payload}};
    if (ignored) line["ignored"] = true;
    out_ << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  }
  void flush() {
    if (out_.is_open()) out_.flush();
  }

 private:
  std::ofstream out_;
};

void run_serve(ServeFlags flags) {
  const Plant plant = flags.plant_file.empty() ? Plant::default_plant() : Plant::load(flags.plant_file);
  vda5050::paho_uri(flags.broker);
  for (const auto& [flag, level] : {std::pair{"--interface", flags.interface_name}, {"--manufacturer", flags.manufacturer}})
    if (!(std::string(flag) == "--manufacturer" && level.empty()) && !vda5050::valid_level(level))
      fail_input(flag, fmt::format("\"{}\" cannot be an MQTT topic level (empty, or has /, + or #)", level));
  if (!flags.task_topic.empty() && flags.task_topic.find_first_of("+#") != std::string::npos)
    fail_input("--task-topic", "must be a topic name, not a filter with + or #");
  vda5050::MasterConfig config = flags.config;
  config.interface_name = flags.interface_name;
  config.manufacturer = flags.manufacturer;
  config.solver = flags.solver;
  config.map_id = !flags.map_id.empty() ? flags.map_id : plant.name().empty() ? "plant" : plant.name();
  config.task_topic = flags.task_topic;
  if (!flags.tasks_file.empty()) config.tasks = load_tasks(flags.tasks_file, plant);
  make_controller(flags.solver, config.solver_options);  // an unknown solver fails here, before any connection
  if (!flags.log_file.empty()) {
    const std::filesystem::path folder = std::filesystem::absolute(flags.log_file).parent_path();
    if (!std::filesystem::is_directory(folder)) fail_input("--log", fmt::format("folder {} does not exist", folder.string()));
  }
  auto link = vda5050::connect_mqtt({flags.broker, fmt::format("agvroute-serve-{}", ::getpid()), nullptr, 5});
  MessageLog log(flags.log_file);  // only once the broker is there: a refused run writes nothing
  vda5050::MasterControl master(plant, config, *link);
  const auto t0 = std::chrono::steady_clock::now();
  auto now_ms = [&] {
    return static_cast<long>(
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count());
  };
  master.on_send = [&](const vda5050::Message& m) { log.write(now_ms(), "out", m); };
  master.on_warning = [](const std::string& w) { fmt::print(stderr, "agvroute: warning: {}\n", w); };
  master.start();
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::signal(SIGUSR1, request_pause);
  std::signal(SIGUSR2, request_pause);
  long next_period = flags.period_ms;
  while (!stop_requested) {
    const long now = now_ms();
    if (flags.seconds > 0 && now >= flags.seconds * 1000) break;
    for (const vda5050::Message& m : link->take()) {
      const bool used = master.receive(m, now);
      log.write(now, "in", m, !used);
    }
    if (const int p = pause_requested.exchange(0); p != 0) master.pause_fleet(p == 1);
    master.release(now);
    if (now >= next_period) {
      master.period(now);
      next_period += flags.period_ms;
      if (next_period < now) next_period = now + flags.period_ms;  // a slow period: do not catch up in a burst
      if (flags.periods > 0 && master.stats().periods >= flags.periods) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  log.flush();
  const vda5050::MasterStats& s = master.stats();
  const double secs = std::max(1e-9, now_ms() / 1000.0);
  nlohmann::json summary = {{"periods", s.periods},
                            {"agvs", master.size()},
                            {"completed_tasks", s.completed_tasks},
                            {"assigned_tasks", s.assigned_tasks},
                            {"messages_in", s.messages_in},
                            {"messages_out", s.messages_out},
                            {"messages_per_s", (s.messages_in + s.messages_out) / secs},
                            {"ignored", s.ignored},
                            {"send_failures", s.send_failures},
                            {"orders", s.orders},
                            {"order_updates", s.order_updates},
                            {"instant_actions", s.instant_actions},
                            {"resyncs", s.resyncs},
                            {"rejections", s.rejections},
                            {"cancels", s.cancels},
                            {"waiting_periods", s.waiting_periods},
                            {"plan_ms", {{"p50", s.plan_ms.empty() ? 0.0 : percentile(s.plan_ms, 0.5)},
                                         {"p99", s.plan_ms.empty() ? 0.0 : percentile(s.plan_ms, 0.99)}}}};
  fmt::print("{}\n", summary.dump());
}

void add_serve_command(CLI::App& app) {
  auto flags = std::make_shared<ServeFlags>();
  CLI::App* cmd = app.add_subcommand("serve", "run as a VDA 5050 2.x master control over MQTT (docs/vda5050.md)");
  cmd->add_option("--plant", flags->plant_file, "plant file (JSON); default: the built-in factory floor")
      ->check(CLI::ExistingFile);
  cmd->add_option("--broker", flags->broker, "MQTT broker, mqtt://HOST:PORT")->required();
  cmd->add_option("--interface", flags->interface_name, "VDA 5050 interfaceName (first topic level)")->capture_default_str();
  cmd->add_option("--manufacturer", flags->manufacturer, "drive only this manufacturer's AGVs (default: any)");
  cmd->add_option("--solver", flags->solver, "solver: " + solver_list() + ", pibt")->capture_default_str();
  auto* tasks = cmd->add_option("--tasks", flags->tasks_file, "task file (JSON); default: drawn from the seed")
                    ->check(CLI::ExistingFile);
  cmd->add_option("--task-topic", flags->task_topic, "take tasks from this MQTT topic ({\"pickup\", \"dropoff\"})")
      ->excludes(tasks);
  cmd->add_option("--period-ms", flags->period_ms, "planning period (ms)")->capture_default_str()->check(whole_number(1, 3'600'000));
  cmd->add_option("--horizon", flags->config.candidates.horizon, "steps planned per period")
      ->capture_default_str()->check(whole_number(1, kMaxHorizon));
  cmd->add_option("--candidates", flags->config.candidates.candidates, "candidate routes per AGV")
      ->capture_default_str()->check(whole_number(1, kMaxCandidates));
  cmd->add_option("--seed", flags->config.seed, "seed for tasks and stochastic solvers")->capture_default_str()->check(seed_number());
  cmd->add_option("--stale-ms", flags->config.stale_ms, "a state older than this makes the AGV a fault (ms)")
      ->capture_default_str()->check(whole_number(1, 86'400'000));
  cmd->add_option("--resync-ms", flags->config.resync_ms, "an order not taken up after this long is given anew (ms)")
      ->capture_default_str()->check(whole_number(1, 86'400'000));
  cmd->add_option("--max-payload", flags->config.max_payload, "larger incoming messages are ignored (bytes)")
      ->capture_default_str()->check(whole_number(1, 64 * 1024 * 1024));
  cmd->add_option("--map-id", flags->map_id, "mapId in node positions (default: the plant's name)");
  cmd->add_option("--log", flags->log_file, "write every message in and out here, one JSON object a line")
      ->check(output_file());
  cmd->add_option("--periods", flags->periods, "stop after this many periods (0: run until stopped)")
      ->capture_default_str()->check(whole_number(0, kMaxIterations));
  cmd->add_option("--seconds", flags->seconds, "stop after this many seconds (0: run until stopped)")
      ->capture_default_str()->check(finite_number(0, 1e7));
  add_solver_options(*cmd, flags->config.solver_options);
  cmd->callback([cmd, flags] {
    check_solver_flags(*cmd, flags->solver);
    run_serve(*flags);
  });
}

}  // namespace

AGVROUTE_COMMAND(75, add_serve_command);

}  // namespace agvroute::cli
