#pragma once
// Mean-field solutions of a QUBO, as an initial state for reverse annealing (the Discussion of
// Haba, Ohzeki & Tanaka 2022 names mean-field approximations as the next initial solver).
// On the Ising form E = sum_i h_i s_i + sum_{i<j} J_ij s_i s_j (routing/qubo.hpp, to_ising),
// magnetisations m_i = <s_i> at inverse temperature beta solve
//   naive mean field:  m_i = tanh(-beta (h_i + sum_j J_ij m_j))
//   TAP:               m_i = tanh(-beta (h_i + sum_j J_ij m_j) - beta^2 m_i sum_j J_ij^2 (1 - m_j^2))
// (Thouless, Anderson & Palmer, Phil. Mag. 35, 593, 1977; both are the first and second order
// of Plefka's expansion, J. Phys. A 15, 1971, 1982). The equations are iterated in place
// (one variable after the other, damped) while beta grows geometrically from
// 0.1 / scale to 10 / scale, scale = max_i (|h_i| + sum_j |J_ij|): deterministic annealing.
// The start is m_i = +-0.01 from the seed (to break the symmetry); nothing else is random.
// Limits (measured, tests/freeze_out_test.cpp): where the one-hot penalty couples a group's
// variables much more strongly than the costs differ, TAP's reaction term is no small
// correction and its fixed point need not be one-hot; callers round per AGV (the route of
// largest m_i) where they need a valid plan.
//
// How to call:
//   MeanFieldRequest request;  request.tap = true;  request.seed = 7;
//   MeanFieldResult mf = solve_mean_field(qubo, request);
//   mf.x (0/1: m_i > 0), mf.magnetization (m_i in [-1, 1]), mf.energy (QUBO energy of x)
#include <cstdint>
#include <vector>

#include "routing/qubo.hpp"

namespace agvroute {

struct MeanFieldRequest {
  bool tap = false;        // add the Onsager reaction term
  int beta_steps = 100;    // values of beta, geometric from 0.1 / scale to 10 / scale
  int sweeps_per_beta = 5; // in-place passes over the variables at each beta
  double damping = 0.5;    // m_i <- damping m_i + (1 - damping) tanh(...)
  std::uint64_t seed = 1;
};

struct MeanFieldResult {
  std::vector<double> magnetization;
  std::vector<std::uint8_t> x;
  double energy = 0;
};

MeanFieldResult solve_mean_field(const Qubo& qubo, const MeanFieldRequest& request);

}  // namespace agvroute
