#include "experiments/scale_bench.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include <fmt/format.h>

#include "control/controller.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute::experiments {

namespace {

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}
double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Times every plan() of the controller it wraps.
class TimedController final : public Controller {
 public:
  explicit TimedController(std::unique_ptr<Controller> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  std::string objective() const override { return inner_->objective(); }
  bool pursues_objective() const override { return inner_->pursues_objective(); }
  void start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup) override {
    inner_->start(plant, distances, setup);
  }
  PlannedMoves plan(const FleetSnapshot& fleet) override {
    const double cpu0 = cpu_ms(), wall0 = wall_ms();
    if (first_cpu < 0) first_cpu = cpu0;
    PlannedMoves moves = inner_->plan(fleet);
    const double cpu = cpu_ms() - cpu0, wall = wall_ms() - wall0;
    const double solve = wall > 0 ? std::min(cpu, moves.solve_ms * cpu / wall) : 0;
    solve_cpu += solve;
    candidates_cpu += cpu - solve;
    return moves;
  }
  double first_cpu = -1, solve_cpu = 0, candidates_cpu = 0;

 private:
  std::unique_ptr<Controller> inner_;
};

double baseline_of(const nlohmann::json& baseline, int nodes, const std::string& solver, int agvs) {
  if (!baseline.is_object() || baseline.value("nodes", -1) != nodes) return 0;
  for (const auto& row : baseline.value("rows", nlohmann::json::array()))
    if (row.value("solver", "") == solver && row.value("agvs", -1) == agvs) return row.value("period_ms", 0.0);
  return 0;
}

// Runs one case in a child process; its peak memory is the child's.
ScaleRow run_in_child(const Plant& plant, const std::string& solver, int agvs, const ScaleBenchConfig& config) {
  std::fflush(nullptr);
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("bench scale: pipe failed");
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("bench scale: fork failed");
  if (child == 0) {
    close(fds[0]);
    std::string text;
    try {
      const ScaleRow r = run_scale_case(plant, solver, agvs, config);
      text = fmt::format("ok {} {} {} {} {} {} {}\n", r.candidates_ms, r.solve_ms, r.simulate_ms, r.period_ms,
                         r.tasks_per_step, r.limit_hits, r.worst_gap);
    } catch (const std::exception& e) {
      text = std::string("error ") + e.what() + "\n";
    }
    if (write(fds[1], text.data(), text.size()) < 0) _exit(1);
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buffer[512];
  for (ssize_t got; (got = read(fds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, got);
  close(fds[0]);
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  ScaleRow row;
  row.solver = solver;
  row.agvs = agvs;
  if (text.rfind("ok ", 0) == 0) {
    row.ran = true;
    std::sscanf(text.c_str() + 3, "%lf %lf %lf %lf %lf %d %lf", &row.candidates_ms, &row.solve_ms, &row.simulate_ms,
                &row.period_ms, &row.tasks_per_step, &row.limit_hits, &row.worst_gap);
    row.peak_mb = usage.ru_maxrss / 1024.0;
  } else {
    row.note = text.empty() ? "the run died" : text.substr(0, text.find('\n'));
  }
  return row;
}

std::string ms(double value) { return value >= 100 ? fmt::format("{:.0f}", value) : fmt::format("{:.1f}", value); }

}  // namespace

ScaleRow run_scale_case(const Plant& plant, const std::string& solver, int agvs, const ScaleBenchConfig& config) {
  SimulationConfig sim = config.simulation;
  sim.agvs = agvs;
  sim.iterations = config.periods;
  TimedController controller(make_controller(solver, config.solver_options));
  double end_cpu = 0;
  const SimulationResult result = simulate(plant, controller, sim, [&](int, int, int) { end_cpu = cpu_ms(); });
  ScaleRow row;
  row.solver = solver;
  row.agvs = agvs;
  row.ran = true;
  const double periods = config.periods;
  row.candidates_ms = controller.candidates_cpu / periods;
  row.solve_ms = controller.solve_cpu / periods;
  row.period_ms = (end_cpu - controller.first_cpu) / periods;
  row.simulate_ms = std::max(0.0, row.period_ms - row.candidates_ms - row.solve_ms);
  row.tasks_per_step = result.completed_tasks / (periods * sim.candidates.horizon);
  row.limit_hits = result.limit_hits;
  row.worst_gap = result.worst_gap;
  return row;
}

std::vector<ScaleRow> run_scale_bench(const Plant& plant, const ScaleBenchConfig& config, std::FILE* out) {
  for (const std::string& solver : config.solvers) make_controller(solver, config.solver_options);  // checks names
  std::vector<ScaleRow> rows;
  fmt::print(out, "bench scale: {} ({} nodes, {} stations), {} periods of {} steps per run, seed {}, {} thread(s)\n\n",
             config.plant_label, plant.num_nodes(), plant.stations().size(), config.periods,
             config.simulation.candidates.horizon, config.simulation.seed, config.simulation.candidates.threads);
  fmt::print(out, "| solver | AGVs | candidates ms | solve ms | simulate ms | period ms | peak MB | tasks/step | "
                  "periods not proven optimal | vs baseline |\n");
  fmt::print(out, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::fflush(out);
  for (const std::string& solver : config.solvers) {
    double last_ms = 0;
    int last_agvs = 0;
    std::string skip;
    for (int agvs : config.fleets) {
      ScaleRow row;
      row.solver = solver;
      row.agvs = agvs;
      // The exact solver grows faster than linearly; the others about linearly.
      const double growth = last_agvs > 0 ? std::pow(double(agvs) / last_agvs, solver == "exact" ? 2.0 : 1.0) : 0;
      const double estimate_s = last_ms * growth * config.periods / 1e3;
      if (agvs >= plant.num_nodes()) {
        row.note = "more AGVs than nodes";
      } else if (!skip.empty()) {
        row.note = skip;
      } else if (estimate_s > config.budget_s) {
        skip = fmt::format("skipped: about {:.0f} CPU-s > budget {:.0f} s", estimate_s, config.budget_s);
        row.note = skip;
      } else {
        row = run_in_child(plant, solver, agvs, config);
        if (row.ran) last_ms = row.period_ms, last_agvs = agvs;
      }
      row.baseline_ms = baseline_of(config.baseline, plant.num_nodes(), solver, agvs);
      if (row.ran) {
        const std::string proven =
            solver != "exact" ? "-"
            : row.limit_hits == 0 ? "0"
                                  : fmt::format("{} (gap {:.2g})", row.limit_hits, row.worst_gap);
        fmt::print(out, "| {} | {} | {} | {} | {} | {} | {:.0f} | {:.2f} | {} | {} |\n", solver, agvs,
                   ms(row.candidates_ms), ms(row.solve_ms), ms(row.simulate_ms), ms(row.period_ms), row.peak_mb,
                   row.tasks_per_step, proven,
                   row.baseline_ms > 0 ? fmt::format("{:.3f}", row.period_ms / row.baseline_ms) : "-");
      } else {
        fmt::print(out, "| {} | {} | {} | | | | | | | {} |\n", solver, agvs, row.note,
                   row.baseline_ms > 0 ? fmt::format("(baseline {} ms)", ms(row.baseline_ms)) : "-");
      }
      std::fflush(out);
      rows.push_back(row);
    }
  }
  fmt::print(out, "\nvs baseline: this period's CPU over the stored baseline's (below 1 is faster).\n");
  if (!config.json_out.empty()) {
    nlohmann::json doc = {{"plant", config.plant_label}, {"nodes", plant.num_nodes()}, {"periods", config.periods},
                          {"seed", config.simulation.seed}, {"rows", nlohmann::json::array()}};
    for (const ScaleRow& r : rows) {
      nlohmann::json j = {{"solver", r.solver}, {"agvs", r.agvs}};
      if (r.ran) {
        j.update({{"candidates_ms", r.candidates_ms}, {"solve_ms", r.solve_ms}, {"simulate_ms", r.simulate_ms},
                  {"period_ms", r.period_ms}, {"peak_mb", r.peak_mb}, {"tasks_per_step", r.tasks_per_step},
                  {"limit_hits", r.limit_hits}, {"worst_gap", r.worst_gap}});
      } else {
        j["skipped"] = r.note;
      }
      doc["rows"].push_back(j);
    }
    write_text_file_atomically(config.json_out, doc.dump(2) + "\n");
  }
  return rows;
}

}  // namespace agvroute::experiments
