// `agvroute bench robustness`: every solver on generated plants of every family
// (plant/generate.hpp), the repo's plants and imported maps, several fleet sizes each, judged
// against PIBT on the same plant, fleet, start nodes and task list.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string_view>

#include <fmt/format.h>

#include "experiments/benchmarks.hpp"
#include "plant/generate.hpp"
#include "util/files.hpp"
#include "util/progress.hpp"
#include "util/rng.hpp"
#include "util/statistics.hpp"

namespace agvroute {
namespace embedded {
extern const std::string_view warehouse_two_way_plant_json;
extern const std::string_view mixed_plant_json;
}  // namespace embedded

namespace experiments {

namespace {

// Two fleets per plant: light (6 % of the nodes) and heavy (14 %), at least 2 and 3 AGVs, at
// most 40 (large imported maps).
std::vector<int> fleet_sizes(const Plant& plant, bool quick) {
  const int n = plant.num_nodes();
  const int light = std::clamp(static_cast<int>(std::lround(0.06 * n)), 2, 40);
  const int heavy = std::clamp(static_cast<int>(std::lround(0.14 * n)), 3, 40);
  if (quick) return {heavy};
  if (light == heavy) return {heavy};
  return {light, heavy};
}

struct Size {
  int width, height;
};

// Per family: the sizes the benchmark generates (small, larger).
const std::map<std::string, std::vector<Size>>& family_sizes() {
  static const std::map<std::string, std::vector<Size>> table = {
      {"grid", {{4, 3}, {6, 5}}},    {"aisles", {{5, 6}, {8, 8}}},   {"fishbone", {{4, 3}, {6, 4}}},
      {"sorting", {{4, 4}, {6, 6}}}, {"random", {{4, 4}, {6, 5}}},   {"kiva", {{1, 2}, {2, 2}}},
  };
  return table;
}

// The reference every run is compared with: PIBT on the same plant, fleet and tasks.
constexpr const char* kBaseline = "pibt";

struct RunRow {
  std::string plant, family, solver;
  int agvs = 0;
  SimulationResult result;
  double detour = 0;  // steps taken over the shortest way, summed over the goals reached (lifelong_stats)
};

struct Tally {
  int runs = 0, stalled = 0, worst_stall = 0, unresolved_runs = 0, unresolved = 0, oldest_open = 0, collisions = 0, fallbacks = 0;
  int vs_pibt = 0, at_least_pibt = 0, pibt_ok = 0, near_pibt_ok = 0, worst_no_progress = 0;
  std::vector<double> ratios;
  long tasks = 0;
};

std::string share(int part, int whole) {
  if (whole == 0) return "–";
  return fmt::format("{}/{} ({:.0f} %)", part, whole, 100.0 * part / whole);
}

}  // namespace

std::vector<RobustnessPlant> robustness_plants(int seeds, bool quick, const std::vector<std::string>& families) {
  auto wanted = [&](const std::string& family) {
    return families.empty() || std::find(families.begin(), families.end(), family) != families.end();
  };
  std::vector<RobustnessPlant> plants;
  for (const std::string& family : plant_families()) {
    if (!wanted(family)) continue;
    const std::vector<Size>& sizes = family_sizes().at(family);
    for (std::size_t k = 0; k < sizes.size(); ++k) {
      for (int seed = 1; seed <= seeds; ++seed) {
        GenerateOptions o;
        o.family = family;
        o.seed = static_cast<std::uint64_t>(seed);
        o.width = sizes[k].width;
        o.height = sizes[k].height;
        if (family == "aisles") o.ring_two_way = seed % 2 == 0;
        if (family == "random") o.one_way_share = std::array{0.3, 0.5, 0.7}[(seed - 1) % 3];
        const nlohmann::json doc = generate_plant(o);
        RobustnessPlant p{fmt::format("{}-{}x{}-s{}", family, o.width, o.height, seed), family,
                          Plant::from_json(doc, doc["name"].get<std::string>()), {}};
        p.fleets = fleet_sizes(p.plant, quick);
        if (!seed_draws_layout(family)) p.task_stream = static_cast<std::uint64_t>(seed - 1);
        plants.push_back(std::move(p));
        if (quick) break;  // one seed per size
      }
    }
  }
  if (!wanted("repo")) return plants;
  auto repo = [&](const std::string& name, Plant plant) {
    RobustnessPlant p{name, "repo", std::move(plant), {}};
    p.fleets = fleet_sizes(p.plant, quick);
    plants.push_back(std::move(p));
  };
  repo("default", Plant::default_plant());
  repo("warehouse-two-way", Plant::from_json(nlohmann::json::parse(embedded::warehouse_two_way_plant_json),
                                             "plants/warehouse-two-way.json"));
  repo("mixed", Plant::from_json(nlohmann::json::parse(embedded::mixed_plant_json), "plants/mixed.json"));
  return plants;
}

RobustnessPlant robustness_map(const std::string& name, Plant plant, bool quick) {
  RobustnessPlant p{name, "map", std::move(plant), {}};
  p.fleets = fleet_sizes(p.plant, quick);
  return p;
}

void run_robustness_bench(const RobustnessBenchConfig& config, std::FILE* out) {
  std::vector<std::string> solvers = config.solvers;
  if (solvers.empty()) solvers = {"greedy", "exact", "sa-onehot", "sqa-reverse", "pibt"};
  std::vector<std::string> to_run = solvers;
  if (std::find(to_run.begin(), to_run.end(), kBaseline) == to_run.end()) to_run.push_back(kBaseline);  // the reference
  for (const std::string& name : to_run) make_controller(name, config.solver_options);  // unknown names fail here

  int total = 0;
  for (const RobustnessPlant& p : config.plants) total += static_cast<int>(p.fleets.size() * to_run.size());
  fmt::print(out,
             "{} plants, {} runs per solver, {} periods of {} steps (then up to {} more while a deadlock they detected "
             "is open; tasks and stalls count the {} periods), task seed {} (kiva: a stream derived from it per seed), annealers {} reads per period\n\n",
             config.plants.size(), total / static_cast<int>(to_run.size()), config.simulation.iterations,
             config.simulation.candidates.horizon, config.simulation.settle_periods, config.simulation.iterations,
             config.simulation.seed, config.solver_options.reads);

  std::vector<RunRow> rows;
  {
    ProgressBar bar("bench robustness", total);
    int done = 0;
    for (const RobustnessPlant& p : config.plants) {
      const DistanceTable distances(p.plant);
      for (int agvs : p.fleets) {
        for (const std::string& name : to_run) {
          auto controller = make_controller(name, config.solver_options);
          SimulationConfig run = config.simulation;
          run.agvs = agvs;
          if (p.task_stream > 0) run.seed = derive_seed(run.seed, p.task_stream);
          RunRow row{p.name, p.family, name, agvs, simulate(p.plant, *controller, run)};
          row.detour = lifelong_stats(p.plant, distances, row.result, run.iterations * run.candidates.horizon).detour;
          row.result.positions.clear();
          row.result.events.clear();
          rows.push_back(std::move(row));
          bar.update(++done, p.name + " " + name);
        }
      }
    }
  }

  // PIBT's run on each (plant, fleet).
  std::map<std::pair<std::string, int>, const RunRow*> pibt;
  for (const RunRow& row : rows)
    if (row.solver == kBaseline) pibt[{row.plant, row.agvs}] = &row;

  const int bound = config.stall_bound;
  std::map<std::string, Tally> tally;
  std::map<std::pair<std::string, std::string>, Tally> by_family;
  for (const RunRow& row : rows) {
    const SimulationResult& r = row.result;
    const SimulationResult& ref = pibt.at({row.plant, row.agvs})->result;
    for (Tally* t : {&tally[row.solver], &by_family[{row.family, row.solver}]}) {
      ++t->runs;
      t->tasks += r.completed_tasks;
      t->stalled += r.max_stall_periods > bound;
      t->worst_stall = std::max(t->worst_stall, r.max_stall_periods);
      t->worst_no_progress = std::max(t->worst_no_progress, r.max_no_progress_periods);
      const int unresolved = r.deadlocks_detected - r.deadlocks_resolved;
      t->unresolved += unresolved;
      t->unresolved_runs += unresolved > 0;
      t->oldest_open = std::max(t->oldest_open, r.oldest_open_deadlock);
      t->collisions += r.collisions;
      t->fallbacks += r.fallbacks;
      ++t->vs_pibt;
      t->at_least_pibt += r.completed_tasks >= ref.completed_tasks;
      if (ref.completed_tasks > 0) t->ratios.push_back(double(r.completed_tasks) / ref.completed_tasks);
      if (ref.max_stall_periods <= bound) {
        ++t->pibt_ok;
        t->near_pibt_ok += r.completed_tasks >= 0.95 * ref.completed_tasks;
      }
    }
  }

  fmt::print(out, "| solver | runs | tasks | runs with a stall > {} | worst stall | longest without progress | deadlocks unresolved {} periods after the end (runs), oldest | "
                  "tasks / PIBT p10 · median | runs ≥ PIBT | runs ≥ 95 % PIBT where PIBT did not jam | collisions | fallbacks |\n",
             bound, config.simulation.settle_periods);
  fmt::print(out, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& name : solvers) {
    const Tally& t = tally[name];
    fmt::print(out, "| {} | {} | {} | {} | {} | {} | {} ({}), {} | {:.2f} · {:.2f} | {} | {} | {} | {} |\n", name, t.runs,
               t.tasks, t.stalled, t.worst_stall, t.worst_no_progress, t.unresolved, t.unresolved_runs, t.oldest_open,
               t.ratios.empty() ? 0.0 : percentile(t.ratios, 0.1), t.ratios.empty() ? 0.0 : percentile(t.ratios, 0.5),
               share(t.at_least_pibt, t.vs_pibt), share(t.near_pibt_ok, t.pibt_ok), t.collisions, t.fallbacks);
  }
  fmt::print(out, "\nPer family: runs with a stall > {} / runs, median tasks / PIBT\n\n| family |", bound);
  for (const std::string& name : solvers) fmt::print(out, " {} |", name);
  fmt::print(out, "\n|---|");
  for (std::size_t k = 0; k < solvers.size(); ++k) fmt::print(out, "---:|");
  fmt::print(out, "\n");
  std::vector<std::string> families;
  for (const RobustnessPlant& p : config.plants)
    if (std::find(families.begin(), families.end(), p.family) == families.end()) families.push_back(p.family);
  for (const std::string& family : families) {
    fmt::print(out, "| {} |", family);
    for (const std::string& name : solvers) {
      const Tally& t = by_family[{family, name}];
      fmt::print(out, " {}/{}, {:.2f} |", t.stalled, t.runs, t.ratios.empty() ? 0.0 : percentile(t.ratios, 0.5));
    }
    fmt::print(out, "\n");
  }
  std::fflush(out);

  if (!config.runs_csv.empty()) {
    std::string csv = "plant,family,agvs,solver,completed_tasks,max_stall_periods,deadlocks_detected,"
                      "deadlocks_resolved,oldest_open_deadlock,collisions,fallbacks,pibt_tasks,pibt_max_stall,"
                      "steps_per_shortest,pibt_steps_per_shortest,max_no_progress_periods\n";
    for (const RunRow& row : rows) {
      const SimulationResult& r = row.result;
      const RunRow& reference = *pibt.at({row.plant, row.agvs});
      const SimulationResult& ref = reference.result;
      csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{:.4f},{:.4f},{}\n", row.plant, row.family, row.agvs,
                         row.solver, r.completed_tasks, r.max_stall_periods, r.deadlocks_detected, r.deadlocks_resolved,
                         r.oldest_open_deadlock, r.collisions, r.fallbacks, ref.completed_tasks, ref.max_stall_periods,
                         row.detour, reference.detour, r.max_no_progress_periods);
    }
    write_text_file_atomically(config.runs_csv, csv);
  }
}

}  // namespace experiments
}  // namespace agvroute
