#include "commands.hpp"

namespace agvroute::cli {

void add_solver_options(CLI::App& command, SolverOptions& o) {
  command.add_option("--time-limit", o.time_limit_s, "exact: time limit per period (s)")->capture_default_str()
      ->check(CLI::PositiveNumber);
  command.add_option("--reads", o.reads, "annealers: reads (num_reads) per problem")->capture_default_str()
      ->check(CLI::PositiveNumber);
  command.add_option("--threads", o.threads, "annealers: threads; results do not depend on it")->capture_default_str()
      ->check(CLI::PositiveNumber);
  command.add_option("--reversal-distance", o.reversal_distance, "reverse annealing: r, s goes 1 -> 1-r -> 1")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  command.add_option("--pause-us", o.pause_us, "reverse annealing: pause at s = 1-r (microseconds)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  command.add_option("--sweeps-per-us", o.sweeps_per_us, "sqa: Monte-Carlo sweeps per schedule microsecond (0 = default)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  command.add_option("--temperature-mk", o.temperature_mk, "sqa: physical temperature (mK)")->capture_default_str()
      ->check(CLI::PositiveNumber);
  command.add_option("--trotter", o.trotter_slices, "sqa: Trotter slices P (0 = default)")->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command.add_option("--sweeps", o.sweeps, "sa, sa-onehot: sweeps per read (0 = default)")->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command.add_option("--anneal-schedule", o.anneal_schedule,
                     "annealers: schedule as JSON [[t_us, s], ...] (default: [[0,0],[20,1]] forward, the paper's reverse)");
  command.add_option("--submission", o.submission,
                     "annealers: whole (the whole problem, as the paper), components (one problem per conflict "
                     "component) or components-relative (and costs relative to each AGV's cheapest route); "
                     "default: components for sqa-reverse, whole for the others")
      ->check(CLI::IsMember({"whole", "components", "components-relative"}));
  command.add_flag("--postprocess", o.postprocess,
                   "annealers: post-process every read with a one-hot descent (classical, not part of the emulation)");
  command.add_flag("!--no-reinitialize-state", o.reinitialize_state,
                   "reverse annealers: each read starts from the previous read's final state");
}

}  // namespace agvroute::cli
