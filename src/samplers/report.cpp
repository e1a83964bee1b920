#include "samplers/report.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "routing/qubo.hpp"
#include "util/errors.hpp"

namespace agvroute {

void check_matches(const RoutingProblem& problem, const SampleSet& set, const std::string& where) {
  if (set.num_variables != problem.num_vars())
    fail_input(where, fmt::format("num_variables: the samples have {} variables but the instance has {} routes",
                                  set.num_variables, problem.num_vars()));
}

namespace {
bool sample_is_feasible(const RoutingProblem& problem, const std::vector<std::uint8_t>& x) {
  const Assignment assignment = from_variables(problem, x);
  return is_valid_assignment(problem, assignment) && is_feasible(problem, assignment);
}
}  // namespace

EnergyCheck recompute_energies(const RoutingProblem& problem, SampleSet& set, PenaltyScheme scheme) {
  const Qubo qubo = build_qubo(problem, scheme);
  EnergyCheck check;
  check.offset = qubo.offset;
  std::vector<double> recomputed(set.num_rows());
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b)); };
  bool all_without_offset = set.num_rows() > 0 && qubo.offset != 0;
  for (int r = 0; r < set.num_rows(); ++r) {
    recomputed[r] = qubo.energy(set.sample(r));
    if (!same(set.energies[r], recomputed[r] - qubo.offset)) all_without_offset = false;
  }
  check.offset_omitted = all_without_offset;
  for (int r = 0; r < set.num_rows(); ++r) {
    const double claimed = check.offset_omitted ? set.energies[r] + qubo.offset : set.energies[r];
    if (!same(claimed, recomputed[r])) {
      if (check.disagreeing_rows++ == 0) {
        check.first_row = r;
        check.first_claimed = set.energies[r];
        check.first_recomputed = recomputed[r];
      }
    }
  }
  set.energies = std::move(recomputed);
  return check;
}

int lowest_feasible_row(const RoutingProblem& problem, const SampleSet& set) {
  int best = -1;
  for (int r = 0; r < set.num_rows(); ++r)
    if ((best < 0 || set.energies[r] < set.energies[best]) && sample_is_feasible(problem, set.sample(r))) best = r;
  return best >= 0 ? best : set.lowest();
}

double feasible_share(const RoutingProblem& problem, const SampleSet& set) {
  std::int64_t feasible = 0;
  for (int r = 0; r < set.num_rows(); ++r)
    if (sample_is_feasible(problem, set.sample(r))) feasible += set.num_occurrences[r];
  const std::int64_t reads = set.num_reads();
  return reads ? static_cast<double>(feasible) / static_cast<double>(reads) : 0;
}

nlohmann::json sample_report(const RoutingProblem& problem, const SampleSet& set, double e_min,
                             const std::vector<std::uint8_t>* initial_state) {
  nlohmann::json out = metrics_json(compute_metrics(set, e_min, initial_state));
  out["feasible_share"] = feasible_share(problem, set);
  const int best = set.lowest();
  if (best >= 0) {
    const std::vector<std::uint8_t> x = set.sample(best);
    const Assignment assignment = from_variables(problem, x);
    out["best"] = {{"energy", set.energies[best]},
                   {"feasible", sample_is_feasible(problem, x)},
                   {"assignment", assignment}};
  }
  out["timing"] = {{"wall_time_per_read_us", set.timing.wall_time_per_read_us},
                   {"total_wall_time_us", set.timing.total_wall_us}};
  if (set.timing.qpu_anneal_time_per_sample_us)
    out["timing"]["qpu_anneal_time_per_sample_us"] = *set.timing.qpu_anneal_time_per_sample_us;
  return out;
}

}  // namespace agvroute
