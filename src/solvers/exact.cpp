#include "solvers/exact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include <coin/CbcModel.hpp>
#include <coin/CglClique.hpp>
#include <coin/CglProbing.hpp>
#include <coin/CoinPackedMatrix.hpp>
#include <coin/CoinPackedVector.hpp>
#include <coin/OsiClpSolverInterface.hpp>

#include "routing/qubo.hpp"
#include "solvers/greedy.hpp"

namespace agvroute {

namespace {

using Clock = std::chrono::steady_clock;

// Solves the MILP restricted to the AGVs of one conflict component. `plan` holds the greedy
// start on entry and the answer on exit.
bool solve_component(const RoutingProblem& problem, const std::vector<int>& agvs, double seconds,
                     Assignment& plan, bool& hit_limit) {
  std::vector<int> column_of_var(problem.num_vars(), -1);
  std::vector<int> var_of_column;
  for (int i : agvs)
    for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v) {
      column_of_var[v] = static_cast<int>(var_of_column.size());
      var_of_column.push_back(v);
    }
  const int columns = static_cast<int>(var_of_column.size());
  CoinPackedMatrix matrix(false, 0, 0);
  matrix.setDimensions(0, columns);
  std::vector<double> row_low, row_up;
  for (int i : agvs) {
    CoinPackedVector row;
    for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v) row.insert(column_of_var[v], 1.0);
    matrix.appendRow(row);
    row_low.push_back(1);
    row_up.push_back(1);
  }
  std::set<std::vector<int>> seen;
  for (const auto& vars : problem.claim_rows) {
    if (column_of_var[vars.front()] < 0) continue;
    const bool two_agvs = problem.spans_agvs(vars);
    if (!two_agvs || !seen.insert(vars).second) continue;
    CoinPackedVector row;
    for (int v : vars) row.insert(column_of_var[v], 1.0);
    matrix.appendRow(row);
    row_low.push_back(-COIN_DBL_MAX);
    row_up.push_back(1);
  }
  std::vector<double> col_low(columns, 0), col_up(columns, 1), objective(columns);
  bool integral = true;
  for (int c = 0; c < columns; ++c) {
    objective[c] = problem.cost[var_of_column[c]];
    integral &= std::floor(objective[c]) == objective[c];
  }
  OsiClpSolverInterface lp;
  lp.messageHandler()->setLogLevel(0);
  lp.loadProblem(matrix, col_low.data(), col_up.data(), objective.data(), row_low.data(), row_up.data());
  for (int c = 0; c < columns; ++c) lp.setInteger(c);
  lp.setHintParam(OsiDoReducePrint, true, OsiHintTry);

  CbcModel model(lp);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  CglProbing probing;
  probing.setUsingObjective(true);
  probing.setMaxPass(1);
  probing.setMaxProbe(20);
  probing.setMaxLook(20);
  CglClique clique;
  clique.setStarCliqueReport(false);
  clique.setRowCliqueReport(false);
  model.addCutGenerator(&probing, -1, "Probing");
  model.addCutGenerator(&clique, -1, "Clique");
  model.setMaximumSeconds(std::max(seconds, 0.001));
  if (integral) model.setDblParam(CbcModel::CbcCutoffIncrement, 0.999);

  std::vector<double> start(columns, 0);
  double start_objective = 0;
  for (int i : agvs) {
    const int v = problem.group_begin[i] + plan[i];
    start[column_of_var[v]] = 1;
    start_objective += problem.cost[v];
  }
  model.setBestSolution(start.data(), columns, start_objective, true);
  model.initialSolve();
  model.branchAndBound();
  const bool proven = model.isProvenOptimal();
  if (!proven) hit_limit = true;
  if (const double* best = model.bestSolution()) {
    Assignment candidate = plan;
    for (int i : agvs) {
      int chosen = -1;
      for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v)
        if (best[column_of_var[v]] > 0.5) chosen = v - problem.group_begin[i];
      if (chosen < 0) return false;  // keep the greedy start for this component
      candidate[i] = chosen;
    }
    plan = std::move(candidate);
  }
  return proven;
}

}  // namespace

ExactResult solve_exact_cbc(const RoutingProblem& problem, double time_limit_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(time_limit_s);
  ExactResult result;
  result.assignment = greedy_plan(problem);
  result.proven_optimal = true;
  for (const auto& component : conflict_components(problem)) {
    if (component.size() == 1) {
      const int i = component.front();
      const auto begin = problem.cost.begin() + problem.group_begin[i];
      const auto end = problem.cost.begin() + problem.group_begin[i + 1];
      result.assignment[i] = static_cast<int>(std::min_element(begin, end) - begin);
      continue;
    }
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (!solve_component(problem, component, left, result.assignment, result.hit_limit))
      result.proven_optimal = false;
  }
  return result;
}

std::optional<Assignment> enumerate_optimum(const RoutingProblem& problem, long long max_assignments) {
  long long total = 1;
  for (int i = 0; i < problem.num_agvs(); ++i) {
    total *= problem.group_size(i);
    if (total > max_assignments) return std::nullopt;
  }
  Assignment current(problem.num_agvs(), 0), best;
  double best_objective = 0;
  for (long long k = 0; k < total; ++k) {
    long long rest = k;
    for (int i = 0; i < problem.num_agvs(); ++i) {
      current[i] = static_cast<int>(rest % problem.group_size(i));
      rest /= problem.group_size(i);
    }
    if (!is_feasible(problem, current)) continue;
    const double value = objective(problem, current);
    if (best.empty() || value < best_objective) {
      best = current;
      best_objective = value;
    }
  }
  return best;
}

}  // namespace agvroute
