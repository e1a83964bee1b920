#include "control/faults.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "util/errors.hpp"
#include "util/files.hpp"
#include "util/rng.hpp"

namespace agvroute {

namespace {

constexpr int kMaxSteps = 1'000'000'000;

int node_of(const nlohmann::json& value, const Plant& plant, const std::string& where) {
  const int index = plant.find(value);
  if (index < 0) fail_input(where, "unknown node id " + value.dump());
  return index;
}

int step_of(const nlohmann::json& object, const char* key, int fallback, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end()) {
    if (fallback < 0) fail_input(where, fmt::format("missing \"{}\"", key));
    return fallback;
  }
  if (!it->is_number_integer() || it->get<long long>() < 0 || it->get<long long>() > kMaxSteps)
    fail_input(where, fmt::format("\"{}\" must be a step between 0 and {}, got {}", key, kMaxSteps, it->dump()));
  return static_cast<int>(it->get<long long>());
}

}  // namespace

void check_faults(const FaultConfig& f, const Plant& plant, int agvs) {
  if (!(f.delay_prob >= 0 && f.delay_prob <= 1)) fail_input("--delay-prob", "must be a probability in [0, 1]");
  if (!(f.breakdown_rate >= 0 && f.breakdown_rate <= 3600))
    fail_input("--breakdown-rate", "must be between 0 and 3600 breakdowns per AGV-hour");
  if (f.breakdown_min_steps < 1 || f.breakdown_max_steps < f.breakdown_min_steps || f.breakdown_max_steps > kMaxSteps)
    fail_input("--breakdown-steps", fmt::format("needs 1 <= MIN <= MAX <= {}", kMaxSteps));
  if (f.latency_steps < 0 || f.latency_steps > 10'000) fail_input("--latency-steps", "must be between 0 and 10000");
  if (f.release_after_steps < 0) fail_input("--release-after", "must be at least 0");
  if (!(f.person_rate >= 0 && f.person_rate <= 36000))
    fail_input("--person-rate", "must be between 0 and 36000 events per hour");
  if (f.person_min_steps < 1 || f.person_max_steps < f.person_min_steps || f.person_max_steps > kMaxSteps)
    fail_input("--person-steps", fmt::format("needs 1 <= MIN <= MAX <= {}", kMaxSteps));
  for (const ScheduledBreakdown& b : f.scheduled_breakdowns)
    if (b.agv < 0 || b.agv >= agvs) fail_input("--break-down", fmt::format("there is no AGV {} (AGVs 0..{})", b.agv, agvs - 1));
  for (const ManualMove& m : f.manual_moves) {
    if (m.agv < 0 || m.agv >= agvs) fail_input("--manual-move", fmt::format("there is no AGV {} (AGVs 0..{})", m.agv, agvs - 1));
    if (m.node < 0 || m.node >= plant.num_nodes()) fail_input("--manual-move", "unknown node");
  }
}

std::vector<BlockedWindow> load_blocked_windows(const std::filesystem::path& path, const Plant& plant) {
  const std::string source = path.string();
  const nlohmann::json doc = read_json_file(path);
  if (!doc.is_object() || !doc.contains("blocked") || !doc["blocked"].is_array())
    fail_input(source, "expected {\"blocked\": [...]}");
  std::vector<BlockedWindow> windows;
  for (std::size_t k = 0; k < doc["blocked"].size(); ++k) {
    const std::string where = fmt::format("{}: blocked[{}]", source, k);
    const auto& item = doc["blocked"][k];
    if (!item.is_object()) fail_input(where, "must be an object");
    BlockedWindow w;
    if (item.contains("node") == item.contains("edge")) fail_input(where, "needs either \"node\" or \"edge\"");
    if (item.contains("node")) {
      w.node = node_of(item["node"], plant, where);
    } else {
      const auto& edge = item["edge"];
      if (!edge.is_array() || edge.size() != 2) fail_input(where, "\"edge\" must be [from, to]");
      const int u = node_of(edge[0], plant, where), v = node_of(edge[1], plant, where);
      int arc = plant.arc_between(u, v);
      if (arc < 0) arc = plant.arc_between(v, u);
      if (arc < 0) fail_input(where, "no road joins the edge's two nodes");
      w.segment = plant.arc(arc).segment;
    }
    w.from = step_of(item, "from", 0, where);
    w.to = step_of(item, "to", -1, where);
    if (w.to <= w.from) fail_input(where, "\"to\" must come after \"from\"");
    windows.push_back(w);
  }
  return windows;
}

ScheduledBreakdown parse_breakdown(const std::string& text) {
  long long parts[3];
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int k = 0; k < 3; ++k) {
    auto [next, ec] = std::from_chars(p, end, parts[k]);
    if (ec != std::errc() || (k < 2 ? next == end || *next != ',' : next != end))
      fail_input("--break-down", "expected T,AGV,STEPS (whole numbers), got \"" + text + "\"");
    p = next + 1;
  }
  if (parts[0] < 1 || parts[0] > kMaxSteps) fail_input("--break-down", "T must be a step between 1 and 1000000000");
  if (parts[1] < 0 || parts[1] > INT32_MAX) fail_input("--break-down", "AGV must be an AGV number");
  if (parts[2] < 1 || parts[2] > kMaxSteps) fail_input("--break-down", "STEPS must be between 1 and 1000000000");
  return {static_cast<int>(parts[0]), static_cast<int>(parts[1]), static_cast<int>(parts[2])};
}

ManualMove parse_manual_move(const std::string& text, const Plant& plant) {
  long long parts[2];
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (long long& part : parts) {
    auto [next, ec] = std::from_chars(p, end, part);
    if (ec != std::errc() || next == end || *next != ',')
      fail_input("--manual-move", "expected T,AGV,NODE (T and AGV whole numbers), got \"" + text + "\"");
    p = next + 1;
  }
  if (parts[0] < 1 || parts[0] > kMaxSteps) fail_input("--manual-move", "T must be a step between 1 and 1000000000");
  if (parts[1] < 0 || parts[1] > INT32_MAX) fail_input("--manual-move", "AGV must be an AGV number");
  const std::string_view id(p, static_cast<std::size_t>(end - p));
  const int node = plant.find_text(id);
  if (node < 0) fail_input("--manual-move", fmt::format("unknown node id \"{}\"", id));
  return {static_cast<int>(parts[0]), static_cast<int>(parts[1]), node};
}

std::vector<BlockedWindow> person_windows(const FaultConfig& f, const Plant& plant, int steps, std::uint64_t seed,
                                          double step_seconds) {
  std::vector<BlockedWindow> windows;
  if (f.person_rate <= 0) return windows;
  const double per_step = f.person_rate * step_seconds / 3600.0;
  const auto span = static_cast<std::uint64_t>(f.person_max_steps - f.person_min_steps + 1);
  Rng rng(seed);
  for (int t = 1; t <= steps; ++t) {
    if (rng.uniform() >= per_step) continue;
    const int node = static_cast<int>(rng.below(static_cast<std::uint64_t>(plant.num_nodes())));
    const int duration = f.person_min_steps + static_cast<int>(rng.below(span));
    windows.push_back({node, -1, t, t + duration});
  }
  return windows;
}

FaultModel::FaultModel(const FaultConfig& config, const Plant& plant, int agvs, std::uint64_t seed,
                       double step_seconds)
    : config_(config), seed_(seed), breakdown_per_step_(config.breakdown_rate * step_seconds / 3600.0),
      delayed_(agvs, false), broken_until_(agvs, 0), broken_from_(agvs, 0),
      node_blocked_(plant.num_nodes(), false), segment_blocked_(plant.num_segments(), false) {}

void FaultModel::draw(int t, FaultLog& log) {
  for (const ScheduledBreakdown& b : config_.scheduled_breakdowns)
    if (b.t == t && !broken(b.agv, t)) {
      broken_from_[b.agv] = t;
      broken_until_[b.agv] = t + b.steps;
      log.breakdowns.push_back({b.agv, t, t + b.steps});
    }
  if (config_.delay_prob <= 0 && config_.breakdown_rate <= 0) return;
  Rng rng(derive_seed(seed_, static_cast<std::uint64_t>(t)));
  const auto span = static_cast<std::uint64_t>(config_.breakdown_max_steps - config_.breakdown_min_steps + 1);
  for (std::size_t i = 0; i < delayed_.size(); ++i) {
    const double u_delay = rng.uniform(), u_break = rng.uniform();
    const int duration = config_.breakdown_min_steps + static_cast<int>(rng.below(span));
    delayed_[i] = u_delay < config_.delay_prob;
    if (!broken(static_cast<int>(i), t) && u_break < breakdown_per_step_) {
      broken_from_[i] = t;
      broken_until_[i] = t + duration;
      log.breakdowns.push_back({static_cast<int>(i), t, t + duration});
    }
  }
}

void FaultModel::update_blocked(int t) {
  if (blocked_for_ == t) return;
  blocked_for_ = t;
  std::fill(node_blocked_.begin(), node_blocked_.end(), false);
  std::fill(segment_blocked_.begin(), segment_blocked_.end(), false);
  for (const BlockedWindow& w : config_.blocked)
    if (w.from <= t && t < w.to) (w.node >= 0 ? node_blocked_[w.node] : segment_blocked_[w.segment]) = true;
}

const std::vector<bool>& FaultModel::node_blocked(int t) {
  update_blocked(t);
  return node_blocked_;
}

const std::vector<bool>& FaultModel::segment_blocked(int t) {
  update_blocked(t);
  return segment_blocked_;
}

std::vector<BlockedResource> FaultModel::blocked_at(int t) const {
  std::vector<BlockedResource> list;
  for (const BlockedWindow& w : config_.blocked)
    if (w.from <= t && t < w.to) list.push_back({w.node, w.segment, w.to - t});
  return list;
}

namespace {

nlohmann::json blocked_json(const FaultConfig& f, const Plant& plant) {
  nlohmann::json blocked = nlohmann::json::array();
  for (const BlockedWindow& w : f.blocked) {
    nlohmann::json item{{"from", w.from}, {"to", w.to}};
    if (w.node >= 0) item["node"] = plant.id_json(w.node);
    else item["segment"] = w.segment;
    blocked.push_back(item);
  }
  return blocked;
}

}  // namespace

nlohmann::json faults_json(const FaultConfig& f, const FaultLog& log, const Plant& plant) {
  int moves_done = 0;
  for (const auto& m : log.manual_moves) moves_done += m.done;
  return {{"delay_prob", f.delay_prob},
          {"breakdown_rate_per_agv_hour", f.breakdown_rate},
          {"breakdown_steps", {f.breakdown_min_steps, f.breakdown_max_steps}},
          {"blocked", blocked_json(f, plant)},
          {"person_rate_per_hour", f.person_rate},
          {"person_steps", {f.person_min_steps, f.person_max_steps}},
          {"latency_steps", f.latency_steps},
          {"release_after_steps", f.release_after_steps},
          {"delays", log.delays.size()},
          {"breakdowns", log.breakdowns.size()},
          {"interlock_holds", log.holds.size()},
          {"manual_moves", {{"asked", log.manual_moves.size()}, {"done", moves_done}}},
          {"released_tasks", log.released_tasks},
          {"max_stall_periods_not_fault_bound", log.max_stall_not_fault_bound},
          {"max_stall_periods_not_next_to_fault", log.max_stall_not_next_to_fault}};
}

nlohmann::json fault_trace_json(const FaultConfig& f, const FaultLog& log, const Plant& plant) {
  nlohmann::json breakdowns = nlohmann::json::array(), moves = nlohmann::json::array();
  for (const auto& b : log.breakdowns) breakdowns.push_back({{"agv", b.agv}, {"from", b.from}, {"to", b.to}});
  for (const auto& m : log.manual_moves)
    moves.push_back({{"t", m.t}, {"agv", m.agv}, {"node", plant.id_json(m.node)}, {"done", m.done}});
  nlohmann::json delays = nlohmann::json::array(), holds = nlohmann::json::array();
  for (const auto& [t, agv] : log.delays) delays.push_back({t, agv});
  for (const auto& [t, agv] : log.holds) holds.push_back({t, agv});
  return {{"delays", delays}, {"holds", holds}, {"breakdowns", breakdowns}, {"blocked", blocked_json(f, plant)},
          {"manual_moves", moves}};
}

}  // namespace agvroute
