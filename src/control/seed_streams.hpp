#pragma once
// The independent random streams of a simulation, each derived from the run's seed with its
// own tag (util/rng.hpp, derive_seed), so that adding a stream never changes another's numbers.
// Changing a tag changes every recorded run (control/tests/golden_traces_test.cpp).
#include <cstdint>

namespace agvroute::seed_stream {

constexpr std::uint64_t start_nodes = 0x57a27;        // distinct start nodes
constexpr std::uint64_t task_base = 0x7a5c0000;       // + k: the k-th task of the endless list
constexpr std::uint64_t priority_ties = 0x9a10;       // the period controller's fixed tie-breakers
constexpr std::uint64_t pibt = 0x9b;                  // PIBT's own streams
constexpr std::uint64_t jam_rescue = 0x9e5c;          // the jam rescue's priority orders
constexpr std::uint64_t period_solve_base = 1000;     // + period: the solver's seed in that period
constexpr std::uint64_t faults = 0xfa17;              // delays and breakdowns (control/faults.hpp)
constexpr std::uint64_t people = 0xfa18;              // random "person in the aisle" windows

}  // namespace agvroute::seed_stream
