// The fault-model flags of `simulate` and `bench faults` (control/faults.hpp).
#include <fmt/format.h>

#include "commands.hpp"
#include "control/faults.hpp"

namespace agvroute::cli {

void add_fault_options(CLI::App& command, FaultFlags& flags) {
  command.add_option("--delay-prob", flags.config.delay_prob,
                     "faults: probability that an AGV fails to advance in a step (0..1)")
      ->capture_default_str();
  command.add_option("--breakdown-rate", flags.config.breakdown_rate,
                     "faults: breakdowns per AGV-hour of simulated time")
      ->capture_default_str();
  command.add_option("--breakdown-steps", flags.breakdown_steps,
                     "faults: MIN,MAX steps a breakdown lasts (drawn uniformly)")
      ->delimiter(',')->expected(2)->default_str(fmt::format("{},{}", flags.config.breakdown_min_steps,
                                                             flags.config.breakdown_max_steps));
  command.add_option("--break-down", flags.breakdowns,
                     "faults: T,AGV,STEPS: AGV breaks down in step T for STEPS steps (repeatable)");
  command.add_option("--blocked", flags.blocked_file,
                     "faults: JSON file of nodes and road segments blocked for windows of steps (docs/faults.md)");
  command.add_option("--person-rate", flags.config.person_rate,
                     "faults: random \"person in the aisle\" events per hour: a random node blocked for a while")
      ->capture_default_str();
  command.add_option("--person-steps", flags.person_steps, "faults: MIN,MAX steps a person blocks a node")
      ->delimiter(',')->expected(2)->default_str(fmt::format("{},{}", flags.config.person_min_steps,
                                                             flags.config.person_max_steps));
  command.add_option("--latency-steps", flags.config.latency_steps,
                     "faults: plans are made from the fleet as it was this many steps earlier")
      ->capture_default_str();
  command.add_option("--manual-move", flags.manual_moves,
                     "faults: T,AGV,NODE: after step T an operator puts AGV down on NODE (repeatable)");
  command.add_option("--release-after", flags.config.release_after_steps,
                     "faults: a broken-down AGV hands back a task it has not picked up after this many steps (0: never)")
      ->capture_default_str();
}

FaultConfig fault_config(const FaultFlags& flags, const Plant& plant, int agvs) {
  FaultConfig config = flags.config;
  if (!flags.breakdown_steps.empty()) {
    config.breakdown_min_steps = flags.breakdown_steps[0];
    config.breakdown_max_steps = flags.breakdown_steps[1];
  }
  if (!flags.person_steps.empty()) {
    config.person_min_steps = flags.person_steps[0];
    config.person_max_steps = flags.person_steps[1];
  }
  if (!flags.blocked_file.empty()) config.blocked = load_blocked_windows(flags.blocked_file, plant);
  for (const std::string& text : flags.breakdowns) config.scheduled_breakdowns.push_back(parse_breakdown(text));
  for (const std::string& text : flags.manual_moves) config.manual_moves.push_back(parse_manual_move(text, plant));
  check_faults(config, plant, agvs);
  return config;
}

}  // namespace agvroute::cli
