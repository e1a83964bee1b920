#include "solvers/exact.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <set>
#include <thread>

#include <coin/CbcModel.hpp>
#include <coin/CglClique.hpp>
#include <coin/CglProbing.hpp>
#include <coin/CoinPackedMatrix.hpp>
#include <coin/CoinPackedVector.hpp>
#include <coin/OsiClpSolverInterface.hpp>

#include "routing/dominated_routes.hpp"
#include "solvers/greedy.hpp"

namespace agvroute {

namespace {

using Clock = std::chrono::steady_clock;

double relative_gap(double objective, double bound) {
  return std::max(0.0, objective - bound) / std::max(1.0, std::abs(objective));
}

struct ComponentAnswer {
  ComponentReport report;
  std::vector<int> choice;  // route index per AGV of the component
};

// Solves the MILP restricted to the live routes of one component's AGVs, from `start` (a
// feasible route index per AGV of the component).
ComponentAnswer solve_component(const RoutingProblem& problem, const std::vector<char>& alive,
                                const std::vector<int>& agvs, const std::vector<int>& start_choice,
                                Clock::time_point deadline) {
  const auto began = Clock::now();
  ComponentAnswer answer;
  answer.choice = start_choice;
  answer.report.agvs = static_cast<int>(agvs.size());
  std::vector<int> column_of_var(problem.num_vars(), -1);
  std::vector<int> var_of_column;
  double trivial_bound = 0;
  for (int i : agvs) {
    double cheapest = INFINITY;
    for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v) {
      if (!alive[v]) continue;
      column_of_var[v] = static_cast<int>(var_of_column.size());
      var_of_column.push_back(v);
      cheapest = std::min(cheapest, problem.cost[v]);
    }
    trivial_bound += cheapest;
  }
  const int columns = static_cast<int>(var_of_column.size());
  CoinPackedMatrix matrix(false, 0, 0);
  matrix.setDimensions(0, columns);
  std::vector<double> row_low, row_up;
  for (int i : agvs) {
    CoinPackedVector row;
    for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v)
      if (alive[v]) row.insert(column_of_var[v], 1.0);
    matrix.appendRow(row);
    row_low.push_back(1);
    row_up.push_back(1);
  }
  std::set<std::vector<int>> seen;
  std::vector<int> live;
  for (const auto& vars : problem.claim_rows) {
    live.clear();
    for (int v : vars)
      if (column_of_var[v] >= 0) live.push_back(v);
    if (live.size() < 2 || !problem.spans_agvs(live) || !seen.insert(live).second) continue;
    CoinPackedVector row;
    for (int v : live) row.insert(column_of_var[v], 1.0);
    matrix.appendRow(row);
    row_low.push_back(-COIN_DBL_MAX);
    row_up.push_back(1);
  }
  answer.report.columns = columns;
  answer.report.rows = static_cast<int>(row_low.size());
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
  const double seconds = std::chrono::duration<double>(deadline - Clock::now()).count();
  model.setMaximumSeconds(std::max(seconds, 0.001));
  if (integral) model.setDblParam(CbcModel::CbcCutoffIncrement, 0.999);

  std::vector<double> start(columns, 0);
  double start_objective = 0;
  for (std::size_t k = 0; k < agvs.size(); ++k) {
    const int v = problem.group_begin[agvs[k]] + start_choice[k];
    start[column_of_var[v]] = 1;
    start_objective += problem.cost[v];
  }
  model.setBestSolution(start.data(), columns, start_objective, true);
  model.initialSolve();
  model.branchAndBound();
  const bool proven = model.isProvenOptimal();
  double value = start_objective;
  if (const double* best = model.bestSolution()) {
    std::vector<int> candidate(agvs.size(), -1);
    double candidate_value = 0;
    bool complete = true;
    for (std::size_t k = 0; k < agvs.size(); ++k) {
      const int i = agvs[k];
      for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v)
        if (column_of_var[v] >= 0 && best[column_of_var[v]] > 0.5) candidate[k] = v - problem.group_begin[i];
      if (candidate[k] < 0) complete = false;
      else candidate_value += problem.cost[problem.group_begin[i] + candidate[k]];
    }
    if (complete && candidate_value <= start_objective) {
      answer.choice = std::move(candidate);
      value = candidate_value;
    }
  }
  double bound = trivial_bound;
  if (!proven && std::isfinite(model.getBestPossibleObjValue())) bound = std::max(bound, model.getBestPossibleObjValue());
  // Cut short with a bound that already rules out anything better: integral costs cannot
  // improve by less than 1.
  const bool closed = proven || value <= bound + 1e-9 || (integral && std::ceil(bound - 1e-6) >= value);
  answer.report.proven = closed;
  answer.report.objective = value;
  answer.report.bound = closed ? value : std::min(bound, value);
  answer.report.gap = closed ? 0 : relative_gap(value, answer.report.bound);
  answer.report.seconds = std::chrono::duration<double>(Clock::now() - began).count();
  return answer;
}

}  // namespace

std::vector<char> undominated_routes(const RoutingProblem& problem) { return drop_dominated_routes(problem).alive; }

ExactResult solve_exact(const RoutingProblem& problem, const ExactOptions& options) {
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_limit_s));
  ExactResult result;
  const DominatedRoutes reduced = drop_dominated_routes(problem, options.presolve);
  result.removed_routes = static_cast<int>(reduced.drops.size());

  // The greedy plan, moved onto the live routes in the order they were dropped (each swap keeps
  // the plan feasible: every route of the plan was live when the swapped one was dropped).
  Assignment start = greedy_plan(problem);
  for (const auto& [dropped, kept] : reduced.drops) {
    const int i = problem.agv_of[dropped];
    if (problem.group_begin[i] + start[i] == dropped) start[i] = kept - problem.group_begin[i];
  }
  result.assignment = start;

  const auto components = live_components(problem, reduced.alive);
  std::vector<int> multi;  // components of two or more AGVs
  double singles = 0;
  for (int k = 0; k < static_cast<int>(components.size()); ++k) {
    const auto& component = components[k];
    if (component.size() > 1) {
      multi.push_back(k);
      continue;
    }
    const int i = component.front();
    int best = -1;
    for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v)
      if (reduced.alive[v] && (best < 0 || problem.cost[v] < problem.cost[best])) best = v;
    result.assignment[i] = best - problem.group_begin[i];
    singles += problem.cost[best];
  }
  // Largest first, so that the threads finish together.
  std::vector<int> schedule = multi;
  std::stable_sort(schedule.begin(), schedule.end(),
                   [&](int a, int b) { return components[a].size() > components[b].size(); });
  std::vector<ComponentAnswer> answers(components.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t n; (n = next++) < schedule.size();) {
      const auto& agvs = components[schedule[n]];
      std::vector<int> choice;
      for (int i : agvs) choice.push_back(start[i]);
      answers[schedule[n]] = solve_component(problem, reduced.alive, agvs, choice, deadline);
    }
  };
  const int workers = std::max(1, std::min<int>(options.threads, static_cast<int>(schedule.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();

  result.proven_optimal = true;
  double objective_sum = singles, bound_sum = singles;
  for (int k : multi) {
    const auto& answer = answers[k];
    for (std::size_t n = 0; n < components[k].size(); ++n) result.assignment[components[k][n]] = answer.choice[n];
    result.components.push_back(answer.report);
    objective_sum += answer.report.objective;
    bound_sum += answer.report.bound;
    if (!answer.report.proven) {
      result.proven_optimal = false;
      result.hit_limit = true;
      ++result.limited_components;
    }
  }
  result.objective = objective_sum;
  result.bound = result.proven_optimal ? objective_sum : bound_sum;
  result.gap = result.proven_optimal ? 0 : relative_gap(objective_sum, bound_sum);
  return result;
}

ExactResult solve_exact_cbc(const RoutingProblem& problem, double time_limit_s) {
  ExactOptions options;
  options.time_limit_s = time_limit_s;
  return solve_exact(problem, options);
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
