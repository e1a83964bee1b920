// Sampling by conflict components; see components.hpp for the rules.
#include "samplers/components.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "routing/dominated_routes.hpp"
#include "samplers/report.hpp"
#include "samplers/sampler_common.hpp"
#include "samplers/sparse_model.hpp"
#include "util/errors.hpp"
#include "util/rng.hpp"

namespace agvroute {

namespace {

double cheapest_cost(const RoutingProblem& problem, int agv) {
  return *std::min_element(problem.cost.begin() + problem.group_begin[agv],
                           problem.cost.begin() + problem.group_begin[agv + 1]);
}

// The route an AGV without conflicts takes: its initial route if that is a live one among the
// cheapest, otherwise the first live cheapest (the first cheapest is always live).
int lone_agv_route(const RoutingProblem& problem, int agv, const std::optional<std::vector<std::uint8_t>>& initial,
                   const std::vector<char>& alive) {
  const int begin = problem.group_begin[agv];
  const double low = cheapest_cost(problem, agv);
  if (initial)
    for (int v = begin; v < problem.group_begin[agv + 1]; ++v)
      if ((*initial)[v] && alive[v] && problem.cost[v] == low) return v - begin;
  for (int v = begin;; ++v)
    if (problem.cost[v] == low && alive[v]) return v - begin;
}

}  // namespace

std::vector<ProblemComponent> multi_agv_components(const RoutingProblem& problem, bool relative_costs,
                                                   const std::vector<char>* alive) {
  std::vector<ProblemComponent> out;
  for (const auto& agvs : alive ? live_components(problem, *alive) : conflict_components(problem)) {
    if (agvs.size() < 2) continue;
    ProblemComponent component;
    component.agvs = agvs;
    component.problem.horizon = problem.horizon;
    for (int i : agvs) {
      component.problem.agv_ids.push_back(problem.agv_ids[i]);
      std::vector<CandidateRoute> routes;
      for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v) {
        if (alive && !(*alive)[v]) continue;
        routes.push_back(problem.routes[i][v - problem.group_begin[i]]);
        component.variables.push_back(v);
      }
      if (relative_costs) {
        const double low = cheapest_cost(problem, i);
        for (auto& route : routes) route.cost -= low;
        component.cost_shift += low;
      }
      component.problem.routes.push_back(std::move(routes));
    }
    component.problem.finalize();
    out.push_back(std::move(component));
  }
  return out;
}

Qubo component_qubo(const ProblemComponent& component, PenaltyScheme scheme) {
  Qubo qubo = build_qubo(component.problem, scheme);
  qubo.offset += component.cost_shift;
  return qubo;
}

ComponentSampling sample_by_components(const RoutingProblem& problem, const Qubo& whole_qubo, int num_reads,
                                       const std::optional<std::vector<std::uint8_t>>& initial, std::uint64_t seed,
                                       bool relative_costs, const ComponentSampler& sampler, int threads,
                                       PenaltyScheme scheme, bool presolve) {
  const int n = problem.num_vars();
  if (initial && static_cast<int>(initial->size()) != n)
    fail_input("components", fmt::format("initial_state: expected {} values, got {}", n, initial->size()));
  const DominatedRoutes reduced = drop_dominated_routes(problem, presolve);
  // The initial state on the live routes: a dropped route moves to the one it was dropped for.
  std::optional<std::vector<std::uint8_t>> live_initial = initial;
  if (initial && !reduced.drops.empty()) {
    live_initial->assign(n, 0);
    for (int v = 0; v < n; ++v)
      if ((*initial)[v]) (*live_initial)[reduced.kept_instead(v)] = 1;
  }
  // Every read starts from the lone AGVs' routes; components overwrite their own variables.
  std::vector<std::uint8_t> base(n, 0);
  for (int i = 0; i < problem.num_agvs(); ++i)
    base[problem.group_begin[i] + lone_agv_route(problem, i, live_initial, reduced.alive)] = 1;
  ComponentSampling out;
  out.best = base;
  std::vector<std::uint8_t> rows;
  rows.reserve(static_cast<std::size_t>(n) * num_reads);
  for (int k = 0; k < num_reads; ++k) rows.insert(rows.end(), base.begin(), base.end());

  const std::vector<ProblemComponent> components =
      multi_agv_components(problem, relative_costs, presolve ? &reduced.alive : nullptr);
  double wall_us = 0;
  std::optional<double> qpu_us;
  nlohmann::json info = nlohmann::json::object();
  nlohmann::json parts = nlohmann::json::array();
  const int count = static_cast<int>(components.size());
  std::vector<SampleSet> sets(count);
  auto sample_component = [&](int c, int component_threads) {
    const ProblemComponent& component = components[c];
    std::optional<std::vector<std::uint8_t>> start;
    if (initial) {
      start.emplace(component.variables.size());
      for (std::size_t v = 0; v < component.variables.size(); ++v) (*start)[v] = (*live_initial)[component.variables[v]];
    }
    sets[c] = sampler(component, component_qubo(component, scheme), start, derive_seed(seed, c), component_threads);
  };
  // Each component's SampleSet depends only on it and its seed, so who samples it is free.
  if (threads > 1 && count >= threads)
    run_reads(count, threads, seed, [&](int c, Rng&, int) { sample_component(c, 1); });
  else
    for (int c = 0; c < count; ++c) sample_component(c, threads);
  for (std::size_t c = 0; c < components.size(); ++c) {
    const ProblemComponent& component = components[c];
    const std::size_t m = component.variables.size();
    const SampleSet& set = sets[c];
    if (set.num_rows() != num_reads || set.num_variables != static_cast<int>(m))
      throw std::logic_error("sample_by_components: the component sampler returned the wrong shape");
    for (int k = 0; k < num_reads; ++k) {
      const std::uint8_t* x = set.row_data(k);
      std::uint8_t* row = rows.data() + static_cast<std::size_t>(k) * n;
      for (std::size_t v = 0; v < m; ++v) row[component.variables[v]] = x[v];
    }
    const std::uint8_t* lowest = set.row_data(lowest_feasible_row(component.problem, set));
    for (std::size_t v = 0; v < m; ++v) out.best[component.variables[v]] = lowest[v];
    wall_us += set.timing.total_wall_us;
    if (set.timing.qpu_anneal_time_per_sample_us)
      qpu_us = std::max(qpu_us.value_or(0.0), *set.timing.qpu_anneal_time_per_sample_us);
    if (c == 0) info = set.info;
    nlohmann::json part = {{"agvs", component.agvs.size()}, {"num_variables", m}};
    if (set.info.contains("scale_factor")) part["scale_factor"] = set.info["scale_factor"];
    parts.push_back(std::move(part));
  }

  const SparseQubo energy_model(whole_qubo);
  SampleSet& samples = out.samples;
  samples.num_variables = n;
  samples.samples = std::move(rows);
  samples.energies.resize(num_reads);
  for (int k = 0; k < num_reads; ++k) samples.energies[k] = energy_model.energy(samples.row_data(k));
  samples.num_occurrences.assign(num_reads, 1);
  samples.timing.total_wall_us = wall_us;
  samples.timing.wall_time_per_read_us = num_reads > 0 ? wall_us / num_reads : 0;
  samples.timing.qpu_anneal_time_per_sample_us = qpu_us;
  info.erase("scale_factor");
  info["seed"] = seed;
  info["by_components"] = true;
  info["relative_costs"] = relative_costs;
  info["presolved_routes"] = reduced.drops.size();
  info["components"] = std::move(parts);
  samples.info = std::move(info);
  return out;
}

}  // namespace agvroute
