// Never stuck where a way out exists: random small plants of every generated family (two-way
// and one-way roads, junctions, dead-end spurs) and small fleets, every period-based solver
// the never-jam goal names, then a brute-force check. Wherever an AGV with a task stood longer
// than the bound, a breadth-first search over the joint states of the whole fleet (every
// AGV's node; a step moves any subset of AGVs along arcs under our occupancy model: one AGV
// per node, no two on a segment in a step, following allowed) decides whether that AGV could
// have got closer to its goal from where the fleet stood when its stall began. If it could,
// the controller stayed stuck where a way out existed: the test fails and says where.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <queue>

#include <fmt/format.h>

#include "control/checker.hpp"
#include "control/simulator.hpp"
#include "plant/generate.hpp"
#include "util/errors.hpp"
#include "util/rng.hpp"

using namespace agvroute;

namespace {

constexpr int kStallBound = 10;
constexpr int kPlants = 30;  // random small plants, six of each family

// Joint states are node-index vectors; moves enumerate every combination of stay / out-arc.
class JointSearch {
 public:
  JointSearch(const Plant& plant, const DistanceTable& distances) : plant_(plant), distances_(distances) {}

  // Whether AGV `who`, heading for `goal`, can reach a node nearer its goal than where it is.
  bool can_progress(const std::vector<int>& start, int who, int goal, int max_depth = 40) {
    const int here = distances_.distance(start[who], goal);
    std::map<std::vector<int>, int> depth{{start, 0}};
    std::queue<std::vector<int>> queue;
    queue.push(start);
    while (!queue.empty()) {
      const std::vector<int> at = queue.front();
      queue.pop();
      if (distances_.distance(at[who], goal) < here) return true;
      if (depth[at] == max_depth) continue;
      for (std::vector<int>& next : successors(at))
        if (depth.emplace(next, depth[at] + 1).second) queue.push(std::move(next));
    }
    return false;
  }

 private:
  std::vector<std::vector<int>> successors(const std::vector<int>& at) {
    std::vector<std::vector<int>> out;
    std::vector<int> next(at.size());
    std::vector<int> segments(at.size(), -1);
    extend(at, 0, next, segments, out);
    return out;
  }
  void extend(const std::vector<int>& at, std::size_t k, std::vector<int>& next, std::vector<int>& segments,
              std::vector<std::vector<int>>& out) {
    if (k == at.size()) {
      std::vector<int> sorted = next;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return;  // two on a node
      if (next != at) out.push_back(next);
      return;
    }
    next[k] = at[k];
    segments[k] = -1;
    extend(at, k + 1, next, segments, out);
    for (int a : plant_.out_arcs(at[k])) {
      const int segment = plant_.arc(a).segment;
      if (std::find(segments.begin(), segments.begin() + static_cast<long>(k), segment) !=
          segments.begin() + static_cast<long>(k))
        continue;  // two on a segment in one step (a swap)
      next[k] = plant_.arc(a).to;
      segments[k] = segment;
      extend(at, k + 1, next, segments, out);
    }
    segments[k] = -1;
  }

  const Plant& plant_;
  const DistanceTable& distances_;
};

// Each AGV's goal (node index, -1: none) at every step, from the run's events.
std::vector<std::vector<int>> goals_by_step(const Plant& plant, const SimulationResult& run, int steps) {
  std::map<int, Task> tasks;
  for (const Task& task : run.tasks_used) tasks[task.id] = task;
  const int n = static_cast<int>(run.positions.front().size());
  std::vector<std::vector<int>> goals(steps + 1, std::vector<int>(n, -1));
  std::vector<int> goal(n, -1);
  std::size_t e = 0;
  for (int t = 0; t <= steps; ++t) {
    for (; e < run.events.size() && run.events[e].t <= t; ++e) {
      const Event& event = run.events[e];
      const Task& task = tasks.at(event.task);
      if (event.type == "assigned") goal[event.agv] = plant.index_of(task.pickup);
      if (event.type == "picked_up") goal[event.agv] = plant.index_of(task.dropoff);
      if (event.type == "completed" || event.type == "released") goal[event.agv] = -1;
    }
    goals[t] = goal;
  }
  return goals;
}

struct Stall {
  int agv = -1, period = -1;  // the AGV and the period its stall began
};

// The first stall longer than the bound: periods in which an AGV with a goal at the period's
// start did not move (the world's own stall count, control/world.cpp).
Stall first_long_stall(const SimulationResult& run, const std::vector<std::vector<int>>& goals, int horizon,
                       int periods) {
  const int n = static_cast<int>(run.positions.front().size());
  std::vector<int> count(n, 0);
  for (int p = 0; p < periods; ++p)
    for (int i = 0; i < n; ++i) {
      bool moved = false;
      for (int t = p * horizon + 1; t <= (p + 1) * horizon; ++t) moved = moved || run.positions[t][i] != run.positions[t - 1][i];
      count[i] = goals[p * horizon][i] >= 0 && !moved ? count[i] + 1 : 0;
      if (count[i] > kStallBound) return {i, p - count[i] + 1};
    }
  return {};
}

GenerateOptions random_plant_options(Rng& rng, int index) {
  GenerateOptions o;
  // The families with small sizes (kiva is RHCR's warehouse, far too big to enumerate).
  const std::vector<std::string> families = {"grid", "aisles", "fishbone", "sorting", "random"};
  o.family = families[static_cast<std::size_t>(index) % families.size()];
  o.seed = rng();
  if (o.family == "grid" || o.family == "random") {
    o.width = 2 + static_cast<int>(rng.below(2));
    o.height = 2;
    o.spacing = 2;
    o.stations = 3 + static_cast<int>(rng.below(2));
  } else if (o.family == "sorting") {
    o.width = o.height = 3;
    o.spacing = 3;
  } else if (o.family == "aisles") {
    o.width = 2;
    o.height = 3;
    o.spacing = 2;
    o.ring_two_way = rng.below(2) == 1;
  } else if (o.family == "fishbone") {
    o.width = 1 + static_cast<int>(rng.below(2));
    o.height = 1 + static_cast<int>(rng.below(2));
    o.spacing = 1;
  }
  return o;
}

}  // namespace

TEST(ProgressProperty, NoSolverStaysStuckWhereTheFleetCouldMoveOn) {
  Rng rng(20261215);
  int runs = 0, long_stalls = 0;
  for (int index = 0; index < kPlants; ++index) {
    GenerateOptions o = random_plant_options(rng, index);
    nlohmann::json doc;
    try {
      doc = generate_plant(o);
    } catch (const InputError& e) {
      FAIL() << o.family << ": " << e.what();
    }
    const Plant plant = Plant::from_json(doc, doc.value("name", "generated"));
    ASSERT_LE(plant.num_nodes(), 40) << plant.name();  // joint states stay enumerable
    const DistanceTable distances(plant);
    JointSearch search(plant, distances);
    for (int agvs : {2, 3}) {
      for (const std::string solver : {"greedy", "exact", "sa-onehot", "sqa-reverse"}) {
        SolverOptions options;
        options.reads = 10;
        auto controller = make_controller(solver, options);
        SimulationConfig config;
        config.agvs = agvs;
        config.iterations = 60;
        config.seed = 1 + static_cast<std::uint64_t>(index);
        const SimulationResult run = simulate(plant, *controller, config);
        ++runs;
        ASSERT_EQ(run.collisions, 0) << plant.name() << " " << solver;
        const ReplayReport replay = replay_trace(plant, trace_json(run));
        ASSERT_EQ(replay.collisions, 0) << plant.name() << " " << solver;
        ASSERT_TRUE(replay.errors.empty()) << plant.name() << " " << solver << ": " << replay.errors.front();
        const int horizon = config.candidates.horizon;
        const auto goals = goals_by_step(plant, run, config.iterations * horizon);
        const Stall stall = first_long_stall(run, goals, horizon, config.iterations);
        if (stall.agv < 0) continue;
        ++long_stalls;
        const int t = stall.period * horizon;
        std::vector<int> at;
        for (int id : run.positions[t]) at.push_back(plant.index_of(id));
        EXPECT_FALSE(search.can_progress(at, stall.agv, goals[t][stall.agv]))
            << fmt::format("{} ({} AGVs, {}): AGV {} stood more than {} periods from period {}, though the fleet "
                           "could have let it get closer to its goal",
                           plant.name(), agvs, solver, stall.agv, kStallBound, stall.period);
      }
    }
  }
  EXPECT_EQ(runs, kPlants * 2 * 4);
  RecordProperty("long_stalls", long_stalls);
}
