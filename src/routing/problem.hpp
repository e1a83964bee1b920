#pragma once
// One period's routing problem, as the solvers see it: no plant, only groups of candidate
// routes, their costs and which routes claim the same (resource, step).
//
//   min  sum_ij d*_ij q_ij
//   s.t. sum_j q_ij = 1                   for every AGV i           (one route each)
//        sum_ij F_ijtr q_ij <= 1          for every resource r, step t (no shared claims)
//
// Variables are numbered AGV by AGV: AGV i owns [group_begin[i], group_begin[i+1]), and the
// first variable of every AGV is its "stay put" route, so the all-stay assignment (every
// AGV on route 0) is always feasible.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace agvroute {

// A claim key: (resource, step) packed into one sortable integer, step in 1..horizon.
inline std::int64_t claim_key(std::int64_t resource, int step, int horizon) { return resource * horizon + step - 1; }
inline std::int64_t claim_resource(std::int64_t key, int horizon) { return key / horizon; }
inline int claim_step(std::int64_t key, int horizon) { return static_cast<int>(key % horizon) + 1; }

// A route of one AGV: the nodes it visits (start included) and the (resource, step) keys it
// claims. Resources are numbered by the problem builder; solvers only compare them.
struct CandidateRoute {
  std::vector<int> nodes;  // node numbers (Node::id; RoutingProblem::node_ids names them)
  double cost = 0;                   // remaining distance d* at the route's end
  std::vector<std::int64_t> claims;  // sorted claim_key()s
};

struct RoutingProblem {
  int horizon = 0;
  std::vector<int> agv_ids;                         // which AGV each group is
  std::vector<std::vector<CandidateRoute>> routes;  // per AGV; routes[i][0] stays put
  // Route node number -> node id (a JSON integer or string), for plants with string ids and
  // instance files that have them; null when the numbers are the ids.
  std::shared_ptr<const std::vector<nlohmann::json>> node_ids;

  // Derived by finalize(): flat views for solvers.
  std::vector<int> group_begin;  // size num_agvs()+1
  std::vector<int> agv_of;       // variable -> AGV
  std::vector<double> cost;      // variable -> d*
  // Each (resource, step) claimed by two or more variables: the sorted variables claiming it.
  std::vector<std::vector<int>> claim_rows;
  // For every variable, the variables of *other* AGVs it shares at least one claim with,
  // with the number of rows shared (sorted by variable).
  struct Conflict {
    int var;
    int shared_rows;
  };
  std::vector<std::vector<Conflict>> conflicts;

  void finalize();  // sorts each route's claims (no repeats) and fills the derived views
  int num_agvs() const { return static_cast<int>(routes.size()); }
  int num_vars() const { return static_cast<int>(cost.size()); }
  int group_size(int agv) const { return group_begin[agv + 1] - group_begin[agv]; }
  // Whether a claim row holds variables of two or more AGVs; a row of one AGV's routes only
  // is implied by its one-route constraint.
  bool spans_agvs(const std::vector<int>& row) const {
    for (int v : row)
      if (agv_of[v] != agv_of[row.front()]) return true;
    return false;
  }

  // Instance file (JSON), the format of `--dump-problems` and `agvroute solve`:
  //   {"format": "agvroute-problem/1", "horizon": 3,
  //    "agvs": [{"id": 0, "routes": [{"nodes": [4], "cost": 7, "claims": [[4,1],[4,2],[4,3]]},
  //                                  {"nodes": [4,5], "cost": 6, "claims": [...]}]}, ...]}
  // A claim is [resource, step] with step in 1..horizon; resources are opaque integers.
  // "nodes" are the plant's node ids (integers, or strings for plants with string ids).
  nlohmann::json to_json() const;
  static RoutingProblem from_json(const nlohmann::json& doc, const std::string& source);
  static RoutingProblem load(const std::string& path);
};

// One route index per AGV.
using Assignment = std::vector<int>;

double objective(const RoutingProblem& problem, const Assignment& assignment);
// Pairs of AGVs whose chosen routes share a claim; 0 means the plan is collision-free.
int count_conflicts(const RoutingProblem& problem, const Assignment& assignment);
bool is_valid_assignment(const RoutingProblem& problem, const Assignment& assignment);  // sizes and ranges
bool is_feasible(const RoutingProblem& problem, const Assignment& assignment);
// Variable vector (0/1 per variable) of an assignment, and back (-1 where not one-hot).
std::vector<std::uint8_t> to_variables(const RoutingProblem& problem, const Assignment& assignment);
Assignment from_variables(const RoutingProblem& problem, const std::vector<std::uint8_t>& x);

// The CPLEX LP text of the MILP: binaries q_<agv>_<route>, minimisation, one row per
// (resource, step) claimed by two or more AGVs. Read by CBC, Gurobi, HiGHS, GLPK.
std::string to_lp(const RoutingProblem& problem);

}  // namespace agvroute
