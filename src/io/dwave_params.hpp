#pragma once
// The D-Wave QPU call of Haba, Ohzeki & Tanaka (Sci. Rep. 2022) for one period's problem:
// reverse annealing from the greedy plan (solvers/greedy.hpp) with reversal distance r = 0.45,
// a 10 us pause and 13.3 us in all, or forward annealing for 20 us; 1000 reads.
//
// The reverse schedule is [[0, 1], [t1, 1 - r], [t1 + pause, 1 - r], [total, 1]] with equal
// ramps t1 = (total - pause) / 2. D-Wave's rules for a reverse schedule: it starts and ends
// at s = 1, times increase, s stays in [0, 1]; initial_state (one 0/1 value per variable of a
// QUBO) is required, and reinitialize_state = true restarts every read from it, as in the
// paper where every sample refines the greedy plan.
//
// Output (JSON, "agvroute-dwave-params/1"):
//   {"mode": "reverse", "Q": [[u, v, bias], ...] (u == v for linear terms), "offset": x,
//    "params": {"anneal_schedule": ..., "initial_state": {label: 0|1}, "reinitialize_state": true,
//               "num_reads": 1000}, ...}
// so that in Python:  Q = {(u, v): b for u, v, b in d["Q"]}
//                     EmbeddingComposite(DWaveSampler()).sample_qubo(Q, **d["params"])
#include <string>

#include <nlohmann/json.hpp>

#include "routing/problem.hpp"

namespace agvroute {

struct DWaveParamsOptions {
  std::string mode = "reverse";    // reverse | forward
  double reversal_distance = 0.45; // r
  double pause_us = 10;
  double total_us = 0;             // 0 = the paper's: 13.3 (reverse) or 20 (forward)
  int reads = 1000;
  std::string penalties = "tight";  // QUBO penalty weights (routing/qubo.hpp): tight | legacy
};

inline constexpr int kMaxDWaveReads = 10'000;       // D-Wave's num_reads range: 1..10000
inline constexpr double kMaxDWaveAnnealUs = 2000;   // Advantage's longest anneal (us)

// Throws InputError naming the flag (--mode, --reversal-distance, --pause-us, --anneal-us,
// --reads) when an option breaks D-Wave's rules; dwave_params calls it first.
void check_dwave_params_options(const DWaveParamsOptions& options);
// Throws InputError naming the flag (--mode, --reversal-distance, --pause-us, --anneal-us,
// --reads) when an option breaks D-Wave's rules.
nlohmann::json dwave_params(const RoutingProblem& problem, const DWaveParamsOptions& options);

}  // namespace agvroute
