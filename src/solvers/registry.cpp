// The solvers the controller and the command line can name, and what each one is.
#include <algorithm>
#include <functional>

#include <fmt/format.h>

#include "routing/qubo.hpp"
#include "solvers/annealers.hpp"
#include "solvers/exact.hpp"
#include "solvers/greedy.hpp"
#include "solvers/greedy_paper.hpp"
#include "solvers/solver.hpp"
#include "util/errors.hpp"

namespace agvroute {

namespace {

class GreedySolver final : public Solver {
 public:
  using Plan = Assignment (*)(const RoutingProblem&);
  GreedySolver(std::string name, Plan plan) : name_(std::move(name)), plan_(plan) {}
  std::string name() const override { return name_; }
  SolveOutcome solve(const RoutingProblem& problem, std::uint64_t) override {
    SolveOutcome outcome;
    outcome.assignment = plan_(problem);
    return outcome;
  }

 private:
  std::string name_;
  Plan plan_;
};

class ExactSolver final : public Solver {
 public:
  explicit ExactSolver(const SolverOptions& o) {
    options_.time_limit_s = o.time_limit_s;
    options_.threads = o.threads;
    options_.presolve = o.presolve != "false";
  }
  std::string name() const override { return "exact"; }
  SolveOutcome solve(const RoutingProblem& problem, std::uint64_t) override {
    ExactResult result = solve_exact(problem, options_);
    SolveOutcome outcome;
    outcome.assignment = std::move(result.assignment);
    outcome.proven_optimal = result.proven_optimal;
    outcome.hit_limit = result.hit_limit;
    outcome.gap = result.gap;
    if (result.hit_limit)
      outcome.note = fmt::format("time limit reached in {} of {} components: best incumbents used, gap {:.2g} %",
                                 result.limited_components, result.components.size(), 100 * result.gap);
    return outcome;
  }

 private:
  ExactOptions options_;
};

using Factory = std::function<std::unique_ptr<Solver>(const SolverInfo&, const SolverOptions&)>;

struct Entry {
  SolverInfo info;
  Factory make;
};

// The annealers' flags: every annealer reads the common ones, reverse ones the reverse ones.
std::vector<std::string> annealer_flags(SamplerKind sampler, bool reverse) {
  std::vector<std::string> flags{"--reads", "--threads", "--anneal-schedule", "--submission", "--presolve",
                                 "--postprocess", "--penalties"};
  if (sampler == SamplerKind::sqa)
    flags.insert(flags.end(), {"--sweeps-per-us", "--temperature-mk", "--trotter", "--worldline-kappa"});
  else
    flags.push_back("--sweeps");
  if (reverse) flags.insert(flags.end(), {"--reversal-distance", "--pause-us", "--no-reinitialize-state", "--reverse-start"});
  return flags;
}

Entry annealer(const std::string& name, SamplerKind sampler, bool reverse, bool by_components = false,
               const std::string& start = "greedy", bool presolve = false, int max_waits = 0) {
  SolverInfo info{name,     SolverKind::annealer, sampler, reverse, by_components, annealer_flags(sampler, reverse),
                  start,    presolve,             max_waits};
  return {info, [](const SolverInfo& i, const SolverOptions& o) { return make_annealer(i, o); }};
}

// Add a solver here: its entry says what it is and how to make it.
const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {{"greedy", SolverKind::heuristic, SamplerKind::none, false, false, {}},
       [](const SolverInfo&, const SolverOptions&) {
         return std::make_unique<GreedySolver>("greedy", [](const RoutingProblem& p) { return greedy_plan(p); });
       }},
      {{"greedy-literal", SolverKind::heuristic, SamplerKind::none, false, false, {}},
       [](const SolverInfo&, const SolverOptions&) {
         return std::make_unique<GreedySolver>(
             "greedy-literal", [](const RoutingProblem& p) { return greedy_plan(p, GreedyTieBreak::higher_index_yields); });
       }},
      {{"greedy-paper", SolverKind::heuristic, SamplerKind::none, false, false, {}},
       [](const SolverInfo&, const SolverOptions&) { return std::make_unique<GreedySolver>("greedy-paper", greedy_paper_plan); }},
      // Timed routes with one wait: more tasks than PIBT in 82 % of bench robustness's runs (76 %
      // without); docs/deadlocks.md, "Timed routes".
      {{"exact", SolverKind::exact, SamplerKind::none, false, false, {"--time-limit", "--threads", "--presolve"},
        "greedy", false, /*max_waits=*/1},
       [](const SolverInfo&, const SolverOptions& o) { return std::make_unique<ExactSolver>(o); }},
      annealer("sa", SamplerKind::sa, false),
      annealer("sa-reverse", SamplerKind::sa, true),
      // By components after the presolve: 4x faster than the whole problem at 2,000 AGVs and
      // closer to the optimum (docs/bench/scale.md, "sa-onehot by components after the presolve").
      // Timed routes with one wait, as exact (80 % of bench robustness's runs >= PIBT, 77 % without).
      annealer("sa-onehot", SamplerKind::sa_onehot, false, /*by_components=*/true, "greedy", /*presolve=*/true,
               /*max_waits=*/1),
      annealer("sa-onehot-reverse", SamplerKind::sa_onehot, true),
      annealer("sqa-forward", SamplerKind::sqa, false),
      // The presolve: 3x fewer fallbacks in bench robustness and the optimum in 100 % of bench
      // quality's periods (98.3 % without); docs/deadlocks.md, "Falling back by conflict components".
      annealer("sqa-reverse", SamplerKind::sqa, true, /*by_components=*/true, "greedy", /*presolve=*/true),
      annealer("sqa-reverse-greedy-paper", SamplerKind::sqa, true, /*by_components=*/true, "greedy-paper",
               /*presolve=*/true),
  };
  return table;
}

const Entry& entry(const std::string& name) {
  for (const Entry& e : entries())
    if (e.info.name == name) return e;
  std::string known;
  for (const auto& key : solver_names()) known += (known.empty() ? "" : ", ") + key;
  fail_input("--solver", "unknown solver \"" + name + "\" (known: " + known + ")");
}

}  // namespace

const std::vector<SolverInfo>& solver_registry() {
  static const std::vector<SolverInfo> infos = [] {
    std::vector<SolverInfo> list;
    for (const Entry& e : entries()) list.push_back(e.info);
    return list;
  }();
  return infos;
}

const SolverInfo& solver_info(const std::string& name) { return entry(name).info; }

std::unique_ptr<Solver> make_solver(const std::string& name, const SolverOptions& options) {
  const Entry& e = entry(name);
  return e.make(e.info, options);
}

std::vector<std::string> solver_names() {
  std::vector<std::string> names;
  for (const Entry& e : entries()) names.push_back(e.info.name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace agvroute
