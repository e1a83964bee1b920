#include "routing/problem.hpp"

#include <algorithm>
#include <climits>
#include <limits>
#include <map>
#include <unordered_map>
#include <sstream>

#include <fmt/format.h>

#include "util/errors.hpp"
#include "util/files.hpp"
#include "util/json_number.hpp"

namespace agvroute {

void RoutingProblem::finalize() {
  group_begin.assign(1, 0);
  agv_of.clear();
  cost.clear();
  // (row key, variable), sorted: each key's variables in order, keys in order, so every derived
  // view is deterministic. Flat arrays sorted once instead of ordered maps (a fleet of 10,000
  // AGVs has half a million claims).
  std::vector<std::pair<std::int64_t, int>> keyed;
  for (int i = 0; i < num_agvs(); ++i) {
    for (CandidateRoute& route : routes[i]) {
      std::sort(route.claims.begin(), route.claims.end());
      route.claims.erase(std::unique(route.claims.begin(), route.claims.end()), route.claims.end());
      const int var = static_cast<int>(cost.size());
      agv_of.push_back(i);
      cost.push_back(route.cost);
      for (std::int64_t key : route.claims) keyed.push_back({key, var});
    }
    group_begin.push_back(static_cast<int>(cost.size()));
  }
  std::sort(keyed.begin(), keyed.end());
  claim_rows.clear();
  conflicts.assign(cost.size(), {});
  for (std::size_t begin = 0, end; begin < keyed.size(); begin = end) {
    for (end = begin + 1; end < keyed.size() && keyed[end].first == keyed[begin].first;) ++end;
    if (end - begin < 2) continue;
    std::vector<int>& vars = claim_rows.emplace_back();
    for (std::size_t k = begin; k < end; ++k) vars.push_back(keyed[k].second);
  }
  // Each variable's partners in the rows it shares with other AGVs' variables, bucketed by
  // variable (a count, then a fill), then sorted and counted per variable.
  std::vector<int> begin_of(cost.size() + 1, 0);
  auto for_each_pair = [&](auto&& visit) {
    for (const std::vector<int>& vars : claim_rows)
      for (std::size_t a = 0; a < vars.size(); ++a)
        for (std::size_t b = a + 1; b < vars.size(); ++b)
          if (agv_of[vars[a]] != agv_of[vars[b]]) {
            visit(vars[a], vars[b]);
            visit(vars[b], vars[a]);
          }
  };
  for_each_pair([&](int v, int) { ++begin_of[v + 1]; });
  for (std::size_t v = 0; v < cost.size(); ++v) begin_of[v + 1] += begin_of[v];
  std::vector<int> partners(begin_of.back());
  std::vector<int> filled(begin_of.begin(), begin_of.end() - 1);
  for_each_pair([&](int v, int other) { partners[filled[v]++] = other; });
  for (std::size_t v = 0; v < cost.size(); ++v) {
    const auto first = partners.begin() + begin_of[v], last = partners.begin() + begin_of[v + 1];
    std::sort(first, last);
    for (auto run = first; run != last;) {
      const auto end = std::find_if(run, last, [&](int other) { return other != *run; });
      conflicts[v].push_back({*run, static_cast<int>(end - run)});
      run = end;
    }
  }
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
  if (json_string_field(doc, "format", "", source) != "agvroute-problem/1")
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
        fail_input(route_where, "node ids must be whole numbers or strings, got " + json_shown(v));
      }
    }
    return nodes;
  };
  const auto horizon = doc.find("horizon");
  if (horizon == doc.end()) fail_input(source, "missing \"horizon\"");
  problem.horizon = json_int(*horizon, 1, kMaxHorizon, source, "\"horizon\"");
  const auto agvs = doc.find("agvs");
  if (agvs == doc.end() || !agvs->is_array()) fail_input(source, "\"agvs\" must be an array");
  if (agvs->size() > static_cast<std::size_t>(kMaxAgvs))
    fail_input(source, fmt::format("\"agvs\": {} AGVs, more than the limit of {}", agvs->size(), kMaxAgvs));
  std::map<int, std::size_t> agv_index;
  std::size_t variables = 0;
  std::unordered_map<std::int64_t, std::int64_t> claimants;  // key -> variables claiming it
  std::int64_t pairs = 0;                                    // pairs of variables sharing a key
  for (std::size_t i = 0; i < agvs->size(); ++i) {
    const std::string where = fmt::format("{}: agvs[{}]", source, i);
    const auto& agv = (*agvs)[i];
    if (!agv.is_object()) fail_input(where, "an AGV must be an object");
    const auto routes = agv.find("routes");
    if (routes == agv.end() || !routes->is_array() || routes->empty())
      fail_input(where, "needs a non-empty \"routes\" array");
    if (routes->size() > static_cast<std::size_t>(kMaxRoutesPerAgv))
      fail_input(where, fmt::format("\"routes\": {} routes, more than the limit of {}", routes->size(), kMaxRoutesPerAgv));
    variables += routes->size();
    if (variables > static_cast<std::size_t>(kMaxVariables))
      fail_input(where, fmt::format("the instance has more than the limit of {} routes in all", kMaxVariables));
    const int id = agv.contains("id") ? json_int(agv["id"], 0, kMaxAgvId, where, "\"id\"") : static_cast<int>(i);
    if (auto [it, fresh] = agv_index.emplace(id, i); !fresh)
      fail_input(where, fmt::format("duplicate AGV id {} (also agvs[{}])", id, it->second));
    problem.agv_ids.push_back(id);
    std::vector<CandidateRoute> group;
    for (std::size_t j = 0; j < routes->size(); ++j) {
      const std::string route_where = fmt::format("{}.routes[{}]", where, j);
      const auto& r = (*routes)[j];
      if (!r.is_object()) fail_input(route_where, "a route must be an object");
      CandidateRoute route;
      route.nodes = read_nodes(r, route_where);
      if (!r.contains("cost")) fail_input(route_where, "needs a numeric \"cost\"");
      route.cost = json_number(r["cost"], -kMaxCost, kMaxCost, route_where, "\"cost\"");
      if (const auto claims = r.find("claims"); claims != r.end()) {
        if (!claims->is_array()) fail_input(route_where, "\"claims\" must be an array of [resource, step]");
        for (std::size_t k = 0; k < claims->size(); ++k) {
          const auto& claim = (*claims)[k];
          const std::string item = fmt::format("claims[{}]", k);
          if (!claim.is_array() || claim.size() != 2) fail_input(route_where, item + ": a claim must be [resource, step]");
          const std::int64_t resource = json_integer(claim[0], 0, kMaxResource, route_where, item + " resource");
          const int step = json_int(claim[1], 1, problem.horizon, route_where, item + " step");
          route.claims.push_back(claim_key(resource, step, problem.horizon));
        }
      }
      // Pairs of variables sharing a claim are what the problem's size grows with; bound
      // them before finalize() lists them.
      std::sort(route.claims.begin(), route.claims.end());
      route.claims.erase(std::unique(route.claims.begin(), route.claims.end()), route.claims.end());
      for (std::int64_t key : route.claims) pairs += claimants[key]++;
      if (pairs > kMaxSharedClaimPairs)
        fail_input(route_where, fmt::format("more than the limit of {} pairs of routes sharing a claim", kMaxSharedClaimPairs));
      group.push_back(std::move(route));
    }
    problem.routes.push_back(std::move(group));
  }
  problem.node_ids = names;
  problem.finalize();
  // The first route of every AGV stays put, and together they must be a feasible plan (the
  // fallback every solver relies on).
  for (const std::vector<int>& row : problem.claim_rows) {
    int first = -1;
    for (int var : row) {
      const int agv = problem.agv_of[var];
      if (var != problem.group_begin[agv]) continue;
      if (first >= 0)
        fail_input(fmt::format("{}: agvs[{}].routes[0]", source, agv),
                   fmt::format("shares a claim with agvs[{}].routes[0]; the first routes (stay put) of all AGVs must "
                               "be free of conflicts",
                               first));
      first = agv;
    }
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
