#include "solvers/annealers.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "routing/qubo.hpp"
#include "samplers/components.hpp"
#include "samplers/onehot.hpp"
#include "samplers/polish.hpp"
#include "samplers/report.hpp"
#include "samplers/sa.hpp"
#include "samplers/sqa.hpp"
#include "solvers/greedy.hpp"
#include "solvers/reverse_start.hpp"
#include "util/errors.hpp"
#include "util/rng.hpp"

namespace agvroute {

namespace {

// Defaults where SolverOptions leaves 0 (docs/samplers.md gives the measurements behind them).
constexpr int kSaSweeps = 1000;
constexpr int kOnehotSweeps = 100;
constexpr double kSqaSweepsPerUs = 5;
constexpr int kSqaTrotterSlices = 16;
// More sweeps than this per read would only make a period run for hours.
constexpr int kMaxSweepsPerRead = 1'000'000;

// --anneal-schedule, checked for a reverse anneal (from an initial state) or a forward one.
AnnealSchedule schedule_option(const SolverOptions& options, bool reverse) {
  const auto doc = nlohmann::json::parse(options.anneal_schedule, nullptr, false);
  if (doc.is_discarded()) fail_input("--anneal-schedule", "not valid JSON: " + options.anneal_schedule);
  AnnealSchedule schedule = AnnealSchedule::from_json(doc, "--anneal-schedule");
  schedule.validate(reverse ? ScheduleKind::reverse : ScheduleKind::forward, "--anneal-schedule");
  return schedule;
}

void fill_common(SamplerRequest& request, const SolverOptions& options, std::uint64_t seed,
                 const std::optional<std::vector<std::uint8_t>>& initial) {
  request.num_reads = options.reads;
  request.seed = seed;
  request.threads = options.threads;
  request.reinitialize_state = options.reinitialize_state;
  if (initial) {
    request.initial_state = std::vector<int>(initial->begin(), initial->end());
    request.anneal_schedule = AnnealSchedule::reverse(options.reversal_distance, options.pause_us);
  }
  if (!options.anneal_schedule.empty()) request.anneal_schedule = schedule_option(options, initial.has_value());
}

class AnnealingSolver final : public Solver {
 public:
  AnnealingSolver(std::string name, const SolverOptions& options, const AnnealerSubmission& submission)
      : name_(std::move(name)), options_(options), submission_(submission) {}
  std::string name() const override { return name_; }
  SolveOutcome solve(const RoutingProblem& problem, std::uint64_t seed) override {
    AnnealerRun run = run_annealer(name_, problem, options_, seed, submission_);
    SolveOutcome outcome;
    if (!run.plan.empty()) {
      outcome.assignment = from_variables(problem, run.plan);
      outcome.energy = run.plan_energy;
    }
    outcome.samples = std::make_shared<const SampleSet>(std::move(run.samples));
    if (run.initial_state)
      outcome.initial_state = std::make_shared<const std::vector<std::uint8_t>>(std::move(*run.initial_state));
    return outcome;
  }

 private:
  std::string name_;
  SolverOptions options_;
  AnnealerSubmission submission_;
};

// The sampler a solver uses, on any QUBO of `problem` (the whole one or a component).
SampleSet sample_with(SamplerKind sampler, const RoutingProblem& problem, const Qubo& qubo,
                      const SolverOptions& options, std::uint64_t seed,
                      const std::optional<std::vector<std::uint8_t>>& initial) {
  if (sampler == SamplerKind::sqa) {
    SqaRequest request;
    fill_common(request, options, seed, initial);
    request.sweeps_per_us = options.sweeps_per_us > 0 ? options.sweeps_per_us : kSqaSweepsPerUs;
    request.trotter_slices = options.trotter_slices > 0 ? options.trotter_slices : kSqaTrotterSlices;
    request.temperature_mk = options.temperature_mk;
    request.worldline_kappa = options.worldline_kappa;
    return sample_sqa(qubo, request);
  }
  if (sampler == SamplerKind::sa_onehot) {
    OnehotRequest request;
    fill_common(request, options, seed, initial);
    request.sweeps = options.sweeps > 0 ? options.sweeps : kOnehotSweeps;
    return sample_onehot(problem, qubo, request);
  }
  SaRequest request;
  fill_common(request, options, seed, initial);
  request.sweeps = options.sweeps > 0 ? options.sweeps : kSaSweeps;
  return sample_sa(qubo, request);
}

}  // namespace

std::vector<std::string> annealer_names() {
  std::vector<std::string> names;
  for (const SolverInfo& info : solver_registry())
    if (info.kind == SolverKind::annealer) names.push_back(info.name);
  return names;
}

bool is_annealer(const std::string& name) {
  const auto names = annealer_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool is_reverse_annealer(const std::string& name) { return is_annealer(name) && solver_info(name).reverse; }

AnnealerSubmission default_submission(const std::string& name) {
  AnnealerSubmission submission;
  submission.by_components = is_annealer(name) && solver_info(name).by_components;
  submission.presolve = submission.by_components && solver_info(name).presolve;
  return submission;
}

AnnealerSubmission submission_for(const std::string& name, const SolverOptions& options) {
  AnnealerSubmission submission = default_submission(name);
  if (options.submission == "whole") {
    submission.by_components = false;
    submission.presolve = false;
  } else if (options.submission == "components" || options.submission == "components-relative") {
    submission.by_components = true;
    submission.relative_costs = options.submission == "components-relative";
    submission.presolve = is_annealer(name) && solver_info(name).presolve;
  } else if (!options.submission.empty()) {
    fail_input("--submission", "\"" + options.submission + "\" is not whole, components or components-relative");
  }
  if (options.presolve == "false") {
    submission.presolve = false;
  } else if (options.presolve == "true") {
    if (!submission.by_components)
      fail_input("--presolve", "drops routes of a problem sampled by components; this one is sampled whole "
                               "(add --submission components)");
    submission.presolve = true;
  } else if (!options.presolve.empty()) {
    fail_input("--presolve", "\"" + options.presolve + "\" is not true or false");
  }
  submission.polish = submission.polish || options.postprocess;
  return submission;
}

std::string describe(const AnnealerSubmission& s) {
  std::string text = !s.by_components ? "whole problem" : s.relative_costs ? "by components, relative costs" : "by components";
  if (s.by_components && s.presolve) text += ", dominated routes dropped";
  if (s.polish) text += ", + one-hot descent";
  return text;
}

AnnealerRun run_annealer(const std::string& name, const RoutingProblem& problem, const SolverOptions& options,
                         std::uint64_t seed, const AnnealerSubmission& submission) {
  if (!is_annealer(name)) fail_input("--solver", "\"" + name + "\" is not an annealing sampler");
  const SolverInfo& info = solver_info(name);
  AnnealerRun run;
  const PenaltyScheme penalties = penalty_scheme(options.penalties);
  const Qubo qubo = build_qubo(problem, penalties);
  if (info.reverse) {
    const std::string start = options.reverse_start.empty() ? info.start : options.reverse_start;
    // The heuristics' starts keep the period's seed (as before); a sampled start its own stream.
    const bool heuristic = start == "greedy" || start == "greedy-paper";
    run.initial_state = reverse_start_state(start, problem, qubo, options, options.reads,
                                            heuristic ? seed : derive_seed(seed, 0x5eed5a17));
  }
  if (submission.by_components) {
    if (!options.reinitialize_state)
      fail_input("--no-reinitialize-state", "chained reads need the whole problem, not one per component");
    if (options.reads < 1) fail_input("--reads", "must be at least 1");
    ComponentSampling sampling = sample_by_components(
        problem, qubo, options.reads, run.initial_state, seed, submission.relative_costs,
        [&](const ProblemComponent& component, const Qubo& part, const std::optional<std::vector<std::uint8_t>>& start,
            std::uint64_t part_seed, int threads) {
          SolverOptions component_options = options;
          component_options.threads = threads;
          SampleSet set = sample_with(info.sampler, component.problem, part, component_options, part_seed, start);
          if (submission.polish) polish_sample_set(component.problem, part, set);
          return set;
        },
        options.threads, penalties, submission.presolve);
    run.samples = std::move(sampling.samples);
    run.plan = std::move(sampling.best);
  } else {
    run.samples = sample_with(info.sampler, problem, qubo, options, seed, run.initial_state);
    if (submission.polish) polish_sample_set(problem, qubo, run.samples);
    run.plan = run.samples.sample(lowest_feasible_row(problem, run.samples));
  }
  run.plan_energy = qubo.energy(run.plan);
  run.samples.info["solver"] = name;
  run.samples.info["penalties"] = penalty_scheme_name(penalties);
  return run;
}

void check_annealer_options(const std::string& name, const SolverOptions& options,
                            const AnnealerSubmission& submission) {
  if (!is_annealer(name)) fail_input("--solver", "\"" + name + "\" is not an annealing sampler");
  if (options.reads < 1) fail_input("--reads", "must be at least 1");
  if (options.threads < 1) fail_input("--threads", "must be at least 1");
  penalty_scheme(options.penalties);
  const bool reverse = is_reverse_annealer(name);
  if (reverse && !options.reverse_start.empty()) check_reverse_start(options.reverse_start, "--reverse-start");
  if (submission.by_components && !options.reinitialize_state)
    fail_input("--no-reinitialize-state", "chained reads need the whole problem, not one per component");
  AnnealSchedule schedule = reverse ? AnnealSchedule::reverse(options.reversal_distance, options.pause_us)
                                    : AnnealSchedule::forward();
  std::string where = reverse ? "--reversal-distance/--pause-us" : "--anneal-schedule";
  if (!options.anneal_schedule.empty()) {
    const auto doc = nlohmann::json::parse(options.anneal_schedule, nullptr, false);
    if (doc.is_discarded()) fail_input("--anneal-schedule", "not valid JSON: " + options.anneal_schedule);
    schedule = AnnealSchedule::from_json(doc, "--anneal-schedule");
    where = "--anneal-schedule";
  }
  schedule.validate(reverse ? ScheduleKind::reverse : ScheduleKind::forward, where);
  if (solver_info(name).sampler == SamplerKind::sqa) {
    const double per_us = options.sweeps_per_us > 0 ? options.sweeps_per_us : kSqaSweepsPerUs;
    const double sweeps = schedule.total_us() * per_us;
    if (!(sweeps <= kMaxSweepsPerRead))
      fail_input(options.sweeps_per_us > 0 ? "--sweeps-per-us" : "--anneal-schedule",
                 fmt::format("{:g} sweeps per read ({:g} us x {:g} sweeps/us) is more than the limit of {}",
                             sweeps, schedule.total_us(), per_us, kMaxSweepsPerRead));
  }
}

std::unique_ptr<Solver> make_annealer(const SolverInfo& info, const SolverOptions& options) {
  if (info.kind != SolverKind::annealer) fail_input("--solver", "\"" + info.name + "\" is not an annealing sampler");
  const AnnealerSubmission submission = submission_for(info.name, options);
  check_annealer_options(info.name, options, submission);
  return std::make_unique<AnnealingSolver>(info.name, options, submission);
}

}  // namespace agvroute
