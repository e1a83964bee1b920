// `agvroute bench exact`: our exact solver against the CBC and GLPK command lines on the same
// periods, recorded from greedy runs at several fleet sizes and written as LP files.
#include <chrono>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "experiments/benchmarks.hpp"
#include "routing/qubo.hpp"
#include "solvers/exact.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"
#include "util/progress.hpp"

namespace agvroute::experiments {

namespace {

using Clock = std::chrono::steady_clock;

struct Run {
  double seconds = 0;
  bool ran = false;        // the program was found and ended normally
  bool optimal = false;    // it says it proved the optimum
  double objective = NAN;  // of its plan
};

std::string quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

bool have_program(const std::string& name) {
  return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0;
}

// cbc's solution file opens with "Optimal - objective value 123.00000000" (or "Stopped on time ...").
Run run_cbc(const std::string& lp, double limit_s) {
  const std::string solution = lp + ".cbc.sol";
  std::filesystem::remove(solution);
  const auto start = Clock::now();
  const int status = std::system(
      fmt::format("cbc {} sec {} solve solu {} > /dev/null 2>&1", quote(lp), limit_s, quote(solution)).c_str());
  Run run;
  run.seconds = since(start);
  std::ifstream in(solution);
  std::string first;
  if (status != 0 || !std::getline(in, first)) return run;
  run.ran = true;
  run.optimal = first.rfind("Optimal", 0) == 0;
  std::smatch m;
  if (std::regex_search(first, m, std::regex("objective value ([-0-9.eE+]+)"))) run.objective = std::stod(m[1]);
  return run;
}

// glpsol's report (-o) holds "Status:     INTEGER OPTIMAL" and "Objective:  obj = 123 (MINimum)".
Run run_glpk(const std::string& lp, double limit_s) {
  const std::string report = lp + ".glpk.txt";
  std::filesystem::remove(report);
  const auto start = Clock::now();
  const int status = std::system(fmt::format("glpsol --lp {} --tmlim {} -o {} > /dev/null 2>&1", quote(lp),
                                             std::max(1L, std::lround(limit_s)), quote(report))
                                     .c_str());
  Run run;
  run.seconds = since(start);
  if (status != 0 || !std::filesystem::exists(report)) return run;
  run.ran = true;
  const std::string text = read_text_file(report);
  run.optimal = text.find("INTEGER OPTIMAL") != std::string::npos;
  std::smatch m;
  if (std::regex_search(text, m, std::regex("Objective:\\s+\\S+ = ([-0-9.eE+]+)"))) run.objective = std::stod(m[1]);
  return run;
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(a)); }

}  // namespace

void run_exact_bench(const ExactBenchConfig& config, std::FILE* out) {
  if (config.fleets.empty()) fail_input("--agvs", "give at least one fleet size");
  for (int agvs : config.fleets)
    if (agvs > config.plant.num_nodes())
      fail_input("--agvs", fmt::format("{} AGVs do not fit on the plant's {} nodes", agvs, config.plant.num_nodes()));
  if (!config.dump_dir.empty()) std::filesystem::create_directories(config.dump_dir);
  const bool cbc = have_program("cbc"), glpk = have_program("glpsol");
  fmt::print(out, "{} ({} nodes), greedy runs of {} warm-up + {} periods per fleet, seed {}; limit {:g} s per "
                  "period for every solver, ours on {} thread(s){}\n\n",
             config.plant_name, config.plant.num_nodes(), config.warmup, config.periods, config.simulation.seed,
             config.time_limit_s, config.threads, config.presolve ? "" : ", no presolve");
  if (!cbc) fmt::print(out, "cbc not found on PATH: its columns are empty\n");
  if (!glpk) fmt::print(out, "glpsol not found on PATH (Debian package glpk-utils): its columns are empty\n");
  fmt::print(out, "| AGVs | periods | vars (mean) | components ≥ 2 AGVs (mean) | routes presolved away | ours s | "
                  "ours proven | CBC cli s | CBC proven | GLPK cli s | GLPK proven | same optimum | ours / CBC | "
                  "ours / GLPK |\n");
  fmt::print(out, "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::fflush(out);
  for (int agvs : config.fleets) {
    SimulationConfig sim = config.simulation;
    sim.agvs = agvs;
    sim.iterations = config.warmup + config.periods;
    const std::vector<RoutingProblem> problems = record_greedy_problems(config.plant, sim);
    double ours_s = 0, cbc_s = 0, glpk_s = 0, vars = 0, components = 0;
    int ours_proven = 0, cbc_proven = 0, glpk_proven = 0, agree = 0, compared = 0, removed = 0, used = 0;
    const auto tmp = config.dump_dir.empty() ? std::filesystem::temp_directory_path() : config.dump_dir;
    for (int k = config.warmup; k < static_cast<int>(problems.size()); ++k) {
      const RoutingProblem& p = problems[k];
      ++used;
      const std::string stem = (tmp / fmt::format("exact-bench-{}-{:06d}", agvs, k)).string();
      write_text_file_atomically(stem + ".lp", to_lp(p));
      if (!config.dump_dir.empty()) write_text_file_atomically(stem + ".json", p.to_json().dump() + "\n");
      const auto start = Clock::now();
      const ExactResult ours = solve_exact(p, {config.time_limit_s, config.threads, config.presolve});
      ours_s += since(start);
      ours_proven += ours.proven_optimal;
      vars += p.num_vars();
      components += static_cast<double>(ours.components.size());
      removed += ours.removed_routes;
      const double value = objective(p, ours.assignment);
      const Run c = cbc ? run_cbc(stem + ".lp", config.time_limit_s) : Run{};
      const Run g = glpk ? run_glpk(stem + ".lp", config.time_limit_s) : Run{};
      cbc_s += c.seconds;
      glpk_s += g.seconds;
      cbc_proven += c.optimal;
      glpk_proven += g.optimal;
      // Agreement: every program that proved its optimum found the same value as ours.
      bool all_same = ours.proven_optimal;
      for (const Run& r : {c, g})
        if (r.optimal) {
          ++compared;
          all_same &= same(r.objective, value);
        }
      agree += all_same;
      if (config.dump_dir.empty()) {
        std::filesystem::remove(stem + ".lp");
        std::filesystem::remove(stem + ".lp.cbc.sol");
        std::filesystem::remove(stem + ".lp.glpk.txt");
      }
    }
    const int n = std::max(used, 1);
    fmt::print(out, "| {} | {} | {:.0f} | {:.1f} | {} | {:.4f} | {}/{} | {} | {} | {} | {} | {}/{} | {} | {} |\n", agvs,
               used, vars / n, components / n, removed, ours_s, ours_proven, used,
               cbc ? fmt::format("{:.3f}", cbc_s) : "–", cbc ? fmt::format("{}/{}", cbc_proven, used) : "–",
               glpk ? fmt::format("{:.3f}", glpk_s) : "–", glpk ? fmt::format("{}/{}", glpk_proven, used) : "–", agree,
               used, cbc ? fmt::format("{:.3g}", ours_s / std::max(cbc_s, 1e-9)) : "–",
               glpk ? fmt::format("{:.3g}", ours_s / std::max(glpk_s, 1e-9)) : "–");
    std::fflush(out);
  }
  fmt::print(out, "\nTimes are wall-clock seconds summed over the periods, each program started once per period "
                  "(the command lines include reading the LP file). \"same optimum\": periods where ours is proven "
                  "and every command line that proved its optimum has the same objective.\n");
}

}  // namespace agvroute::experiments
