// agvroute export: one period's problem in the formats of D-Wave Ocean, qbsolv and MILP solvers.
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "io/dwave_params.hpp"
#include "io/milp_formats.hpp"
#include "io/qubo_formats.hpp"
#include "routing/qubo.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute::cli {

namespace {

struct ExportFlags {
  std::string instance, format, out;
  DWaveParamsOptions dwave;
};

std::string export_text(const RoutingProblem& problem, const ExportFlags& flags) {
  const std::string& format = flags.format;
  if (format == "lp") return to_lp(problem);
  if (format == "mps") return write_mps(milp_model(problem));
  if (format == "dwave-params") return dwave_params(problem, flags.dwave).dump() + "\n";
  const Qubo qubo = build_qubo(problem, penalty_scheme(flags.dwave.penalties));
  if (format == "coo") return write_coo(qubo);
  if (format == "qbsolv") return write_qbsolv(qubo);
  if (format == "bqm-json") return bqm_json({variable_labels(problem), qubo}).dump() + "\n";
  if (format == "ising-json") return ising_json({variable_labels(problem), to_ising(qubo)}).dump() + "\n";
  fail_input("--format", "unknown format \"" + format + "\"");
}

void add_export_command(CLI::App& app) {
  auto flags = std::make_shared<ExportFlags>();
  CLI::App* cmd = app.add_subcommand(
      "export", "write a period's problem (an instance file) for D-Wave Ocean, qbsolv or a MILP solver");
  cmd->add_option("instance", flags->instance, "instance file (agvroute-problem/1, e.g. from --dump-problems)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--format", flags->format,
                  "coo | bqm-json | qbsolv | ising-json (the QUBO), lp | mps (the MILP), dwave-params (QPU call)")
      ->required()
      ->check(CLI::IsMember({"coo", "bqm-json", "qbsolv", "ising-json", "lp", "mps", "dwave-params"}));
  cmd->add_option("--out", flags->out, "output file; default: standard output")
      ->check(output_file());
  cmd->add_option("--mode", flags->dwave.mode, "dwave-params: reverse (from the greedy plan) or forward")
      ->capture_default_str()->check(CLI::IsMember({"reverse", "forward"}));
  cmd->add_option("--reversal-distance", flags->dwave.reversal_distance,
                  "dwave-params: r, strictly between 0 and 1; reverse to s = 1 - r")
      ->capture_default_str()->check(finite_number(0, 1));
  cmd->add_option("--pause-us", flags->dwave.pause_us, "dwave-params: pause at s = 1 - r (us; 0 = no pause)")
      ->capture_default_str()->check(finite_number(0, kMaxDWaveAnnealUs));
  cmd->add_option("--anneal-us", flags->dwave.total_us,
                  fmt::format("dwave-params: whole anneal (us, > 0 and at most {:g}); default 13.3 reverse, 20 forward",
                              kMaxDWaveAnnealUs))
      ->check(finite_number(0, kMaxDWaveAnnealUs, true));
  cmd->add_option("--reads", flags->dwave.reads, fmt::format("dwave-params: num_reads, 1 to {}", kMaxDWaveReads))
      ->capture_default_str()->check(whole_number(1, kMaxDWaveReads));
  cmd->add_option("--penalties", flags->dwave.penalties,
                  "QUBO formats and dwave-params: penalty weights, tight (per conflict component) or legacy")
      ->capture_default_str()->check(CLI::IsMember({"tight", "legacy"}));
  cmd->callback([flags] {
    if (flags->format == "dwave-params") check_dwave_params_options(flags->dwave);
    const RoutingProblem problem = RoutingProblem::load(flags->instance);
    const std::string text = export_text(problem, *flags);
    if (flags->out.empty()) {
      fmt::print("{}", text);
    } else {
      write_text_file_atomically(flags->out, text);
    }
  });
}

}  // namespace

AGVROUTE_COMMAND(40, add_export_command);

}  // namespace agvroute::cli
