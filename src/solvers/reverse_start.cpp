#include "solvers/reverse_start.hpp"

#include <algorithm>

#include "samplers/mean_field.hpp"
#include "solvers/annealers.hpp"
#include "util/errors.hpp"

namespace agvroute {

const std::vector<std::string>& reverse_start_names() {
  static const std::vector<std::string> names = {"greedy", "greedy-paper", "forward-best", "mean-field", "tap",
                                                 "sa-onehot"};
  return names;
}

void check_reverse_start(const std::string& start, const std::string& flag) {
  const auto& names = reverse_start_names();
  if (std::find(names.begin(), names.end(), start) != names.end()) return;
  std::string known;
  for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
  fail_input(flag, "unknown start \"" + start + "\" (known: " + known + ")");
}

std::vector<std::uint8_t> round_per_agv(const RoutingProblem& problem, const std::vector<double>& magnetization) {
  std::vector<std::uint8_t> x(magnetization.size(), 0);
  for (int i = 0; i < problem.num_agvs(); ++i) {
    int best = problem.group_begin[i];
    for (int v = best + 1; v < problem.group_begin[i + 1]; ++v)
      if (magnetization[v] > magnetization[best]) best = v;
    x[best] = 1;
  }
  return x;
}

std::vector<std::uint8_t> reverse_start_state(const std::string& start, const RoutingProblem& problem, const Qubo& qubo,
                                              const SolverOptions& options, int start_reads, std::uint64_t seed) {
  check_reverse_start(start, "--reverse-start");
  if (start == "greedy" || start == "greedy-paper")
    return to_variables(problem, make_solver(start, {})->solve(problem, seed).assignment);
  if (start == "mean-field" || start == "tap") {
    MeanFieldRequest request;
    request.tap = start == "tap";
    request.seed = seed;
    return round_per_agv(problem, solve_mean_field(qubo, request).magnetization);
  }
  SolverOptions sampler;
  sampler.reads = start_reads;
  sampler.threads = options.threads;
  sampler.penalties = options.penalties;
  sampler.submission = "whole";
  return run_annealer(start == "forward-best" ? "sqa-forward" : "sa-onehot", problem, sampler, seed).plan;
}

}  // namespace agvroute
