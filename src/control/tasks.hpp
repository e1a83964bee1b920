#pragma once
// Transport tasks: (pick-up, drop-off) station pairs, from a file or drawn from the seed.
// An AGV without a task takes the next one from the shared list; at its pick-up it loads, at
// its drop-off the task is complete (no dwell).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "plant/plant.hpp"

namespace agvroute {

struct Task {
  int id = 0;
  int pickup = 0, dropoff = 0;  // node numbers (Node::id)
};

// Task file (JSON): {"tasks": [{"pickup": 3, "dropoff": 17}, ...]} or a bare list of such
// objects; "id" is optional (defaults to the position in the list). Pick-up and drop-off are
// node ids as in the plant (integers or strings); both must be stations.
std::vector<Task> load_tasks(const std::filesystem::path& path, const Plant& plant);

// How a free AGV gets its task: the next in the list (first come), or by a minimum-cost
// assignment of the free AGVs to a window of open tasks (control/task_assignment.hpp).
// automatic: assignment under the deadlock-aware objective for fleets of up to
// kFleetDispatchUpTo AGVs (control/simulator.hpp), first come otherwise (the paper's dispatch).
enum class TaskDispatch { automatic, first_come, assignment };

// The shared task list: the given one, or an endless one drawn task by task from the seed.
class TaskSource {
 public:
  TaskSource(const Plant& plant, std::uint64_t seed, std::optional<std::vector<Task>> tasks);
  std::optional<Task> next();
  // A task handed back (its AGV broke down before the pick-up): it is the next one handed out.
  void give_back(const Task& task) { returned_.push_back(task); }
  bool has_returned() const { return !returned_.empty(); }

 private:
  std::vector<Task> returned_;
  const Plant& plant_;
  std::uint64_t seed_;
  std::optional<std::vector<Task>> tasks_;
  std::size_t next_ = 0;
};

}  // namespace agvroute
