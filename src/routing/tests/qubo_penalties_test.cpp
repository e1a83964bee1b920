// The tight QUBO penalties (routing/qubo.hpp, proof in docs/formulation.md): every minimum of
// the QUBO is feasible and equals the MILP optimum, and each weight lowered by one breaks this
// on some instance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>

#include "control/simulator.hpp"
#include "plant/plant.hpp"
#include "routing/problem.hpp"
#include "routing/qubo.hpp"
#include "samplers/components.hpp"
#include "solvers/exact.hpp"
#include "testing/random_instances.hpp"
#include "util/errors.hpp"
#include "util/rng.hpp"

using namespace agvroute;

namespace {

constexpr double kEps = 1e-9;

// Every 0/1 vector of `qubo` with energy <= threshold (+ kEps), found by a depth-first search
// over the AGVs' subsets of routes. Exact: what the AGVs not yet placed can still add is at least
// the sum of their own blocks' smallest energies (their linear and within-AGV terms) plus every
// negative coupling they have to earlier AGVs, so a pruned branch holds no such vector.
struct LowStates {
  double min_energy = 1e300;
  std::vector<std::vector<std::uint8_t>> states;
  bool stopped = false;  // stop_at_infeasible and an infeasible one was found (it is the last state)
};

bool feasible_state(const RoutingProblem& p, const std::vector<std::uint8_t>& x);

LowStates states_at_most(const RoutingProblem& p, const Qubo& qubo, double threshold, bool stop_at_infeasible = false) {
  const int n = p.num_agvs();
  std::vector<std::vector<std::pair<int, double>>> earlier(p.num_vars());  // couplings to earlier AGVs' variables
  std::vector<std::vector<std::pair<int, double>>> within(p.num_vars());   // couplings within the AGV, to later variables
  std::vector<double> negative(n, 0);
  for (const auto& t : qubo.quadratic) {
    if (p.agv_of[t.i] == p.agv_of[t.j]) {
      within[t.i].push_back({t.j, t.bias});
    } else {
      earlier[t.j].push_back({t.i, t.bias});
      negative[p.agv_of[t.j]] += std::min(0.0, t.bias);
    }
  }
  std::vector<std::vector<double>> own(n);  // own[i][mask]
  std::vector<double> rest(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int begin = p.group_begin[i], m = p.group_size(i);
    own[i].assign(1u << m, 0);
    for (unsigned mask = 0; mask < own[i].size(); ++mask)
      for (int u = 0; u < m; ++u) {
        if (!(mask >> u & 1)) continue;
        own[i][mask] += qubo.linear[begin + u];
        for (const auto& [v, bias] : within[begin + u])
          if (mask >> (v - begin) & 1) own[i][mask] += bias;
      }
  }
  for (int i = n - 1; i >= 0; --i) rest[i] = rest[i + 1] + *std::min_element(own[i].begin(), own[i].end()) + negative[i];
  LowStates out;
  std::vector<std::uint8_t> x(p.num_vars(), 0);
  std::function<void(int, double)> place = [&](int i, double energy) {
    if (out.stopped || energy + rest[i] > threshold + kEps) return;
    if (i == n) {
      out.min_energy = std::min(out.min_energy, energy);
      out.states.push_back(x);
      out.stopped = stop_at_infeasible && !feasible_state(p, x);
      return;
    }
    const int begin = p.group_begin[i], m = p.group_size(i);
    for (unsigned mask = 0; mask < own[i].size(); ++mask) {
      double delta = own[i][mask];
      for (int u = 0; u < m; ++u) {
        x[begin + u] = mask >> u & 1;
        if (x[begin + u])
          for (const auto& [v, bias] : earlier[begin + u])
            if (x[v]) delta += bias;
      }
      place(i + 1, energy + delta);
    }
    for (int u = 0; u < m; ++u) x[begin + u] = 0;
  };
  place(0, qubo.offset);
  return out;
}

bool feasible_state(const RoutingProblem& p, const std::vector<std::uint8_t>& x) {
  const Assignment a = from_variables(p, x);
  return is_valid_assignment(p, a) && is_feasible(p, a);
}

double milp_optimum(const RoutingProblem& p) {
  if (const auto optimum = enumerate_optimum(p, 200'000)) return objective(p, *optimum);
  const ExactResult exact = solve_exact_cbc(p, 60);
  EXPECT_TRUE(exact.proven_optimal);
  return objective(p, exact.assignment);
}

// Whether some infeasible vector has an energy at most the optimum's, i.e. not every minimum
// of the QUBO is feasible and equal to the MILP optimum.
bool has_infeasible_minimum(const RoutingProblem& p, const Qubo& qubo, double optimum) {
  return states_at_most(p, qubo, optimum, true).stopped;
}

double sum_of_lowest_costs(const RoutingProblem& p) {
  double total = 0;
  for (int i = 0; i < p.num_agvs(); ++i)
    total += *std::min_element(p.cost.begin() + p.group_begin[i], p.cost.begin() + p.group_begin[i + 1]);
  return total;
}

// The multi-AGV conflict components of small random synthetic and plant instances.
std::vector<RoutingProblem> random_components(int wanted, int max_vars) {
  std::vector<RoutingProblem> out;
  const Plant plant = Plant::default_plant();
  for (std::uint64_t seed = 1; static_cast<int>(out.size()) < wanted && seed < 5000; ++seed) {
    const RoutingProblem whole = seed % 2 ? testkit::random_synthetic_problem(seed, 2 + seed % 4, 4)
                                          : testkit::random_plant_problem(plant, seed, 2 + seed % 3, 2 + seed % 2, 2);
    for (auto& c : multi_agv_components(whole, false))
      if (c.problem.num_vars() <= max_vars && static_cast<int>(out.size()) < wanted) out.push_back(std::move(c.problem));
  }
  return out;
}

// Every multi-AGV component of a 20-AGV greedy run of 30 periods on the default plant.
const std::vector<RoutingProblem>& plant_run_components() {
  static const std::vector<RoutingProblem> components = [] {
    SimulationConfig config;
    config.agvs = 20;
    config.iterations = 30;
    config.seed = 1;
    std::vector<RoutingProblem> out;
    for (const RoutingProblem& period : record_greedy_problems(Plant::default_plant(), config))
      for (auto& c : multi_agv_components(period, false)) out.push_back(std::move(c.problem));
    return out;
  }();
  return components;
}

// One component's tight penalties with a and b changed by the given amounts.
QuboPenalties lowered(const RoutingProblem& p, double da, double db) {
  QuboPenalties penalties = qubo_penalties(p, PenaltyScheme::tight);
  EXPECT_EQ(penalties.components.size(), 1u);
  penalties.components[0].weights.a += da;
  penalties.components[0].weights.b += db;
  return penalties;
}

}  // namespace

TEST(QuboPenalties, TheSearchFindsExactlyWhatEnumerationFinds) {
  int checked = 0;
  for (const RoutingProblem& p : random_components(40, 14)) {
    for (const QuboPenalties& penalties : {qubo_penalties(p, PenaltyScheme::tight), lowered(p, -1, -0.5)}) {
      const Qubo qubo = build_qubo(p, penalties);
      const double threshold = milp_optimum(p) + 0.5;
      // Each vector as a string of '0'/'1', compared as sorted lists.
      auto text = [](const std::vector<std::uint8_t>& x) {
        std::string t;
        for (auto b : x) t += b ? '1' : '0';
        return t;
      };
      std::vector<std::string> expected, found;
      for (long long k = 0; k < (1LL << p.num_vars()); ++k) {
        std::vector<std::uint8_t> x(p.num_vars());
        for (int v = 0; v < p.num_vars(); ++v) x[v] = k >> v & 1;
        if (qubo.energy(x) <= threshold + kEps) expected.push_back(text(x));
      }
      for (const auto& x : states_at_most(p, qubo, threshold).states) found.push_back(text(x));
      std::sort(expected.begin(), expected.end());
      std::sort(found.begin(), found.end());
      EXPECT_EQ(found, expected);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 80);
}

TEST(QuboPenalties, EveryMinimumIsFeasibleAndEqualsTheMilpOptimumOnRandomComponents) {
  const std::vector<RoutingProblem> components = random_components(240, 16);
  ASSERT_EQ(components.size(), 240u);
  for (std::size_t k = 0; k < components.size(); ++k) {
    SCOPED_TRACE(k);
    const RoutingProblem& p = components[k];
    const double optimum = milp_optimum(p);
    const LowStates low = states_at_most(p, build_qubo(p), optimum);
    EXPECT_NEAR(low.min_energy, optimum, kEps);
    ASSERT_FALSE(low.states.empty());
    for (const auto& x : low.states) EXPECT_TRUE(feasible_state(p, x));
  }
}

TEST(QuboPenalties, EveryMinimumIsFeasibleAndEqualsTheMilpOptimumOnEveryComponentOfA20AgvRun) {
  const std::vector<RoutingProblem>& components = plant_run_components();
  ASSERT_GE(components.size(), 60u);
  for (std::size_t k = 0; k < components.size(); ++k) {
    SCOPED_TRACE(k);
    const RoutingProblem& p = components[k];
    const double optimum = milp_optimum(p);
    const LowStates low = states_at_most(p, build_qubo(p), optimum);
    EXPECT_NEAR(low.min_energy, optimum, kEps);
    ASSERT_FALSE(low.states.empty());
    for (const auto& x : low.states) EXPECT_TRUE(feasible_state(p, x));
  }
}

// a - 1 (b fixed) and 2b - 1 (a fixed, i.e. b - 1/2) each leave an infeasible minimum on some
// instance (b - 1 lowers the pair penalty by 2, so it breaks wherever 2b - 1 does). Where they do not (the bound is not tight there) is counted and printed:
// docs/formulation.md gives the numbers and the reason.
TEST(QuboPenalties, EachWeightLoweredByOneBreaksItOnSomeInstance) {
  std::vector<RoutingProblem> components = random_components(240, 16);
  for (const RoutingProblem& p : plant_run_components()) components.push_back(p);
  int broken_a = 0, broken_pair = 0, bound_is_optimum = 0, broken_a_at = 0, broken_pair_at = 0;
  for (const RoutingProblem& p : components) {
    const double optimum = milp_optimum(p);
    const double relative_optimum = optimum - sum_of_lowest_costs(p);
    const double bound = qubo_penalties(p, PenaltyScheme::tight).components[0].bound;
    EXPECT_GE(bound, relative_optimum - kEps);
    const bool a_breaks = has_infeasible_minimum(p, build_qubo(p, lowered(p, -1, 0)), optimum);
    const bool pair_breaks = has_infeasible_minimum(p, build_qubo(p, lowered(p, 0, -0.5)), optimum);
    broken_a += a_breaks;
    broken_pair += pair_breaks;
    if (std::abs(bound - relative_optimum) < kEps) {
      ++bound_is_optimum;
      broken_a_at += a_breaks;
      broken_pair_at += pair_breaks;
    }
  }
  std::printf("[ tightness ] %zu components, U = optimum on %d; a - 1 breaks %d (%d where U = optimum), "
              "2b - 1 breaks %d (%d where U = optimum)\n",
              components.size(), bound_is_optimum, broken_a, broken_a_at, broken_pair, broken_pair_at);
  EXPECT_GT(broken_a, 0);
  EXPECT_GT(broken_pair, 0);
}

TEST(QuboPenalties, TheWholeProblemIsTheSumOfItsComponentsAndFeasibleEnergiesAreObjectives) {
  SimulationConfig config;
  config.agvs = 20;
  config.iterations = 8;
  config.seed = 3;
  for (const RoutingProblem& period : record_greedy_problems(Plant::default_plant(), config)) {
    const QuboPenalties whole = qubo_penalties(period, PenaltyScheme::tight);
    const std::vector<ProblemComponent> parts = multi_agv_components(period, false);
    // Every multi-AGV component has the weights it gets when it is a problem of its own.
    for (const ProblemComponent& part : parts) {
      const auto it = std::find_if(whole.components.begin(), whole.components.end(),
                                   [&](const ComponentPenalty& c) { return c.agvs == part.agvs; });
      ASSERT_NE(it, whole.components.end());
      const ComponentPenalty own = qubo_penalties(part.problem, PenaltyScheme::tight).components.at(0);
      EXPECT_EQ(it->bound, own.bound);
      EXPECT_EQ(it->weights.a, own.weights.a);
      EXPECT_EQ(it->weights.b, own.weights.b);
    }
    const Qubo qubo = build_qubo(period);
    Rng rng(11);
    for (int trial = 0; trial < 30; ++trial) {
      Assignment a(period.num_agvs());
      for (int i = 0; i < period.num_agvs(); ++i) a[i] = static_cast<int>(rng.below(period.group_size(i)));
      const std::vector<std::uint8_t> x = to_variables(period, a);
      if (is_feasible(period, a)) {
        EXPECT_NEAR(qubo.energy(x), objective(period, a), 1e-9);
      }
      // Any vector: the whole energy is the sum of the components' energies and the lone AGVs'.
      std::vector<std::uint8_t> y(period.num_vars());
      for (auto& v : y) v = static_cast<std::uint8_t>(rng.below(2));
      double sum = 0;
      std::vector<char> in_part(period.num_agvs(), 0);
      for (const ProblemComponent& part : parts) {
        std::vector<std::uint8_t> z;
        for (int v : part.variables) z.push_back(y[v]);
        sum += component_qubo(part).energy(z);
        for (int i : part.agvs) in_part[i] = 1;
      }
      for (int i = 0; i < period.num_agvs(); ++i) {
        if (in_part[i]) continue;
        const int begin = period.group_begin[i], end = period.group_begin[i + 1];
        const double low = *std::min_element(period.cost.begin() + begin, period.cost.begin() + end);
        int chosen = 0;
        for (int v = begin; v < end; ++v) {
          chosen += y[v];
          sum += y[v] * (period.cost[v] - low);
        }
        sum += low + (chosen - 1) * (chosen - 1);  // a = 1: a lone AGV's optimum is known
      }
      EXPECT_NEAR(qubo.energy(y), sum, 1e-6);
    }
  }
}

TEST(QuboPenalties, TightEnergyMatchesTheFormulaTermByTerm) {
  const RoutingProblem p = testkit::random_synthetic_problem(3, 3, 4);
  const QuboPenalties penalties = qubo_penalties(p, PenaltyScheme::tight);
  const Qubo qubo = build_qubo(p, penalties);
  std::vector<PenaltyWeights> w(p.num_agvs());
  for (const auto& c : penalties.components)
    for (int i : c.agvs) w[i] = c.weights;
  for (long long k = 0; k < (1LL << p.num_vars()); k += 3) {
    std::vector<std::uint8_t> x(p.num_vars());
    for (int v = 0; v < p.num_vars(); ++v) x[v] = k >> v & 1;
    double expected = 0;
    for (int i = 0; i < p.num_agvs(); ++i) {
      const int begin = p.group_begin[i], end = p.group_begin[i + 1];
      const double low = *std::min_element(p.cost.begin() + begin, p.cost.begin() + end);
      int chosen = 0;
      for (int v = begin; v < end; ++v) {
        chosen += x[v];
        expected += (p.cost[v] - low) * x[v];
      }
      expected += low + w[i].a * (chosen - 1) * (chosen - 1);
    }
    // Each pair of variables of different AGVs that share a claim, once.
    for (int u = 0; u < p.num_vars(); ++u)
      for (int v = u + 1; v < p.num_vars(); ++v) {
        if (p.agv_of[u] == p.agv_of[v] || !x[u] || !x[v]) continue;
        const auto& cu = p.routes[p.agv_of[u]][u - p.group_begin[p.agv_of[u]]].claims;
        const auto& cv = p.routes[p.agv_of[v]][v - p.group_begin[p.agv_of[v]]].claims;
        std::vector<std::int64_t> shared;
        std::set_intersection(cu.begin(), cu.end(), cv.begin(), cv.end(), std::back_inserter(shared));
        if (!shared.empty()) expected += 2 * w[p.agv_of[u]].b;
      }
    EXPECT_NEAR(qubo.energy(x), expected, 1e-9);
  }
}

TEST(QuboPenalties, TightWeightsAreSmallerThanTheLegacyOnes) {
  for (const RoutingProblem& p : plant_run_components()) {
    const double tight = qubo_penalties(p, PenaltyScheme::tight).components.at(0).weights.a;
    EXPECT_LT(tight, legacy_penalties(p).a);
  }
}

TEST(QuboPenalties, SchemeNamesAreParsedAndOthersRefused) {
  EXPECT_EQ(penalty_scheme("tight"), PenaltyScheme::tight);
  EXPECT_EQ(penalty_scheme("legacy"), PenaltyScheme::legacy);
  EXPECT_STREQ(penalty_scheme_name(PenaltyScheme::legacy), "legacy");
  try {
    penalty_scheme("loose");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--penalties: \"loose\" is not tight or legacy");
  }
}
