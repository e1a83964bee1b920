// `agvroute bench penalties`; see penalties_bench.hpp for what is measured.
#include "experiments/penalties_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "routing/qubo.hpp"
#include "samplers/components.hpp"
#include "samplers/metrics.hpp"
#include "samplers/schedule.hpp"
#include "samplers/sqa.hpp"
#include "solvers/annealers.hpp"
#include "solvers/exact.hpp"
#include "util/errors.hpp"
#include "util/progress.hpp"
#include "util/rng.hpp"
#include "util/statistics.hpp"

namespace agvroute::experiments {

namespace {

constexpr double kThermalS = 0.99;

struct Component {
  ProblemComponent part;
  double optimum = 0;
};

// The Boltzmann probability of the states at energy `optimum` (QUBO energy, offset included)
// under beta_eff * (E - offset) / factor, by a Gray-code walk over all 2^n spin vectors.
double thermal_ground_probability(const Ising& ising, double factor, double beta_eff, double optimum) {
  const int n = static_cast<int>(ising.h.size());
  std::vector<std::vector<std::pair<int, double>>> adjacent(n);
  for (const auto& t : ising.J) {
    adjacent[t.i].push_back({t.j, t.bias});
    adjacent[t.j].push_back({t.i, t.bias});
  }
  std::vector<std::int8_t> s(n, -1);
  double e = ising.energy(s);
  const double tolerance = 1e-6 * std::max(1.0, std::abs(optimum));
  double total = 0, ground = 0;
  for (std::uint64_t k = 0;; ++k) {
    // E >= optimum for every state, so every weight is at most 1.
    const double w = std::exp(-beta_eff * (e - optimum) / factor);
    total += w;
    if (std::abs(e - optimum) <= tolerance) ground += w;
    if (k + 1 == (std::uint64_t{1} << n)) break;
    const int i = __builtin_ctzll(k + 1);
    double field = ising.h[i];
    for (const auto& [j, bias] : adjacent[i]) field += bias * s[j];
    e -= 2.0 * s[i] * field;
    s[i] = static_cast<std::int8_t>(-s[i]);
  }
  return ground / total;
}

double max_abs_j(const Ising& ising) {
  double m = 0;
  for (const auto& t : ising.J) m = std::max(m, std::abs(t.bias));
  return m;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

}  // namespace

void run_penalties_bench(const PenaltiesBenchConfig& config, std::FILE* out) {
  if (!is_annealer(config.sampler)) fail_input("--sampler", "\"" + config.sampler + "\" is not an annealing sampler");
  if (config.thermal_max_vars < 0 || config.thermal_max_vars > 24)
    fail_input("--thermal-max-vars", fmt::format("must be from 0 to 24, got {}", config.thermal_max_vars));
  {
    SolverOptions check = config.solver_options;
    check_annealer_options(config.sampler, check, submission_for(config.sampler, check));
  }
  std::vector<Component> components;
  const std::vector<RoutingProblem> recorded = record_greedy_problems(Plant::default_plant(), config.simulation);
  for (const RoutingProblem& period : recorded)
    for (auto& part : multi_agv_components(period, false)) {
      const ExactResult exact = solve_exact_cbc(part.problem, config.solver_options.time_limit_s);
      if (!exact.proven_optimal) fmt::print(stderr, "agvroute: warning: CBC hit its time limit on a component\n");
      const double optimum = objective(part.problem, exact.assignment);
      components.push_back({std::move(part), optimum});
    }
  const SimulationConfig& sim = config.simulation;
  const double temperature_mk = config.solver_options.temperature_mk;
  const double beta = 1.0 / (kBoltzmannGhzPerKelvin * temperature_mk / 1000.0);  // 1 / GHz
  const double b_s = AnnealingFunctions::advantage_system4_1().B(kThermalS);
  const double beta_eff = beta * b_s / 2;
  fmt::print(out,
             "default plant, {} AGVs, {} periods of {} steps, seed {}: {} conflict components of two or more AGVs "
             "({} of at most {} variables enumerated for the thermal column); {} at {} mK, B({}) = {:.4g} GHz, "
             "beta B / 2 = {:.4g} per unit of scaled Ising energy; solve seed {}\n\n",
             sim.agvs, sim.iterations, sim.candidates.horizon, sim.seed, components.size(),
             std::count_if(components.begin(), components.end(),
                           [&](const Component& c) { return c.part.problem.num_vars() <= config.thermal_max_vars; }),
             config.thermal_max_vars, config.sampler, temperature_mk, kThermalS, b_s, beta_eff, config.solve_seed);
  fmt::print(out,
             "| penalties | a: mean / max | largest abs J: mean / max | auto-scale factor: mean / max | 1 m in k_B T "
             "at s = 0.99: mean | thermal P(ground) at s = 0.99: mean / median / min | {} ground share: mean | "
             "components with the optimum in a read | of those starting off the optimum | same-as-start share: mean | "
             "sampler ms (all components) |\n",
             config.sampler);
  fmt::print(out, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const PenaltyScheme scheme : {PenaltyScheme::legacy, PenaltyScheme::tight}) {
    ProgressBar bar(penalty_scheme_name(scheme), static_cast<int>(components.size()));
    std::vector<double> a, jmax, factor, step_kt, thermal, ground, same;
    int reached = 0, suboptimal_start = 0, escaped = 0;
    double sampler_ms = 0;
    SolverOptions options = config.solver_options;
    options.penalties = penalty_scheme_name(scheme);
    const AnnealerSubmission submission = submission_for(config.sampler, options);
    for (std::size_t c = 0; c < components.size(); ++c) {
      const Component& component = components[c];
      const RoutingProblem& problem = component.part.problem;
      const QuboPenalties penalties = qubo_penalties(problem, scheme);
      a.push_back(scheme == PenaltyScheme::tight ? penalties.components.at(0).weights.a : penalties.legacy.a);
      const Ising ising = to_ising(build_qubo(problem, penalties));
      const double f = auto_scale_factor(ising);
      jmax.push_back(max_abs_j(ising));
      factor.push_back(f);
      step_kt.push_back(beta_eff / f);
      if (problem.num_vars() <= config.thermal_max_vars)
        thermal.push_back(thermal_ground_probability(ising, f, beta_eff, component.optimum));
      const auto started = std::chrono::steady_clock::now();
      const AnnealerRun run = run_annealer(config.sampler, problem, options, derive_seed(config.solve_seed, c), submission);
      sampler_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
      std::int64_t at_optimum = 0, at_start = 0;
      for (int r = 0; r < run.samples.num_rows(); ++r) {
        const std::vector<std::uint8_t> x = run.samples.sample(r);
        const Assignment plan = from_variables(problem, x);
        if (is_valid_assignment(problem, plan) && is_feasible(problem, plan) &&
            is_at_energy(objective(problem, plan), component.optimum))
          at_optimum += run.samples.num_occurrences[r];
        if (run.initial_state && x == *run.initial_state) at_start += run.samples.num_occurrences[r];
      }
      const double reads = static_cast<double>(run.samples.num_reads());
      ground.push_back(at_optimum / reads);
      same.push_back(at_start / reads);
      reached += at_optimum > 0;
      if (run.initial_state) {
        const Assignment start = from_variables(problem, *run.initial_state);
        if (!is_at_energy(objective(problem, start), component.optimum)) {
          ++suboptimal_start;
          escaped += at_optimum > 0;
        }
      }
      bar.update(static_cast<int>(c + 1));
    }
    bar.finish();
    fmt::print(out, "| {} | {:.1f} / {:g} | {:.1f} / {:g} | {:.1f} / {:.1f} | {:.3f} | {:.3f} / {:.3f} / {:.3f} | {:.3f} | "
               "{} of {} | {} of {} | {:.3f} | {:.0f} |\n",
               penalty_scheme_name(scheme), mean(a), *std::max_element(a.begin(), a.end()), mean(jmax),
               *std::max_element(jmax.begin(), jmax.end()), mean(factor), *std::max_element(factor.begin(), factor.end()),
               mean(step_kt), mean(thermal), median(thermal),
               thermal.empty() ? 0.0 : *std::min_element(thermal.begin(), thermal.end()), mean(ground), reached,
               components.size(), escaped, suboptimal_start, mean(same), sampler_ms);
    std::fflush(out);
  }
}

}  // namespace agvroute::experiments
