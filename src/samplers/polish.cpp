// One-hot-preserving descent (post-processing); see polish.hpp.
#include "samplers/polish.hpp"

#include <algorithm>
#include <set>
#include <vector>

namespace agvroute {

namespace {

constexpr double kTolerance = 1e-9;

// Two AGVs that share a claim, with the couplings between their routes (dense, |G_i| x |G_j|).
struct AgvPair {
  int i, j;
  std::vector<double> coupling;
};

std::vector<AgvPair> linked_pairs(const RoutingProblem& problem, const SparseQubo& qubo) {
  std::set<std::pair<int, int>> linked;
  for (int v = 0; v < problem.num_vars(); ++v)
    for (const auto& c : problem.conflicts[v]) {
      const int a = problem.agv_of[v], b = problem.agv_of[c.var];
      linked.insert({std::min(a, b), std::max(a, b)});
    }
  std::vector<AgvPair> pairs;
  for (const auto& [i, j] : linked) {
    const int bi = problem.group_begin[i], bj = problem.group_begin[j], nj = problem.group_size(j);
    AgvPair pair{i, j, std::vector<double>(static_cast<std::size_t>(problem.group_size(i)) * nj)};
    for (int u = bi; u < problem.group_begin[i + 1]; ++u)
      for (int e = qubo.row_begin[u]; e < qubo.row_begin[u + 1]; ++e)
        if (const int v = qubo.neighbor[e]; problem.agv_of[v] == j)
          pair.coupling[static_cast<std::size_t>(u - bi) * nj + (v - bj)] = qubo.coupling[e];
    pairs.push_back(std::move(pair));
  }
  return pairs;
}

class Descent {
 public:
  Descent(const RoutingProblem& problem, const SparseQubo& qubo, const std::vector<AgvPair>& pairs, std::uint8_t* x)
      : p_(problem), q_(qubo), pairs_(pairs), x_(x), field_(qubo.num_vars()) {
    qubo.fields(x, field_.data());
  }

  int run() {
    int moves = 0;
    for (;;) {
      moves += single_moves();
      const int pair_moves = pair_pass();
      if (pair_moves == 0) return moves;
      moves += pair_moves;
    }
  }

 private:
  void set(int v, bool on) {
    if (static_cast<bool>(x_[v]) == on) return;
    x_[v] = on ? 1 : 0;
    const double sign = on ? 1.0 : -1.0;
    for (int e = q_.row_begin[v]; e < q_.row_begin[v + 1]; ++e) field_[q_.neighbor[e]] += sign * q_.coupling[e];
  }
  // The AGV's route variable if exactly one is chosen, else -1; clears the group.
  int clear(int agv) {
    int current = -1, count = 0;
    for (int v = p_.group_begin[agv]; v < p_.group_begin[agv + 1]; ++v)
      if (x_[v]) current = v, ++count;
    for (int v = p_.group_begin[agv]; v < p_.group_begin[agv + 1]; ++v) set(v, false);
    return count == 1 ? current : -1;
  }

  // Re-routes one AGV at a time until no single re-route lowers the energy.
  int single_moves() {
    int moves = 0;
    for (bool changed = true; changed;) {
      changed = false;
      for (int i = 0; i < p_.num_agvs(); ++i) {
        const int current = clear(i);
        // With the group cleared, choosing route v alone changes the energy by field_v.
        int best = current;
        for (int v = p_.group_begin[i]; v < p_.group_begin[i + 1]; ++v)
          if (best < 0 || field_[v] < field_[best] - kTolerance) best = v;
        set(best, true);
        if (best != current) changed = true, ++moves;
      }
    }
    return moves;
  }

  // Re-routes two AGVs that share a claim at once, where that lowers the energy (single
  // moves cannot: each half alone collides). Starts from a one-hot state (after single_moves).
  int pair_pass() {
    int moves = 0;
    for (const AgvPair& pair : pairs_) {
      const int bi = p_.group_begin[pair.i], bj = p_.group_begin[pair.j], nj = p_.group_size(pair.j);
      const int ci = clear(pair.i), cj = clear(pair.j);
      auto change = [&](int u, int v) {
        return field_[u] + field_[v] + pair.coupling[static_cast<std::size_t>(u - bi) * nj + (v - bj)];
      };
      int best_u = ci, best_v = cj;
      double best = change(ci, cj);
      for (int u = bi; u < p_.group_begin[pair.i + 1]; ++u)
        for (int v = bj; v < p_.group_begin[pair.j + 1]; ++v)
          if (const double c = change(u, v); c < best - kTolerance) best = c, best_u = u, best_v = v;
      set(best_u, true);
      set(best_v, true);
      if (best_u != ci || best_v != cj) ++moves;
    }
    return moves;
  }

  const RoutingProblem& p_;
  const SparseQubo& q_;
  const std::vector<AgvPair>& pairs_;
  std::uint8_t* x_;
  std::vector<double> field_;
};

}  // namespace

int onehot_descent(const RoutingProblem& problem, const SparseQubo& qubo, std::uint8_t* x) {
  return Descent(problem, qubo, linked_pairs(problem, qubo), x).run();
}

void polish_sample_set(const RoutingProblem& problem, const Qubo& qubo, SampleSet& set) {
  const SparseQubo model(qubo);
  const std::vector<AgvPair> pairs = linked_pairs(problem, model);
  for (int row = 0; row < set.num_rows(); ++row) {
    std::uint8_t* x = set.samples.data() + static_cast<std::size_t>(row) * set.num_variables;
    Descent(problem, model, pairs, x).run();
    set.energies[row] = model.energy(x);
  }
  set.info["postprocess"] = "onehot-descent";
}

}  // namespace agvroute
