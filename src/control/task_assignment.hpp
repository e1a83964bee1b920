#pragma once
// Task dispatch that sees the fleet (issue 13): every step the AGVs that want a task (idle ones,
// and loaded ones reserving their next, control/world.hpp) are matched to a window of open
// tasks by a minimum-cost assignment, instead of each taking the next task in the list.
//
// The assignment is the Hungarian method (Kuhn, "The Hungarian method for the assignment
// problem", Naval Research Logistics Quarterly 2, 1955; Munkres, J. SIAM 5, 1957), in its
// shortest-augmenting-path form with row and column potentials, O(n^2 m). The cost of AGV i
// for task k is 10 * (arcs until it is free + arcs from there to the pick-up) minus the steps
// the task has waited in the window: distance first, waiting time breaks ties, and a task that
// has waited long outbids nearer ones, so none waits for ever.
#include <cstdint>
#include <optional>
#include <vector>

#include "control/tasks.hpp"
#include "plant/plant.hpp"

namespace agvroute {

// Rows to columns, each row one distinct column, least total cost; needs rows <= columns.
// Deterministic: equal totals resolve the same way every time. Returns each row's column.
std::vector<int> min_cost_assignment(const std::vector<std::vector<std::int64_t>>& cost);

// The open tasks, drawn from the task source, and who gets which.
class TaskPool {
 public:
  // `lookahead`: tasks in the window beyond one per requester.
  TaskPool(TaskSource& source, int lookahead) : source_(source), lookahead_(lookahead) {}

  struct Request {
    int from = 0;   // node index where the AGV will be free (its drop-off while loaded)
    int ahead = 0;  // arcs it still has to go to get there
  };
  // Step t: each request's task, or none when the window runs out (fewer tasks than requests:
  // the nearest requesters are served). Tasks handed back to the source enter the window first.
  std::vector<std::optional<Task>> assign(const std::vector<Request>& requests, int t, const Plant& plant,
                                          const DistanceTable& distances);
  int open() const { return static_cast<int>(open_.size()); }

 private:
  struct Open {
    Task task;
    int since = 0;  // step it entered the window
  };
  TaskSource& source_;
  int lookahead_;
  std::vector<Open> open_;
};

}  // namespace agvroute
