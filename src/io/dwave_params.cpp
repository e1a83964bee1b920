#include "io/dwave_params.hpp"

#include <cmath>

#include <fmt/format.h>

#include "io/qubo_formats.hpp"
#include "routing/qubo.hpp"
#include "samplers/schedule.hpp"
#include "solvers/greedy.hpp"
#include "util/errors.hpp"

namespace agvroute {

using nlohmann::json;

namespace {
// Whole nanoseconds: the QPU takes times in microseconds, and 13.3 - 10 is not exact in binary.
double microseconds(double t) { return std::round(t * 1000) / 1000; }
double total_of(const DWaveParamsOptions& options) {
  return options.total_us != 0 ? options.total_us : (options.mode == "reverse" ? 13.3 : 20.0);  // NaN stays NaN
}
}  // namespace

void check_dwave_params_options(const DWaveParamsOptions& options) {
  const bool reverse = options.mode == "reverse";
  if (!reverse && options.mode != "forward")
    fail_input("--mode", "must be reverse or forward, got \"" + options.mode + "\"");
  if (options.reads < 1 || options.reads > kMaxDWaveReads)
    fail_input("--reads", fmt::format("must be from 1 to {} (D-Wave's num_reads), got {}", kMaxDWaveReads, options.reads));
  const double total = total_of(options);
  if (!std::isfinite(total) || !(total > 0) || total > kMaxDWaveAnnealUs)
    fail_input("--anneal-us", fmt::format("must be a finite number of microseconds > 0 and <= {:g}, got {:g}",
                                          kMaxDWaveAnnealUs, total));
  if (!reverse) return;
  const double r = options.reversal_distance;
  if (!(r > 0 && r < 1)) fail_input("--reversal-distance", fmt::format("must lie strictly between 0 and 1, got {:g}", r));
  if (!(options.pause_us >= 0) || !std::isfinite(options.pause_us))
    fail_input("--pause-us", fmt::format("must be a finite number >= 0, got {:g}", options.pause_us));
  if (options.pause_us > 0 && options.pause_us < 0.001)
    fail_input("--pause-us", fmt::format("must be 0 (no pause) or at least 0.001 us (1 ns), got {:g}", options.pause_us));
  // Each ramp must last at least a nanosecond, or the schedule would repeat a time.
  if (!(microseconds((total - options.pause_us) / 2) >= 0.001))
    fail_input("--anneal-us", fmt::format("the total anneal ({:g} us) must be longer than the pause ({:g} us) by at "
                                          "least 2 ns (one ramp down, one up)",
                                          total, options.pause_us));
}

json dwave_params(const RoutingProblem& problem, const DWaveParamsOptions& options) {
  check_dwave_params_options(options);
  const bool reverse = options.mode == "reverse";
  const double total = total_of(options);

  const Qubo qubo = build_qubo(problem, penalty_scheme(options.penalties));
  const std::vector<std::string> labels = variable_labels(problem);
  json q = json::array();
  for (int v = 0; v < qubo.num_vars(); ++v) q.push_back({labels[v], labels[v], qubo.linear[v]});
  for (const auto& t : qubo.quadratic) q.push_back({labels[t.i], labels[t.j], t.bias});

  json params = json::object();
  json doc = {{"format", "agvroute-dwave-params/1"}, {"mode", options.mode}};
  if (reverse) {
    const double r = options.reversal_distance;
    const double ramp = microseconds((total - options.pause_us) / 2);
    std::vector<SchedulePoint> points = {{0.0, 1.0}, {ramp, 1 - r}};
    if (microseconds(ramp + options.pause_us) > ramp) points.push_back({microseconds(ramp + options.pause_us), 1 - r});
    points.push_back({total, 1.0});  // no repeated time: the QPU refuses one
    const AnnealSchedule schedule(std::move(points));
    schedule.validate(ScheduleKind::reverse, "--anneal-us");
    params["anneal_schedule"] = schedule.to_json();
    const auto x = to_variables(problem, greedy_plan(problem));
    json state = json::object();
    for (int v = 0; v < problem.num_vars(); ++v) state[labels[v]] = static_cast<int>(x[v]);
    params["initial_state"] = state;
    params["reinitialize_state"] = true;
  } else {
    params["annealing_time"] = total;
  }
  params["num_reads"] = options.reads;

  doc["Q"] = q;
  doc["offset"] = qubo.offset;
  doc["params"] = params;
  doc["python"] =
      "Q = {(u, v): b for u, v, b in d['Q']}; "
      "sampleset = EmbeddingComposite(DWaveSampler()).sample_qubo(Q, **d['params'])";
  doc["note"] =
      "energies returned by sample_qubo omit 'offset'; add it to compare with agvroute's QUBO energy, which equals "
      "the plan's objective for a feasible sample";
  return doc;
}

}  // namespace agvroute
