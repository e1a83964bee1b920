#pragma once
// Simulated quantum annealing: path-integral Monte Carlo of the transverse-field Ising model
// (Suzuki 1976; Martonak, Santoro & Tosatti 2002) with D-Wave's Hamiltonian and schedule,
//   H(s) = -A(s)/2 sum_i sx_i + B(s)/2 (sum_i h_i sz_i + sum_{i<j} J_ij sz_i sz_j),
// A, B of Advantage_system4.1 in GHz, at a physical temperature T (default 12 mK).
//
// Trotter decomposition into P slices at beta = h / (k_B T) (k_B / h = 20.8366 GHz/K):
//   -ln W = sum_k (beta/P) B/2 E_cl(s_k) - J_perp sum_{k,i} s_{i,k} s_{i,k+1},
//   J_perp = 1/2 ln coth(beta A / (2 P)),  slices periodic in imaginary time.
// Moves: every sweep makes one Metropolis attempt per (spin, slice), then one attempt per
// spin to flip its whole worldline (all P slices at once: the kinetic term is unchanged, the
// cost is the classical one at beta B/2). Local moves alone freeze where A is small, i.e.
// near s = 1 in a reverse anneal; the worldline moves keep the state able to change there.
// A qubit can only change through its transverse field, and the rate at which the bath
// flips it scales with its transverse field, so each worldline flip is attempted with
// probability min(1, kappa (beta A(s) / 2)^2). This is a fitted freeze-out model, not a
// derivation: the A^2 scaling is a plausible choice (an incoherent rate ~ Gamma^2, Gamma = A/2),
// kappa (default 1) and sweeps_per_us are free constants that together set where a reverse
// anneal switches from returning its start to leaving it (`agvroute experiment
// calibrate-freeze-out` fits them to the paper's calibration). With kappa = 1: 1 early in a
// forward anneal, ~0.016 at the paper's s = 0.55, ~1e-17 at s = 0.99. kappa = 0: local moves
// only (OpenJij's SQA), which freeze a reverse anneal wherever A is small.
//
// Scaling (D-Wave auto_scale): the QUBO becomes an Ising model (dimod convention) and h, J are
// divided by max(max|h| / 4, max|J| / 1) so that h in [-4, 4], J in [-1, 1].
// Time: `sweeps_per_us` Monte-Carlo sweeps per schedule microsecond, at least one sweep;
// sweep k of N = round(T sweeps_per_us) runs at t = (k + 1/2) T / N.
// Forward anneals start every slice from independent random spins (s = 0 is the uniform
// superposition); reverse anneals start every slice in the initial state.
// The sample of a read is slice 0 at the end (a measurement), energies are QUBO energies.
//
// How to call:
//   SqaRequest request;  request.num_reads = 1000;  request.seed = 3;
//   SampleSet forward = sample_sqa(qubo, request);                 // [[0,0],[20,1]]
//   request.initial_state = greedy_x;                              // 0/1 ints
//   request.anneal_schedule = AnnealSchedule::reverse(0.45, 10);   // also the default
//   SampleSet reverse = sample_sqa(qubo, request);
//   reverse.timing.qpu_anneal_time_per_sample_us == 13.3
#include "routing/qubo.hpp"
#include "samplers/sa.hpp"
#include "samplers/sample_set.hpp"
#include "samplers/sampler_common.hpp"

namespace agvroute {

struct SqaRequest : SamplerRequest {
  int trotter_slices = 16;       // P
  double temperature_mk = 12;    // physical temperature
  double sweeps_per_us = 5;      // Monte-Carlo sweeps per schedule microsecond
  bool worldline_moves = true;
  double worldline_kappa = 1;    // kappa: worldline attempts at min(1, kappa (beta A / 2)^2); 0 = none
  bool auto_scale = true;
  const AnnealingFunctions* functions = nullptr;  // nullptr: Advantage_system4.1
};

constexpr double kBoltzmannGhzPerKelvin = 20.8366;  // k_B / h

SampleSet sample_sqa(const Qubo& qubo, const SqaRequest& request);
// The scale D-Wave's auto_scale divides by.
double auto_scale_factor(const Ising& ising);
// For tests: local and worldline sweeps from random slices; the largest gap between the
// cached local fields and a recompute after any sweep of either kind (energy left 0).
BookkeepingError sqa_self_check(const Qubo& qubo, std::uint64_t seed, int sweeps, int slices);

}  // namespace agvroute
