#include "control/world.hpp"

#include <algorithm>

#include "control/checker.hpp"
#include "control/fault_traps.hpp"
#include "control/interlock.hpp"
#include "control/seed_streams.hpp"
#include "control/task_swap.hpp"
#include "util/rng.hpp"

namespace agvroute {

World::World(const Plant& plant, const DistanceTable& distances, const SimulationConfig& config,
             SimulationResult& result, bool reserve_next_tasks)
    : plant_(plant), distances_(distances), config_(config), result_(result),
      tasks_(plant, config.seed, config.tasks), deadlocks_(config.agvs),
      faults_(config.faults, plant, config.agvs, derive_seed(config.seed, seed_stream::faults), 1.0 / config.speed_mps) {
  reserve_next_tasks_ = reserve_next_tasks;
  if (config.dispatch == TaskDispatch::assignment) pool_.emplace(tasks_, config.dispatch_lookahead);
  for (int start : choose_start_nodes(plant, config))
    fleet_.push_back({start, std::nullopt, false, 0, {}, -1, 0, std::nullopt, 0, {}});
  result_.positions.push_back(numbers_now());
  arrive(0);
  if (config.faults.latency_steps > 0) history_.push_back(status(0));
}

std::vector<AgvStatus> World::status(int time) const {
  std::vector<AgvStatus> agvs;
  for (std::size_t i = 0; i < fleet_.size(); ++i) {
    const AgvState& agv = fleet_[i];
    AgvStatus& s = agvs.emplace_back();
    s.node = agv.node;
    s.goal = goal_of(agv);
    s.loaded = agv.loaded;
    s.stall_periods = agv.stall_periods;
    s.no_progress_periods = agv.progress.periods();
    s.broken_steps = faults_.broken_steps(static_cast<int>(i), time + 1);
    if (agv.task && !agv.loaded) s.next_goal = plant_.index_of(agv.task->dropoff);
    if (agv.task && agv.loaded && agv.reserved) s.after_dropoff = plant_.index_of(agv.reserved->pickup);
  }
  return agvs;
}

std::vector<int> World::goals() const {
  std::vector<int> goals;
  for (const AgvState& agv : fleet_) goals.push_back(goal_of(agv));
  return goals;
}

std::vector<int> World::held_goals() const {
  std::vector<int> goals;
  for (const AgvState& agv : fleet_)
    for (const std::optional<Task>& task : {agv.task, agv.reserved})
      if (task) {
        goals.push_back(plant_.index_of(task->pickup));
        goals.push_back(plant_.index_of(task->dropoff));
      }
  return goals;
}

FleetSnapshot World::snapshot(int period, int time) const {
  return FleetSnapshot(plant_, distances_, period, time, status(time), faults_.blocked_at(time + 1));
}

FleetSnapshot World::snapshot_for_planning(int period, int time) const {
  if (history_.empty()) return snapshot(period, time);
  const int seen = std::max(0, time - config_.faults.latency_steps);
  return FleetSnapshot(plant_, distances_, period, seen, history_.front(), faults_.blocked_at(seen + 1));
}

void World::follow(const FleetSnapshot& planned_from, const PlannedMoves& moves) {
  for (int i = 0; i < size(); ++i) {
    AgvState& agv = fleet_[i];
    agv.plan.assign(1, planned_from.agv(i).node);
    agv.plan.insert(agv.plan.end(), moves.nodes[i].begin(), moves.nodes[i].end());
    const auto here = std::find(agv.plan.begin(), agv.plan.end(), agv.node);
    agv.cursor = here == agv.plan.end() ? -1 : static_cast<int>(here - agv.plan.begin());
  }
}

int World::wanted(const AgvState& agv) const {
  if (agv.cursor < 0) return agv.node;
  return agv.plan[std::min<std::size_t>(agv.cursor + 1, agv.plan.size() - 1)];
}

void World::step(int t) {
  now_ = t;
  faults_.draw(t, result_.faults);
  const int n = size();
  std::vector<int> before(n), want(n);
  std::vector<bool> may_move(n);
  for (int i = 0; i < n; ++i) {
    before[i] = fleet_[i].node;
    want[i] = wanted(fleet_[i]);
    may_move[i] = !faults_.delayed(i) && !faults_.broken(i, t);
    if (want[i] != before[i] && faults_.delayed(i) && !faults_.broken(i, t)) result_.faults.delays.push_back({t, i});
  }
  const bool blocking = !config_.faults.blocked.empty();
  const InterlockResult moved =
      interlock(plant_, {&before, &want, &may_move, blocking ? &faults_.node_blocked(t) : nullptr,
                         blocking ? &faults_.segment_blocked(t) : nullptr});
  for (int i = 0; i < n; ++i) {
    AgvState& agv = fleet_[i];
    agv.node = moved.after[i];
    if (moved.held[i]) result_.faults.holds.push_back({t, i});
    if (agv.node != before[i]) {
      moved_[i] = true;
      ++moved_steps_;
    }
    if (agv.cursor >= 0 && agv.cursor + 1 < static_cast<int>(agv.plan.size()) && agv.node == agv.plan[agv.cursor + 1])
      ++agv.cursor;
  }
  std::vector<bool> jumped(n, false);
  manual_moves(t, jumped);
  std::vector<int> after(n);
  for (int i = 0; i < n; ++i) after[i] = fleet_[i].node;
  result_.collisions += count_step_violations(plant_, before, after, &jumped);
  result_.positions.push_back(numbers_now());
  release_tasks(t);
  arrive(t);
  if (config_.faults.latency_steps > 0) {
    history_.push_back(status(t));
    while (static_cast<int>(history_.size()) > config_.faults.latency_steps + 1) history_.pop_front();
  }
}

// An operator puts an AGV down on another node, if nobody is there.
void World::manual_moves(int t, std::vector<bool>& jumped) {
  for (const ManualMove& m : config_.faults.manual_moves) {
    if (m.t != t) continue;
    const bool free = std::none_of(fleet_.begin(), fleet_.end(), [&](const AgvState& a) { return a.node == m.node; });
    result_.faults.manual_moves.push_back({t, m.agv, m.node, free});
    if (!free) continue;
    fleet_[m.agv].node = m.node;
    fleet_[m.agv].cursor = -1;  // off its plan until the next one
    jumped[m.agv] = true;
  }
}

// A broken-down AGV that has not picked up its task hands it back after release_after_steps.
void World::release_tasks(int t) {
  const int after = config_.faults.release_after_steps;
  if (after <= 0) return;
  for (int i = 0; i < size(); ++i) {
    AgvState& agv = fleet_[i];
    if (!agv.task || agv.loaded || !faults_.broken(i, t + 1) || t - faults_.broken_since(i) + 1 < after) continue;
    result_.events.push_back({t, i, "released", agv.task->id});
    ++result_.faults.released_tasks;
    tasks_.give_back(*agv.task);
    agv.task.reset();
  }
}

void World::end_period(int period, const std::vector<int>& goals) {
  std::vector<int> stalls(size());
  for (int i = 0; i < size(); ++i) {
    const bool had_task = goals[i] >= 0;
    fleet_[i].stall_periods = had_task && !moved_[i] ? fleet_[i].stall_periods + 1 : 0;
    result_.max_stall_periods = std::max(result_.max_stall_periods, fleet_[i].stall_periods);
    stalls[i] = fleet_[i].stall_periods;
    // A broken-down AGV is not counted as failing to progress while it stands (its stall is).
    if (broken_in_last_period(i)) continue;
    const int progress = fleet_[i].progress.update(distances_, fleet_[i].node, goal_of(fleet_[i]));
    result_.max_no_progress_periods = std::max(result_.max_no_progress_periods, progress);
  }
  const FleetSnapshot now = snapshot(period + 1, now_);
  std::vector<int> goals_now(size());
  for (int i = 0; i < size(); ++i) goals_now[i] = now.agv(i).goal;
  const std::vector<int> waits_for = wait_for_graph(now, moved_);
  if (config_.faults.any()) {
    const std::vector<bool> bound = fault_bound(now, waits_for), near = next_to_fault(now, waits_for);
    for (int i = 0; i < size(); ++i) {
      AgvState& agv = fleet_[i];
      const bool stalled = fleet_[i].stall_periods > 0;
      agv.unexplained_stall = stalled && !bound[i] ? agv.unexplained_stall + 1 : 0;
      agv.stall_not_next_to_fault = stalled && !near[i] ? agv.stall_not_next_to_fault + 1 : 0;
      result_.faults.max_stall_not_fault_bound = std::max(result_.faults.max_stall_not_fault_bound, agv.unexplained_stall);
      result_.faults.max_stall_not_next_to_fault =
          std::max(result_.faults.max_stall_not_next_to_fault, agv.stall_not_next_to_fault);
    }
  }
  std::vector<int> involved =
      deadlocks_.update(waits_for, deadlocked_agvs(waits_for, goals_now, stalls, config_.deadlock_wait));
  if (!involved.empty()) result_.deadlock_periods.push_back({period, std::move(involved)});
}

// Broken down at some step of the period that has just ended.
bool World::broken_in_last_period(int agv) const {
  return faults_.broken(agv, now_) || faults_.broken(agv, now_ - config_.candidates.horizon + 1);
}

// Broken down (in the last period), or waiting right behind a broken-down AGV or a blocked node:
// its preferred next node is one of those (the earlier, looser measure).
std::vector<bool> World::next_to_fault(const FleetSnapshot& now, const std::vector<int>& waits_for) const {
  const int n = size();
  std::vector<bool> blocked_node(plant_.num_nodes(), false);
  for (const BlockedResource& b : now.blocked())
    if (b.node >= 0) blocked_node[b.node] = true;
  std::vector<bool> bound(n, false);
  for (int i = 0; i < n; ++i) {
    const int next = now.preferred_next(i);
    bound[i] = broken_in_last_period(i) || (next >= 0 && blocked_node[next]) ||
               (waits_for[i] >= 0 && broken_in_last_period(waits_for[i]));
  }
  return bound;
}

// Whether AGV i's stall is explained by the faults (FaultLog::max_stall_not_fault_bound): it was
// broken down in the last period; or no way from its node to its goal avoids the obstacles (the
// nodes of AGVs broken down in the last period, blocked nodes, blocked segments), or its goal lies
// in a trap of the obstacles broken down now (control/fault_traps.hpp); or it waits for
// a fault-bound AGV ahead and has no other road out of its node (every out-arc leads onto a
// fault-bound AGV's node or into an obstacle). The last rule is applied until nothing changes.
std::vector<bool> World::fault_bound(const FleetSnapshot& now, const std::vector<int>& waits_for) const {
  const int n = size();
  std::vector<bool> obstacle(plant_.num_nodes(), false), segment_shut(plant_.num_segments(), false);
  for (const BlockedResource& b : now.blocked()) {
    if (b.node >= 0) obstacle[b.node] = true;
    if (b.segment >= 0) segment_shut[b.segment] = true;
  }
  std::vector<bool> bound(n, false);
  for (int i = 0; i < n; ++i)
    if (broken_in_last_period(i)) bound[i] = obstacle[fleet_[i].node] = true;
  // Cut off: the goal is out of reach without passing an obstacle, or it lies in a trap
  // (control/fault_traps.hpp: reaching it means staying there until the obstacle clears).
  const FaultTraps traps = fault_traps(now);
  std::vector<bool> seen(plant_.num_nodes());
  for (int i = 0; i < n; ++i) {
    const int goal = now.agv(i).goal;
    if (bound[i] || goal < 0 || goal == fleet_[i].node) continue;
    if (traps.any() && traps.trapped[goal] && !traps.trapped[fleet_[i].node]) {
      bound[i] = true;
      continue;
    }
    std::fill(seen.begin(), seen.end(), false);
    std::vector<int> stack{fleet_[i].node};
    seen[fleet_[i].node] = true;
    while (!stack.empty() && !seen[goal]) {
      const int v = stack.back();
      stack.pop_back();
      for (int a : plant_.out_arcs(v))
        if (const int w = plant_.arc(a).to; !seen[w] && !obstacle[w] && !segment_shut[plant_.arc(a).segment]) {
          seen[w] = true;
          stack.push_back(w);
        }
    }
    bound[i] = !seen[goal];
  }
  // Boxed in behind fault-bound AGVs: waiting on one, and every road out of its node leads onto
  // a fault-bound AGV or into an obstacle (a single lane behind one, or a junction whose every
  // exit holds one).
  std::vector<bool> held_by_bound(plant_.num_nodes(), false);
  for (int i = 0; i < n; ++i)
    if (bound[i]) held_by_bound[fleet_[i].node] = true;
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      const int j = waits_for[i];
      if (bound[i] || j < 0 || !bound[j]) continue;
      const auto& exits = plant_.out_arcs(fleet_[i].node);
      const bool boxed_in = std::all_of(exits.begin(), exits.end(), [&](int a) {
        const int w = plant_.arc(a).to;
        return held_by_bound[w] || obstacle[w] || segment_shut[plant_.arc(a).segment];
      });
      if (boxed_in) bound[i] = held_by_bound[fleet_[i].node] = changed = true;
    }
  }
  return bound;
}

void World::end_measurement() {
  measured_ =
      Measured{result_.completed_tasks, result_.max_stall_periods, result_.max_no_progress_periods, moved_steps_};
  deadlocks_.close_measurement();
}

void World::finish() {
  if (measured_) {
    result_.completed_tasks = measured_->completed_tasks;
    result_.max_stall_periods = measured_->max_stall_periods;
    result_.max_no_progress_periods = measured_->max_no_progress_periods;
    moved_steps_ = measured_->moved_steps;
  }
  result_.deadlocks_detected = deadlocks_.detected();
  result_.deadlocks_resolved = deadlocks_.resolved();
  result_.oldest_open_deadlock = deadlocks_.oldest_open();
  const double agv_steps = static_cast<double>(size()) * config_.iterations * config_.candidates.horizon;
  result_.working_rate = agv_steps == 0 ? 0 : moved_steps_ / agv_steps;
}

int World::goal_of(const AgvState& agv) const {
  if (!agv.task) return -1;
  return plant_.index_of(agv.loaded ? agv.task->dropoff : agv.task->pickup);
}

std::vector<int> World::numbers_now() const {
  std::vector<int> numbers;
  for (const AgvState& agv : fleet_) numbers.push_back(plant_.node(agv.node).id);
  return numbers;
}

// After every step (and at t = 0): load at the pick-up, complete at the drop-off, then take the
// next task at once, the reserved one if there is one (a broken-down AGV takes none); then the
// reservations.
void World::arrive(int t) {
  std::vector<int> free;  // AGVs left for the assignment (TaskDispatch::assignment)
  for (int i = 0; i < size(); ++i) {
    AgvState& agv = fleet_[i];
    while (true) {
      if (!agv.task) {
        if (faults_.broken(i, t + 1)) break;
        if (pool_ && !agv.reserved) {
          free.push_back(i);
          break;
        }
        const std::optional<Task> task = agv.reserved ? agv.reserved : tasks_.next();
        agv.reserved.reset();
        if (!task) break;
        take(t, i, *task);
      }
      const int number = plant_.node(agv.node).id;
      if (!agv.loaded && number == agv.task->pickup) {
        agv.loaded = true;
        result_.events.push_back({t, i, "picked_up", agv.task->id});
      }
      if (agv.loaded && number == agv.task->dropoff) {
        result_.events.push_back({t, i, "completed", agv.task->id});
        ++result_.completed_tasks;
        agv.task.reset();
        continue;
      }
      break;
    }
  }
  if (pool_) dispatch(t, free);
  else if (reserve_next_tasks_) reserve(t);
  if (config_.task_swaps.value_or(false)) swap_tasks(t);
}

// SimulationConfig::task_swaps (control/task_swap.hpp). A swap is in the trace as both tasks
// released and assigned again (so a swapped task is listed again in the trace's "tasks", which
// lists the tasks in hand-out order); an AGV that stands on its new pick-up has it picked up at once.
void World::swap_tasks(int t) {
  std::vector<int> who, distance;  // distance: of each heading AGV to its pick-up
  std::vector<SwapCandidate> heading;
  swap_watch_.resize(size());
  for (int i = 0; i < size(); ++i) {
    const AgvState& agv = fleet_[i];
    SwapWatch& watch = swap_watch_[i];
    if (!agv.task || agv.loaded || faults_.broken(i, t + 1)) {
      watch.pickup = -1;
      continue;
    }
    const int pickup = plant_.index_of(agv.task->pickup);
    const int d = distances_.distance(agv.node, pickup);
    // Settled: the same pick-up as the last pass left it, and one arc closer to it since (an arc,
    // not a manual move).
    const bool settled =
        watch.pickup == pickup && d == watch.distance - 1 && plant_.arc_between(watch.node, agv.node) >= 0;
    who.push_back(i);
    distance.push_back(d);
    heading.push_back({agv.node, pickup, settled});
  }
  const std::vector<std::pair<int, int>> swaps = uncrossing_swaps(heading, distances_);
  for (std::size_t k = 0; k < who.size(); ++k)  // what this pass leaves, before its exchanges
    swap_watch_[who[k]] = {heading[k].node, heading[k].pickup, distance[k]};
  for (const auto& [a, b] : swaps) {
    swap_watch_[who[a]].pickup = -1;  // exchanged: its pairs are looked at again next pass
    swap_watch_[who[b]].pickup = -1;
    AgvState &x = fleet_[who[a]], &y = fleet_[who[b]];
    result_.events.push_back({t, who[a], "released", x.task->id});
    result_.events.push_back({t, who[b], "released", y.task->id});
    std::swap(x.task, y.task);
    result_.events.push_back({t, who[a], "assigned", x.task->id});
    result_.events.push_back({t, who[b], "assigned", y.task->id});
    result_.tasks_used.push_back(*x.task);  // as for every "assigned": the trace's tasks in hand-out order
    result_.tasks_used.push_back(*y.task);
    ++result_.task_swaps;
  }
  for (int i : who) {
    AgvState& agv = fleet_[i];
    if (!agv.loaded && plant_.node(agv.node).id == agv.task->pickup) {
      agv.loaded = true;
      result_.events.push_back({t, i, "picked_up", agv.task->id});
    }
  }
}

void World::take(int t, int i, const Task& task) {
  AgvState& agv = fleet_[i];
  agv.task = task;
  agv.loaded = false;
  result_.tasks_used.push_back(task);
  result_.events.push_back({t, i, "assigned", task.id});
}

// TaskDispatch::assignment: the free AGVs, and the loaded ones that may reserve, get their
// tasks from one minimum-cost assignment over the open tasks (control/task_assignment.hpp).
void World::dispatch(int t, const std::vector<int>& free) {
  std::vector<int> who = free;
  std::vector<TaskPool::Request> requests;
  for (int i : free) requests.push_back({fleet_[i].node, 0});
  if (reserve_next_tasks_) {
    for (int i = 0; i < size(); ++i) {
      AgvState& agv = fleet_[i];
      const bool broken = faults_.broken(i, t + 1);
      if (agv.reserved && broken) {
        tasks_.give_back(*agv.reserved);
        agv.reserved.reset();
      }
      if (agv.reserved || !agv.task || !agv.loaded || broken || !within_reach(agv)) continue;
      const int dropoff = plant_.index_of(agv.task->dropoff);
      who.push_back(i);
      requests.push_back({dropoff, distances_.to_station(agv.node, dropoff)});
    }
  }
  const std::vector<std::optional<Task>> given = pool_->assign(requests, t, plant_, distances_);
  for (std::size_t r = 0; r < who.size(); ++r) {
    if (!given[r]) continue;
    const int i = who[r];
    AgvState& agv = fleet_[i];
    if (r >= free.size()) {
      agv.reserved = given[r];
      continue;
    }
    take(t, i, *given[r]);
    if (plant_.node(agv.node).id == agv.task->pickup) {  // it stands on the pick-up (never the drop-off too)
      agv.loaded = true;
      result_.events.push_back({t, i, "picked_up", agv.task->id});
    }
  }
}

// A loaded AGV asks for its next task once its drop-off is within the horizon: only then can a
// period's routes reach past the drop-off, and the tasks are handed out in about the order the
// AGVs become free, first come, as without reservations (not in the order they were loaded).
bool World::within_reach(const AgvState& agv) const {
  return distances_.to_station(agv.node, plant_.index_of(agv.task->dropoff)) <= config_.candidates.horizon;
}

// After the hand-outs, so that an AGV without a task is served before a reservation: every
// loaded AGV that can move and is within reach of its drop-off reserves its next task; one that
// cannot move (broken down) gives its reservation back, so that it is the next task handed out
// (TaskSource::give_back).
void World::reserve(int t) {
  for (int i = 0; i < size(); ++i) {
    AgvState& agv = fleet_[i];
    const bool broken = faults_.broken(i, t + 1);
    if (agv.reserved && (broken || !agv.task)) {
      tasks_.give_back(*agv.reserved);
      agv.reserved.reset();
    }
    if (!agv.reserved && agv.task && agv.loaded && !broken && within_reach(agv)) agv.reserved = tasks_.next();
  }
}

}  // namespace agvroute
