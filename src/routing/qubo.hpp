#pragma once
// The period's problem as a QUBO and as an Ising model (the paper's eq. 4-6), with two choices
// of penalty weights (proofs in docs/formulation.md, "QUBO penalties"):
//
// tight (the default): one pair of weights per conflict component C (AGVs linked by a shared
// claim), costs taken relative to each AGV's cheapest route (c_v = d*_v - low_i), and each
// pair of routes of different AGVs that share a claim charged once, however many rows it shares:
//   E(q) = sum_i low_i + sum_C [ sum_{v in C} c_v q_v + a_C sum_{i in C} (sum_j q_ij - 1)^2
//                                + 2 b_C sum_{u < v conflicting} q_u q_v ]
//   a_C = 2 b_C = U_C + 1,  U_C = min(greedy's relative cost on C, sum_{i in C} (stay_i - low_i)),
// so that every infeasible state costs more than the optimum, and a feasible assignment's energy
// is its objective:  linear_v = c_v - a_C,  Q_uv = 2 a_C [same AGV] + 2 b_C [u, v conflict],
//   offset = sum_C a_C |C| + sum_i low_i.
//
// legacy (--penalties legacy, for comparison): one pair of weights for the whole problem,
// absolute costs and every claim row charged,
//   E(q) = sum_v d*_v q_v + a sum_i (sum_j q_ij - 1)^2 + b sum_rows m_row (m_row - 1),
//   a = 1 + max_C [ max_{i in C} stay_i + sum_{k in C} (stay_k - low_k) ],  b = a / 2,
// where m_row is the number of chosen variables claiming a (resource, step): the paper's
// f_QUBO less its constant b/4 per row, (m - 1/2)^2 - 1/4 = m(m - 1). These weights are
// sufficient, not the smallest. Held as linear_v = d*_v - a, Q_uv = 2a [same AGV] + 2b per
// row u and v share, offset = a n.
//
// Ising form in dimod's convention: E(s) = offset + sum h_i s_i + sum_{i<j} J_ij s_i s_j,
// q = (1 + s) / 2, s in {-1, +1}.
#include <cstdint>
#include <string>
#include <vector>

#include "routing/problem.hpp"

namespace agvroute {

struct QuadraticTerm {
  int i, j;  // i < j
  double bias;
};

struct Qubo {
  std::vector<double> linear;
  std::vector<QuadraticTerm> quadratic;  // sorted by (i, j), unique
  double offset = 0;
  int num_vars() const { return static_cast<int>(linear.size()); }
  double energy(const std::vector<std::uint8_t>& x) const;
};

struct Ising {
  std::vector<double> h;
  std::vector<QuadraticTerm> J;
  double offset = 0;
  double energy(const std::vector<std::int8_t>& spins) const;
};

enum class PenaltyScheme { tight, legacy };
// "tight" or "legacy"; anything else is an InputError naming `flag`.
PenaltyScheme penalty_scheme(const std::string& name, const std::string& flag = "--penalties");
const char* penalty_scheme_name(PenaltyScheme scheme);

struct PenaltyWeights {
  double a = 0;  // one route per AGV
  double b = 0;  // no shared claims
};

// The weights of one conflict component under the tight scheme.
struct ComponentPenalty {
  std::vector<int> agvs;  // sorted, as conflict_components() gives them
  double bound = 0;       // U_C: an upper bound on the component's optimum relative to sum low_i
  PenaltyWeights weights;
};

struct QuboPenalties {
  PenaltyScheme scheme = PenaltyScheme::tight;
  std::vector<ComponentPenalty> components;  // tight: every conflict component, lone AGVs too
  PenaltyWeights legacy;                     // legacy: the whole problem's weights
};

// The legacy scheme's weights (one pair for the whole problem).
PenaltyWeights legacy_penalties(const RoutingProblem& problem);
// The tight scheme's per-component weights; U_C uses greedy_plan (solvers/greedy.hpp).
std::vector<ComponentPenalty> tight_penalties(const RoutingProblem& problem);
QuboPenalties qubo_penalties(const RoutingProblem& problem, PenaltyScheme scheme);

Qubo build_qubo(const RoutingProblem& problem, const QuboPenalties& penalties);
inline Qubo build_qubo(const RoutingProblem& problem, PenaltyScheme scheme = PenaltyScheme::tight) {
  return build_qubo(problem, qubo_penalties(problem, scheme));
}
// The legacy form with the given weights.
Qubo build_qubo(const RoutingProblem& problem, const PenaltyWeights& weights);
Ising to_ising(const Qubo& qubo);

// AGVs linked by sharing a claim row, as connected components (each a sorted AGV list).
std::vector<std::vector<int>> conflict_components(const RoutingProblem& problem);

}  // namespace agvroute
