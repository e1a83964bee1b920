// agvroute evaluate INSTANCE --samples SAMPLESET: judges samples written by `solve --samples`
// or by D-Wave Ocean (SampleSet.to_serializable(), dumped with json.dump) against the instance.
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "io/qubo_formats.hpp"
#include "samplers/report.hpp"
#include "samplers/sampler_common.hpp"
#include "solvers/exact.hpp"
#include "solvers/greedy.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute::cli {

namespace {

struct EvaluateFlags {
  std::string instance, samples_file, initial_state_file, penalties = "tight";
  double time_limit_s = 10;
};

// An initial state file: {"assignment": [route per AGV]}, or a list with one 0/1 (or -1/+1)
// value per variable.
std::vector<std::uint8_t> load_initial_state(const RoutingProblem& problem, const std::string& path) {
  const nlohmann::json doc = read_json_file(path);
  if (doc.is_object() && doc.contains("assignment")) {
    const auto& a = doc["assignment"];
    Assignment assignment;
    if (a.is_array())
      for (const auto& v : a)
        assignment.push_back(v.is_number_integer() && v.get<long long>() >= 0 && v.get<long long>() < 1'000'000
                                 ? v.get<int>()
                                 : -1);
    if (!a.is_array() || !is_valid_assignment(problem, assignment))
      fail_input(path, fmt::format("assignment: expected one route index per AGV ({} AGVs) within its routes",
                                   problem.num_agvs()));
    return to_variables(problem, assignment);
  }
  if (!doc.is_array()) fail_input(path, "expected {\"assignment\": [...]} or a list of 0/1 values per variable");
  std::vector<int> values;
  bool spin = false;
  for (std::size_t k = 0; k < doc.size(); ++k) {
    if (!doc[k].is_number_integer() || doc[k].get<long long>() < -1 || doc[k].get<long long>() > 1)
      fail_input(path, fmt::format("initial_state[{}]: expected 0 or 1 (or -1/+1), got {}", k, doc[k].dump()));
    values.push_back(doc[k].get<int>());
    spin = spin || values.back() == -1;
  }
  return checked_initial_state(values, spin ? Vartype::spin : Vartype::binary, problem.num_vars(), path);
}

void run_evaluate(const EvaluateFlags& flags) {
  const RoutingProblem problem = RoutingProblem::load(flags.instance);
  SampleSet set = load_sample_set(flags.samples_file, variable_labels(problem));
  check_matches(problem, set, flags.samples_file);
  // Never trust the file's energies: every sample is judged by the instance's QUBO.
  const EnergyCheck energies = recompute_energies(problem, set, penalty_scheme(flags.penalties));
  const std::vector<std::uint8_t> initial = flags.initial_state_file.empty()
                                                ? to_variables(problem, greedy_plan(problem))
                                                : load_initial_state(problem, flags.initial_state_file);
  const ExactResult exact = solve_exact_cbc(problem, flags.time_limit_s);
  const double e_min = objective(problem, exact.assignment);
  nlohmann::json out = sample_report(problem, set, e_min, &initial);
  out["e_min_proven"] = exact.proven_optimal;
  out["initial_state"] = flags.initial_state_file.empty() ? "greedy" : flags.initial_state_file;
  out["energy_check"] = {{"rows", set.num_rows()},
                         {"disagreeing_rows", energies.disagreeing_rows},
                         {"offset_omitted", energies.offset_omitted},
                         {"qubo_offset", energies.offset}};
  fmt::print("{}\n", out.dump());
  if (energies.offset_omitted)
    fmt::print(stderr,
               "agvroute: note: {}: the energies omit the QUBO offset ({:g}), as sample_qubo(Q, ...) returns them; "
               "the instance's energies (offset included) are used\n",
               flags.samples_file, energies.offset);
  if (energies.disagreeing_rows > 0)
    fmt::print(stderr,
               "agvroute: warning: {}: {} of {} samples have an energy that disagrees with the instance's QUBO "
               "(row {}: file {:g}, instance {:g}); the instance's energies are used\n",
               flags.samples_file, energies.disagreeing_rows, set.num_rows(), energies.first_row,
               energies.first_claimed, energies.first_recomputed);
}

void add_evaluate_command(CLI::App& app) {
  auto flags = std::make_shared<EvaluateFlags>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "judge a SampleSet (ours or Ocean's to_serializable() JSON) against an instance and print JSON");
  cmd->add_option("instance", flags->instance, "instance file (agvroute-problem/1 JSON)")->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--samples", flags->samples_file, "SampleSet JSON")->required()->check(CLI::ExistingFile);
  cmd->add_option("--initial-state", flags->initial_state_file,
                  "JSON {\"assignment\": [...]} or [0/1 per variable] for the same/ground/other shares (default: greedy plan)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--time-limit", flags->time_limit_s, "time limit of the exact solve giving E_min (s)")
      ->capture_default_str()->check(finite_number(0, kMaxTimeLimitS, true));
  cmd->add_option("--penalties", flags->penalties, "the QUBO the samples were drawn from: tight or legacy (as exported)")
      ->capture_default_str()->check(CLI::IsMember({"tight", "legacy"}));
  cmd->callback([flags] { run_evaluate(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(30, add_evaluate_command);

}  // namespace agvroute::cli
