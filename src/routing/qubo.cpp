#include "routing/qubo.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>

#include "solvers/greedy.hpp"
#include "util/errors.hpp"

namespace agvroute {

double Qubo::energy(const std::vector<std::uint8_t>& x) const {
  double e = offset;
  for (int v = 0; v < num_vars(); ++v)
    if (x[v]) e += linear[v];
  for (const auto& t : quadratic)
    if (x[t.i] && x[t.j]) e += t.bias;
  return e;
}

double Ising::energy(const std::vector<std::int8_t>& spins) const {
  double e = offset;
  for (std::size_t v = 0; v < h.size(); ++v) e += h[v] * spins[v];
  for (const auto& t : J) e += t.bias * spins[t.i] * spins[t.j];
  return e;
}

std::vector<std::vector<int>> conflict_components(const RoutingProblem& problem) {
  const int n = problem.num_agvs();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int v = 0; v < problem.num_vars(); ++v)
    for (const auto& c : problem.conflicts[v]) {
      const int a = find(problem.agv_of[v]), b = find(problem.agv_of[c.var]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::map<int, std::vector<int>> groups;
  for (int i = 0; i < n; ++i) groups[find(i)].push_back(i);
  std::vector<std::vector<int>> components;
  for (auto& [root, members] : groups) components.push_back(std::move(members));
  return components;
}

PenaltyScheme penalty_scheme(const std::string& name, const std::string& flag) {
  if (name == "tight") return PenaltyScheme::tight;
  if (name == "legacy") return PenaltyScheme::legacy;
  fail_input(flag, "\"" + name + "\" is not tight or legacy");
}

const char* penalty_scheme_name(PenaltyScheme scheme) { return scheme == PenaltyScheme::tight ? "tight" : "legacy"; }

namespace {

double lowest_cost(const RoutingProblem& problem, int agv) {
  return *std::min_element(problem.cost.begin() + problem.group_begin[agv],
                           problem.cost.begin() + problem.group_begin[agv + 1]);
}

double highest_cost(const RoutingProblem& problem, int agv) {
  return *std::max_element(problem.cost.begin() + problem.group_begin[agv],
                           problem.cost.begin() + problem.group_begin[agv + 1]);
}

// Whether the routes `plan` gives the AGVs of `agvs` share no claim with each other.
bool feasible_on(const RoutingProblem& problem, const Assignment& plan, const std::vector<int>& agvs) {
  for (int i : agvs) {
    const int v = problem.group_begin[i] + plan[i];
    for (const auto& c : problem.conflicts[v]) {
      const int k = problem.agv_of[c.var];
      if (problem.group_begin[k] + plan[k] == c.var) return false;
    }
  }
  return true;
}

// Relative cost (sum of d* - low) of a plan's routes for `agvs`.
double relative_cost(const RoutingProblem& problem, const Assignment& plan, const std::vector<int>& agvs) {
  double total = 0;
  for (int i : agvs) total += problem.cost[problem.group_begin[i] + plan[i]] - lowest_cost(problem, i);
  return total;
}

}  // namespace

PenaltyWeights legacy_penalties(const RoutingProblem& problem) {
  double worst = 0;
  for (const auto& component : conflict_components(problem)) {
    double max_stay = 0, slack = 0;
    for (int i : component) {
      const double stay = problem.cost[problem.group_begin[i]];
      max_stay = std::max(max_stay, stay);
      slack += stay - lowest_cost(problem, i);
    }
    worst = std::max(worst, max_stay + slack);
  }
  const double a = worst + 1;
  return {a, a / 2};
}

std::vector<ComponentPenalty> tight_penalties(const RoutingProblem& problem) {
  const Assignment greedy = greedy_plan(problem);
  const Assignment all_stay(problem.num_agvs(), 0);
  std::vector<ComponentPenalty> out;
  for (auto& agvs : conflict_components(problem)) {
    ComponentPenalty penalty;
    // Any feasible plan's relative cost bounds the optimum's. A lone AGV's optimum is 0; the
    // sum of the dearest routes bounds every plan (kept for instances whose stay routes collide).
    double bound = 0;
    if (agvs.size() > 1) {
      bound = 0;
      for (int i : agvs) bound += highest_cost(problem, i) - lowest_cost(problem, i);
      if (feasible_on(problem, greedy, agvs)) bound = std::min(bound, relative_cost(problem, greedy, agvs));
      if (feasible_on(problem, all_stay, agvs)) bound = std::min(bound, relative_cost(problem, all_stay, agvs));
    }
    penalty.agvs = std::move(agvs);
    penalty.bound = bound;
    penalty.weights = {bound + 1, (bound + 1) / 2};
    out.push_back(std::move(penalty));
  }
  return out;
}

QuboPenalties qubo_penalties(const RoutingProblem& problem, PenaltyScheme scheme) {
  QuboPenalties penalties;
  penalties.scheme = scheme;
  if (scheme == PenaltyScheme::tight)
    penalties.components = tight_penalties(problem);
  else
    penalties.legacy = legacy_penalties(problem);
  return penalties;
}

Qubo build_qubo(const RoutingProblem& problem, const PenaltyWeights& weights) {
  Qubo qubo;
  qubo.linear.resize(problem.num_vars());
  for (int v = 0; v < problem.num_vars(); ++v) qubo.linear[v] = problem.cost[v] - weights.a;
  std::map<std::pair<int, int>, double> quadratic;
  for (int i = 0; i < problem.num_agvs(); ++i)
    for (int u = problem.group_begin[i]; u < problem.group_begin[i + 1]; ++u)
      for (int v = u + 1; v < problem.group_begin[i + 1]; ++v) quadratic[{u, v}] += 2 * weights.a;
  for (const auto& row : problem.claim_rows)
    for (std::size_t x = 0; x < row.size(); ++x)
      for (std::size_t y = x + 1; y < row.size(); ++y) quadratic[{row[x], row[y]}] += 2 * weights.b;
  for (auto& [key, bias] : quadratic) qubo.quadratic.push_back({key.first, key.second, bias});
  qubo.offset = weights.a * problem.num_agvs();
  return qubo;
}

Qubo build_qubo(const RoutingProblem& problem, const QuboPenalties& penalties) {
  if (penalties.scheme == PenaltyScheme::legacy) return build_qubo(problem, penalties.legacy);
  std::vector<PenaltyWeights> of_agv(problem.num_agvs());
  std::vector<char> covered(problem.num_agvs(), 0);
  for (const auto& component : penalties.components)
    for (int i : component.agvs) {
      of_agv.at(i) = component.weights;
      covered[i] = 1;
    }
  if (std::find(covered.begin(), covered.end(), 0) != covered.end())
    throw std::logic_error("build_qubo: the penalties do not cover every AGV");
  Qubo qubo;
  qubo.linear.resize(problem.num_vars());
  // Quadratic terms are generated in (i, j) order: same-AGV pairs and conflicting pairs of
  // different AGVs never coincide, and both are visited once, so only sorting is needed.
  for (int i = 0; i < problem.num_agvs(); ++i) {
    const double a = of_agv[i].a, low = lowest_cost(problem, i);
    const int begin = problem.group_begin[i], end = problem.group_begin[i + 1];
    for (int v = begin; v < end; ++v) qubo.linear[v] = problem.cost[v] - low - a;
    qubo.offset += a + low;
    for (int u = begin; u < end; ++u) {
      for (int v = u + 1; v < end; ++v) qubo.quadratic.push_back({u, v, 2 * a});
      for (const auto& c : problem.conflicts[u])
        if (c.var > u) qubo.quadratic.push_back({u, c.var, 2 * of_agv[i].b});
    }
  }
  std::sort(qubo.quadratic.begin(), qubo.quadratic.end(),
            [](const QuadraticTerm& x, const QuadraticTerm& y) { return x.i != y.i ? x.i < y.i : x.j < y.j; });
  return qubo;
}

Ising to_ising(const Qubo& qubo) {
  Ising ising;
  ising.h.resize(qubo.num_vars());
  ising.offset = qubo.offset;
  for (int v = 0; v < qubo.num_vars(); ++v) {
    ising.h[v] += qubo.linear[v] / 2;
    ising.offset += qubo.linear[v] / 2;
  }
  for (const auto& t : qubo.quadratic) {
    ising.J.push_back({t.i, t.j, t.bias / 4});
    ising.h[t.i] += t.bias / 4;
    ising.h[t.j] += t.bias / 4;
    ising.offset += t.bias / 4;
  }
  return ising;
}

}  // namespace agvroute
