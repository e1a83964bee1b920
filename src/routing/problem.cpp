#include "routing/problem.hpp"

#include <algorithm>
#include <climits>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute {

void RoutingProblem::finalize() {
  group_begin.assign(1, 0);
  agv_of.clear();
  cost.clear();
  // Row key -> variables, kept ordered so every derived view is deterministic.
  std::map<std::int64_t, std::vector<int>> rows;
  for (int i = 0; i < num_agvs(); ++i) {
    for (CandidateRoute& route : routes[i]) {
      std::sort(route.claims.begin(), route.claims.end());
      route.claims.erase(std::unique(route.claims.begin(), route.claims.end()), route.claims.end());
      const int var = static_cast<int>(cost.size());
      agv_of.push_back(i);
      cost.push_back(route.cost);
      for (std::int64_t key : route.claims) rows[key].push_back(var);
    }
    group_begin.push_back(static_cast<int>(cost.size()));
  }
  claim_rows.clear();
  conflicts.assign(cost.size(), {});
  std::vector<std::map<int, int>> shared(cost.size());
  for (auto& [key, vars] : rows) {
    if (vars.size() < 2) continue;
    for (std::size_t a = 0; a < vars.size(); ++a)
      for (std::size_t b = a + 1; b < vars.size(); ++b)
        if (agv_of[vars[a]] != agv_of[vars[b]]) {
          ++shared[vars[a]][vars[b]];
          ++shared[vars[b]][vars[a]];
        }
    claim_rows.push_back(std::move(vars));
  }
  for (std::size_t v = 0; v < cost.size(); ++v)
    for (auto [other, count] : shared[v]) conflicts[v].push_back({other, count});
}

nlohmann::json RoutingProblem::to_json() const {
  nlohmann::json agvs = nlohmann::json::array();
  for (int i = 0; i < num_agvs(); ++i) {
    nlohmann::json group = nlohmann::json::array();
    for (const CandidateRoute& route : routes[i]) {
      nlohmann::json claims = nlohmann::json::array();
      for (std::int64_t key : route.claims)
        claims.push_back({claim_resource(key, horizon), claim_step(key, horizon)});
      nlohmann::json nodes = nlohmann::json::array();
      for (int v : route.nodes) nodes.push_back(node_ids ? (*node_ids)[v] : nlohmann::json(v));
      group.push_back({{"nodes", nodes}, {"cost", route.cost}, {"claims", claims}});
    }
    agvs.push_back({{"id", agv_ids[i]}, {"routes", group}});
  }
  return {{"format", "agvroute-problem/1"}, {"horizon", horizon}, {"agvs", agvs}};
}

RoutingProblem RoutingProblem::from_json(const nlohmann::json& doc, const std::string& source) {
  if (!doc.is_object()) fail_input(source, "an instance must be a JSON object");
  if (doc.value("format", std::string()) != "agvroute-problem/1")
    fail_input(source, "\"format\" must be \"agvroute-problem/1\"");
  RoutingProblem problem;
  // Node ids that are strings are numbered in order of appearance; then every id is.
  std::shared_ptr<std::vector<nlohmann::json>> names;
  std::map<std::string, int> number_of_name;
  const auto agvs_list = doc.find("agvs");
  if (agvs_list != doc.end() && agvs_list->is_array())
    for (const auto& agv : *agvs_list)
      if (agv.is_object() && agv.contains("routes") && agv["routes"].is_array())
        for (const auto& r : agv["routes"])
          if (r.is_object() && r.contains("nodes") && r["nodes"].is_array())
            for (const auto& v : r["nodes"])
              if (v.is_string() && !names) names = std::make_shared<std::vector<nlohmann::json>>();
  auto read_nodes = [&](const nlohmann::json& r, const std::string& route_where) {
    std::vector<int> nodes;
    const auto it = r.find("nodes");
    if (it == r.end()) return nodes;
    if (!it->is_array()) fail_input(route_where, "\"nodes\" must be a list of node ids");
    for (const auto& v : *it) {
      if (names && (v.is_string() || v.is_number_integer())) {
        const std::string key = v.is_string() ? v.get<std::string>() : v.dump();
        auto [entry, fresh] = number_of_name.emplace(key, static_cast<int>(names->size()));
        if (fresh) names->push_back(v);
        nodes.push_back(entry->second);
      } else if (v.is_number_integer() && (v.is_number_unsigned() ? v.get<std::uint64_t>() <= INT_MAX
                                                                  : v.get<std::int64_t>() >= INT_MIN)) {
        nodes.push_back(v.get<int>());
      } else {
        fail_input(route_where, "node ids must be whole numbers or strings, got " + v.dump());
      }
    }
    return nodes;
  };
  const auto horizon = doc.find("horizon");
  if (horizon == doc.end() || !horizon->is_number_integer() || horizon->get<int>() < 1)
    fail_input(source, "\"horizon\" must be a whole number >= 1");
  problem.horizon = horizon->get<int>();
  const auto agvs = doc.find("agvs");
  if (agvs == doc.end() || !agvs->is_array()) fail_input(source, "\"agvs\" must be an array");
  for (std::size_t i = 0; i < agvs->size(); ++i) {
    const std::string where = fmt::format("{}: agvs[{}]", source, i);
    const auto& agv = (*agvs)[i];
    if (!agv.is_object() || !agv.contains("routes") || !agv["routes"].is_array() || agv["routes"].empty())
      fail_input(where, "needs a non-empty \"routes\" array");
    problem.agv_ids.push_back(agv.value("id", static_cast<int>(i)));
    std::vector<CandidateRoute> group;
    for (std::size_t j = 0; j < agv["routes"].size(); ++j) {
      const std::string route_where = fmt::format("{}.routes[{}]", where, j);
      const auto& r = agv["routes"][j];
      CandidateRoute route;
      try {
        if (!r.is_object()) fail_input(route_where, "a route must be an object");
        route.nodes = read_nodes(r, route_where);
        if (!r.contains("cost") || !r["cost"].is_number()) fail_input(route_where, "needs a numeric \"cost\"");
        route.cost = r["cost"].get<double>();
        for (const auto& claim : r.value("claims", nlohmann::json::array())) {
          if (!claim.is_array() || claim.size() != 2) fail_input(route_where, "a claim must be [resource, step]");
          const auto resource = claim[0].get<std::int64_t>();
          const int step = claim[1].get<int>();
          if (resource < 0 || step < 1 || step > problem.horizon)
            fail_input(route_where, fmt::format("claim [{}, {}] is outside resources >= 0 and steps 1..{}",
                                                resource, step, problem.horizon));
          route.claims.push_back(claim_key(resource, step, problem.horizon));
        }
      } catch (const nlohmann::json::exception&) {
        fail_input(route_where, "malformed route");
      }
      group.push_back(std::move(route));
    }
    problem.routes.push_back(std::move(group));
  }
  problem.node_ids = names;
  problem.finalize();
  // Route 0 of every AGV is staying put, and the all-stay plan must be collision-free: it is
  // the fallback every solver (and greedy's termination) relies on.
  for (int i = 0; i < problem.num_agvs(); ++i)
    for (const auto& c : problem.conflicts[problem.group_begin[i]]) {
      const int k = problem.agv_of[c.var];
      if (c.var == problem.group_begin[k])
        fail_input(fmt::format("{}: agvs[{}].routes[0]", source, std::max(i, k)),
                   fmt::format("the stay-put route shares a claim with agvs[{}].routes[0]; the stay-put routes of "
                               "all AGVs must be collision-free together",
                               std::min(i, k)));
    }
  return problem;
}

RoutingProblem RoutingProblem::load(const std::string& path) {
  const nlohmann::json doc = read_json_file(path);
  try {
    return from_json(doc, path);
  } catch (const nlohmann::json::exception& e) {
    // A member of the wrong type that from_json did not check itself ("id": "one", ...).
    const std::string text = e.what();
    const auto cut = text.find("] ");
    fail_input(path, "a member has the wrong type (" + (cut == std::string::npos ? text : text.substr(cut + 2)) + ")");
  }
}

double objective(const RoutingProblem& problem, const Assignment& assignment) {
  double total = 0;
  for (int i = 0; i < problem.num_agvs(); ++i) total += problem.routes[i][assignment[i]].cost;
  return total;
}

bool is_valid_assignment(const RoutingProblem& problem, const Assignment& assignment) {
  if (static_cast<int>(assignment.size()) != problem.num_agvs()) return false;
  for (int i = 0; i < problem.num_agvs(); ++i)
    if (assignment[i] < 0 || assignment[i] >= problem.group_size(i)) return false;
  return true;
}

int count_conflicts(const RoutingProblem& problem, const Assignment& assignment) {
  int count = 0;
  for (int i = 0; i < problem.num_agvs(); ++i) {
    const int var = problem.group_begin[i] + assignment[i];
    for (const auto& c : problem.conflicts[var]) {
      const int k = problem.agv_of[c.var];
      if (k > i && problem.group_begin[k] + assignment[k] == c.var) ++count;
    }
  }
  return count;
}

bool is_feasible(const RoutingProblem& problem, const Assignment& assignment) {
  return is_valid_assignment(problem, assignment) && count_conflicts(problem, assignment) == 0;
}

std::vector<std::uint8_t> to_variables(const RoutingProblem& problem, const Assignment& assignment) {
  std::vector<std::uint8_t> x(problem.num_vars(), 0);
  for (int i = 0; i < problem.num_agvs(); ++i) x[problem.group_begin[i] + assignment[i]] = 1;
  return x;
}

Assignment from_variables(const RoutingProblem& problem, const std::vector<std::uint8_t>& x) {
  Assignment assignment(problem.num_agvs(), -1);
  for (int i = 0; i < problem.num_agvs(); ++i) {
    int chosen = -1, count = 0;
    for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v)
      if (x[v]) {
        chosen = v - problem.group_begin[i];
        ++count;
      }
    if (count == 1) assignment[i] = chosen;
  }
  return assignment;
}

std::string to_lp(const RoutingProblem& problem) {
  auto name = [&](int var) {
    const int i = problem.agv_of[var];
    return fmt::format("q_{}_{}", problem.agv_ids[i], var - problem.group_begin[i]);
  };
  std::ostringstream out;
  out << "\\ agvroute period problem: " << problem.num_agvs() << " AGVs, " << problem.num_vars()
      << " candidate routes, horizon " << problem.horizon << "\nMinimize\n obj:";
  int on_line = 0;
  for (int v = 0; v < problem.num_vars(); ++v) {
    out << fmt::format(" {} {} {}", problem.cost[v] < 0 ? "-" : "+", std::abs(problem.cost[v]), name(v));
    if (++on_line % 8 == 0) out << "\n  ";
  }
  out << "\nSubject To\n";
  for (int i = 0; i < problem.num_agvs(); ++i) {
    out << " one_route_" << problem.agv_ids[i] << ":";
    for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v) out << " + " << name(v);
    out << " = 1\n";
  }
  int row_number = 0;
  for (const auto& row : problem.claim_rows) {
    const bool two_agvs = problem.spans_agvs(row);
    if (!two_agvs) continue;  // implied by the AGV's one-route row
    out << " claim_" << row_number++ << ":";
    for (int v : row) out << " + " << name(v);
    out << " <= 1\n";
  }
  out << "Binaries\n";
  for (int v = 0; v < problem.num_vars(); ++v) out << " " << name(v) << (v % 8 == 7 ? "\n" : "");
  out << "\nEnd\n";
  return out.str();
}

}  // namespace agvroute
