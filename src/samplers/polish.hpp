#pragma once
// Post-processing of samples (classical, after the anneal; not part of the QPU emulation):
// a one-hot-preserving descent, the routing counterpart of Ocean's steepest-descent
// post-processing (dwave-greedy) in which a move re-routes AGVs instead of flipping one qubit.
//  1. Single moves: AGV by AGV in order, the AGV's group is set to the route of lowest energy
//     given all the other variables (its current route is kept on ties, so the descent cannot
//     cycle); passes repeat until one changes nothing.
//  2. Pair moves: for every two AGVs that share a claim, both are set to the best pair of
//     routes given the rest (the current pair kept on ties). A collision that needs both to
//     give way at once cannot be undone by single moves, each half alone collides.
//  Repeat 1-2 until a pair pass changes nothing.
// Every move strictly lowers the QUBO energy, so it ends; the result is one-hot and a local
// minimum under re-routing one AGV or two conflicting AGVs. A sample that is not one-hot (no
// route or several in a group) is made one-hot in the first pass (the cheapest completion,
// which can cost energy: a row without a route pays no route cost). Deterministic.
//
// How to call:
//   onehot_descent(problem, SparseQubo(qubo), x.data());      // one 0/1 sample in place
//   polish_sample_set(problem, qubo, set);                     // every row, energies recomputed
#include <cstdint>

#include "routing/problem.hpp"
#include "routing/qubo.hpp"
#include "samplers/sample_set.hpp"
#include "samplers/sparse_model.hpp"

namespace agvroute {

// Returns the number of re-route moves made.
int onehot_descent(const RoutingProblem& problem, const SparseQubo& qubo, std::uint8_t* x);
void polish_sample_set(const RoutingProblem& problem, const Qubo& qubo, SampleSet& set);

}  // namespace agvroute
