#include "vda5050/master_control.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include <fmt/format.h>

#include "control/fleet_snapshot.hpp"
#include "control/progress_watch.hpp"
#include "routing/candidates.hpp"
#include "vda5050/topics.hpp"
#include "vda5050/validator.hpp"

namespace agvroute::vda5050 {

using nlohmann::json;

struct MasterControl::Agv {
  Agv(const Plant& plant, const std::string& map_id) : builder(plant, map_id) {}
  std::string manufacturer, serial;
  int node = -1;
  long last_state_ms = -1;
  std::string connection = "ONLINE";
  bool fatal = false;
  bool state_header_known = false, connection_header_known = false;
  std::uint32_t last_state_header = 0, last_connection_header = 0;
  // As reported.
  std::string reported_order;
  std::uint32_t reported_update = 0;
  std::vector<int> reported_released;  // released nodes still ahead
  bool rejected = false;               // reported an error on the master's current order
  long blocked_since = -1;             // its safety field has seen a vehicle ahead since then
  // The master's order.
  OrderBuilder builder;
  std::deque<std::pair<int, std::uint32_t>> released;  // released nodes ahead: (node, sequenceId)
  std::deque<int> wanted;                              // the period's plan, not yet released
  long unconfirmed_since = -1;  // the last update sent is not in a state yet since then
  long last_cancel_ms = std::numeric_limits<long>::min() / 2;
  int orders_started = 0;
  // The task.
  std::optional<Task> task;
  bool loaded = false, action_sent = false;
  int stall = 0, period_start_node = -1;
  ProgressWatch progress;  // periods since it last came closer to its goal
  std::uint32_t out_ids[6] = {};
};

MasterControl::MasterControl(const Plant& plant, MasterConfig config, Link& link)
    : plant_(plant), config_(std::move(config)), link_(link), distances_(plant),
      tasks_(plant, config_.seed,
             config_.tasks ? config_.tasks
                           : (config_.task_topic.empty() ? std::nullopt : std::optional<std::vector<Task>>(std::vector<Task>{}))) {}

MasterControl::~MasterControl() = default;

const std::string& MasterControl::serial(int i) const { return agvs_[i]->serial; }
int MasterControl::node(int i) const { return agvs_[i]->node; }

bool MasterControl::faulted(int i, long now_ms) const {
  const Agv& a = *agvs_[i];
  return a.last_state_ms < 0 || now_ms - a.last_state_ms > config_.stale_ms || a.connection != "ONLINE" || a.fatal;
}

void MasterControl::start() {
  link_.subscribe(fleet_filter(config_.interface_name, config_.manufacturer, TopicKind::state), 0);
  link_.subscribe(fleet_filter(config_.interface_name, config_.manufacturer, TopicKind::connection), 1);
  if (!config_.task_topic.empty()) link_.subscribe(config_.task_topic, 1);
}

bool MasterControl::ignore(const Message& m, const std::string& why) {
  ++stats_.ignored;
  if (on_warning) on_warning(fmt::format("ignored message on {}: {}", m.topic.substr(0, 200), why));
  return false;
}

bool MasterControl::receive(const Message& m, long now_ms) {
  now_ = now_ms;
  ++stats_.messages_in;
  if (m.payload.size() > config_.max_payload)
    return ignore(m, fmt::format("{} bytes, more than {}", m.payload.size(), config_.max_payload));
  if (!config_.task_topic.empty() && m.topic == config_.task_topic) return receive_task(m);
  const auto topic = parse_topic(m.topic);
  if (!topic) return ignore(m, "not a VDA 5050 2.x topic");
  if (topic->interface_name != config_.interface_name) return ignore(m, "another interface");
  if (!config_.manufacturer.empty() && topic->manufacturer != config_.manufacturer) return ignore(m, "another manufacturer");
  if (topic->kind != TopicKind::state && topic->kind != TopicKind::connection)
    return ignore(m, "not a topic the master control reads");
  const json j = json::parse(m.payload, nullptr, false);
  if (j.is_discarded()) return ignore(m, "not JSON");
  if (const auto problems = validate(topic->kind, j); !problems.empty()) return ignore(m, problems.front());
  if (j["manufacturer"] != topic->manufacturer || j["serialNumber"] != topic->serial_number)
    return ignore(m, "manufacturer or serialNumber differs from the topic");
  return topic->kind == TopicKind::state ? receive_state(m, j, now_ms) : receive_connection(m, j);
}

std::vector<int> MasterControl::owners() const {
  std::vector<int> owner(plant_.num_nodes(), -1);
  for (int i = 0; i < size(); ++i) {
    const Agv& a = *agvs_[i];
    owner[a.node] = i;
    for (const auto& [n, s] : a.released) owner[n] = i;
    for (int n : a.reported_released) owner[n] = i;
  }
  return owner;
}

bool MasterControl::receive_state(const Message& m, const json& j, long now_ms) {
  const State s = state_from_json(j);
  const int node = plant_.find_text(s.last_node_id);
  if (node < 0) return ignore(m, "lastNodeId " + s.last_node_id.substr(0, 100) + " is no node of the plant");
  std::vector<int> ahead;
  for (const NodeState& n : s.node_states) {
    if (!n.released) continue;
    const int index = plant_.find_text(n.node_id);
    if (index < 0) return ignore(m, "nodeStates names a node the plant does not have");
    ahead.push_back(index);
  }
  auto it = std::find_if(agvs_.begin(), agvs_.end(), [&](const auto& a) {
    return a->manufacturer == s.header.manufacturer && a->serial == s.header.serial_number;
  });
  Agv* agv = nullptr;
  if (it == agvs_.end()) {
    if (size() >= config_.max_agvs) return ignore(m, "the fleet is full");
    const std::vector<int> owner = owners();
    if (owner[node] >= 0) return ignore(m, "a new AGV on a node another AGV holds");
    agvs_.push_back(std::make_unique<Agv>(plant_, config_.map_id));
    agv = agvs_.back().get();
    agv->manufacturer = s.header.manufacturer;
    agv->serial = s.header.serial_number;
    if (const auto early = early_connections_.find(agv->manufacturer + "/" + agv->serial); early != early_connections_.end()) {
      agv->connection = early->second.first;
      early_connections_.erase(early);
    }
  } else {
    agv = it->get();
    if (agv->state_header_known && s.header.header_id <= agv->last_state_header)
      return ignore(m, fmt::format("headerId {} is not above {}", s.header.header_id, agv->last_state_header));
  }
  Agv& a = *agv;
  a.state_header_known = true;
  a.last_state_header = s.header.header_id;
  a.node = node;
  a.last_state_ms = now_ms;
  a.reported_order = s.order_id;
  a.reported_update = s.order_update_id;
  a.reported_released = std::move(ahead);
  if (!s.field_violation) a.blocked_since = -1;
  else if (a.blocked_since < 0) a.blocked_since = now_ms;
  a.fatal = std::any_of(s.errors.begin(), s.errors.end(), [](const Error& e) { return e.level == "FATAL"; });
  const bool was_rejected = a.rejected;
  a.rejected = a.builder.active() && std::any_of(s.errors.begin(), s.errors.end(), [&](const Error& e) {
    return std::any_of(e.references.begin(), e.references.end(), [&](const ErrorReference& r) {
      return r.key == "orderId" && r.value == a.builder.order_id();
    });
  });
  if (a.rejected && !was_rejected) ++stats_.rejections;
  if (a.builder.active() && s.order_id == a.builder.order_id()) {
    while (!a.released.empty() && a.released.front().second <= s.last_node_sequence_id) a.released.pop_front();
    if (s.order_update_id == a.builder.order_update_id()) a.unconfirmed_since = -1;
  }
  if (a.task && a.action_sent) {
    const std::string id = fmt::format("t{}-{}", a.task->id, a.loaded ? "drop" : "pick");
    for (const ActionState& as : s.action_states) {
      if (as.action_id != id) continue;
      if (as.status == "FINISHED") {
        a.action_sent = false;
        if (!a.loaded) {
          a.loaded = true;
        } else {
          a.task.reset();
          a.loaded = false;
          ++stats_.completed_tasks;
        }
      } else if (as.status == "FAILED") {
        a.action_sent = false;
      }
      break;
    }
  }
  return true;
}

bool MasterControl::receive_connection(const Message& m, const json& j) {
  const Connection c = connection_from_json(j);
  auto it = std::find_if(agvs_.begin(), agvs_.end(), [&](const auto& a) {
    return a->manufacturer == c.header.manufacturer && a->serial == c.header.serial_number;
  });
  if (it == agvs_.end()) {
    // Kept until its first state arrives (one entry per AGV, as many as the fleet may have).
    const std::string key = c.header.manufacturer + "/" + c.header.serial_number;
    if (early_connections_.size() >= static_cast<std::size_t>(config_.max_agvs) && !early_connections_.count(key))
      return ignore(m, "connection of an unknown AGV, and too many of them");
    early_connections_[key] = {c.connection_state, now_};
    return true;
  }
  Agv& a = **it;
  // A restarted AGV counts its headerIds from 0 again: ONLINE starts afresh.
  if (c.connection_state != "ONLINE" && a.connection_header_known && c.header.header_id <= a.last_connection_header &&
      c.header.header_id != 0)
    return ignore(m, fmt::format("headerId {} is not above {}", c.header.header_id, a.last_connection_header));
  a.connection_header_known = true;
  a.last_connection_header = c.header.header_id;
  a.connection = c.connection_state;
  if (c.connection_state == "ONLINE") a.state_header_known = false;
  return true;
}

bool MasterControl::receive_task(const Message& m) {
  const json j = json::parse(m.payload, nullptr, false);
  if (!j.is_object() || !j.contains("pickup") || !j.contains("dropoff")) return ignore(m, "a task is {\"pickup\", \"dropoff\"}");
  const int pickup = plant_.find(j["pickup"]), dropoff = plant_.find(j["dropoff"]);
  if (pickup < 0 || dropoff < 0 || !plant_.node(pickup).station || !plant_.node(dropoff).station)
    return ignore(m, "pickup and dropoff must be stations of the plant");
  Task task;
  task.id = j.contains("id") && j["id"].is_number_integer() ? j["id"].get<int>() : next_task_id_++;
  task.pickup = plant_.node(pickup).id;
  task.dropoff = plant_.node(dropoff).id;
  queued_tasks_.push_back(task);
  return true;
}

std::optional<Task> MasterControl::next_task() {
  if (!queued_tasks_.empty()) {
    Task t = queued_tasks_.front();
    queued_tasks_.pop_front();
    return t;
  }
  return tasks_.next();
}

void MasterControl::send(Agv& a, TopicKind kind, json body) {
  body["headerId"] = a.out_ids[static_cast<int>(kind)]++;
  body["timestamp"] = timestamp_now();
  body["version"] = kVersion;
  body["manufacturer"] = a.manufacturer;
  body["serialNumber"] = a.serial;
  const Message m{topic_name({config_.interface_name, a.manufacturer, a.serial, kind}), body.dump()};
  ++stats_.messages_out;
  if (!link_.publish(m.topic, m.payload, 0, false)) ++stats_.send_failures;
  if (on_send) on_send(m);
}

std::vector<Action> MasterControl::goal_action(Agv& a, int node) {
  if (!a.task || a.action_sent) return {};
  const int goal = plant_.index_of(a.loaded ? a.task->dropoff : a.task->pickup);
  if (node != goal) return {};
  a.action_sent = true;
  const std::string type = a.loaded ? "drop" : "pick";
  return {Action{type, fmt::format("t{}-{}", a.task->id, type), "HARD",
                 {{"stationId", plant_.id_text(node)}, {"taskId", a.task->id}}}};
}

void MasterControl::release(long now_ms) {
  now_ = now_ms;
  // current[n]: the AGV standing on n; ahead[n]: the AGV n is released to (or reported so).
  // Reports from different AGVs may arrive out of order, so that two seem to stand on one node
  // for a moment (one has left it, the other's report came first): such a node is taken.
  std::vector<int> current(plant_.num_nodes(), -1), ahead(plant_.num_nodes(), -1), standing(plant_.num_nodes(), 0);
  for (int i = 0; i < size(); ++i) {
    const Agv& a = *agvs_[i];
    current[a.node] = i;
    ++standing[a.node];
    for (const auto& [n, s] : a.released) ahead[n] = i;
    for (int n : a.reported_released) ahead[n] = i;
  }
  // The node AGV b drives to next, -1 if none.
  auto next_of = [&](int b) {
    const Agv& B = *agvs_[b];
    if (!B.reported_released.empty()) return B.reported_released.front();
    return B.released.empty() ? -1 : B.released.front().first;
  };
  // Whether the chain of AGVs each following the next, from b, comes back to `target` (a swap
  // or a ring would wait for itself) or is too long to trust.
  auto chain_reaches = [&](int b, int target) {
    for (int hop = 0; hop < 8; ++hop) {
      const int next = next_of(b);
      const int c = next < 0 ? -1 : current[next];
      if (c < 0 || c == b) return false;
      if (c == target) return true;
      b = c;
    }
    return true;
  };
  // A node may be released to AGV i if nobody else has it released, and nobody stands on it or
  // the AGV on it is about to leave it (working, with a released node ahead) along a chain that
  // does not come back to i: i then follows it, its safety field keeping the distance.
  auto may_take = [&](int n, int i) {
    if (ahead[n] >= 0 && ahead[n] != i) return false;
    const int c = current[n];
    if (c < 0 || (c == i && standing[n] == 1)) return true;
    if (standing[n] > 1) return false;
    return !faulted(c, now_ms) && next_of(c) >= 0 && !chain_reaches(c, i);
  };
  for (int i = 0; i < size(); ++i) {
    Agv& a = *agvs_[i];
    if (a.wanted.empty() || faulted(i, now_ms)) continue;
    if (!a.builder.active() && !a.reported_released.empty()) continue;  // wait until it stands
    int prev = a.builder.active() ? a.builder.base_end() : a.node;
    std::vector<RouteNode> base;
    while (!a.wanted.empty()) {
      const int n = a.wanted.front();
      if (n == prev) {
        a.wanted.pop_front();
        continue;
      }
      if (plant_.arc_between(prev, n) < 0) {
        a.wanted.clear();
        break;
      }
      if (!may_take(n, i)) break;
      ahead[n] = i;
      base.push_back({n, goal_action(a, n)});
      prev = n;
      a.wanted.pop_front();
    }
    if (base.empty()) continue;
    // The horizon: the rest of the plan, then the preferred path on to the goal.
    std::vector<int> horizon;
    int last = prev;
    for (int n : a.wanted) {
      if (plant_.arc_between(last, n) < 0) break;
      horizon.push_back(n);
      last = n;
    }
    if (a.task) {
      const int goal = plant_.index_of(a.loaded ? a.task->dropoff : a.task->pickup);
      const std::vector<int> path = preferred_path(plant_, distances_, last, goal);
      for (std::size_t k = 1; k < path.size() && static_cast<int>(horizon.size()) < config_.horizon_nodes; ++k)
        horizon.push_back(path[k]);
    }
    Order order;
    if (!a.builder.active()) {
      order = a.builder.start(fmt::format("{}-{}", a.serial, ++a.orders_started), a.node, {}, base, horizon);
      ++stats_.orders;
    } else {
      order = a.builder.update(base, horizon);
      ++stats_.order_updates;
    }
    for (std::size_t k = 0; k < base.size(); ++k) a.released.emplace_back(base[k].node, a.builder.last_base_sequences()[k]);
    if (a.unconfirmed_since < 0) a.unconfirmed_since = now_ms;
    send(a, TopicKind::order, to_json(order));
  }
}

void MasterControl::pause_fleet(bool pause) {
  for (auto& agv : agvs_) {
    InstantActions act;
    act.actions.push_back({pause ? "startPause" : "stopPause",
                           fmt::format("{}-{}-{}", agv->serial, pause ? "pause" : "resume", stats_.instant_actions), "HARD",
                           {}});
    send(*agv, TopicKind::instant_actions, to_json(act));
    ++stats_.instant_actions;
  }
}

void MasterControl::restart_controller() {
  controller_ = make_controller(config_.solver, config_.solver_options);
  ControllerSetup setup;
  setup.agvs = size();
  setup.seed = config_.seed;
  setup.candidates = config_.candidates;
  setup.traffic = config_.traffic;
  controller_->start(plant_, distances_, setup);
  controller_agvs_ = size();
}

void MasterControl::period(long now_ms) {
  now_ = now_ms;
  const auto started = std::chrono::steady_clock::now();
  ++stats_.periods;
  // An AGV announced ONLINE whose state has not come yet stands somewhere unknown: wait for it
  // (at most stale_ms) before releasing anything.
  for (const auto& [key, early] : early_connections_)
    if (early.first == "ONLINE" && now_ms - early.second <= config_.stale_ms) {
      ++stats_.waiting_periods;
      return;
    }
  if (agvs_.empty()) return;
  std::vector<AgvStatus> status;
  for (int i = 0; i < size(); ++i) {
    Agv& a = *agvs_[i];
    const bool standing = a.reported_released.empty();
    // An order lost on the way or rejected: start afresh once the AGV stands.
    if (a.builder.active() && standing &&
        (a.rejected || (a.unconfirmed_since >= 0 && now_ms - a.unconfirmed_since > config_.resync_ms))) {
      a.builder.reset();
      a.released.clear();
      a.wanted.clear();
      a.unconfirmed_since = -1;
      a.rejected = false;
      a.action_sent = false;
      ++stats_.resyncs;
    }
    // Waiting behind a vehicle that will not move on (it was thought to be leaving when the
    // node was released, but reports were lost, or it broke down): cancel, and plan afresh.
    if (a.builder.active() && a.blocked_since >= 0 && now_ms - a.blocked_since > config_.resync_ms &&
        now_ms - a.last_cancel_ms > config_.resync_ms && !faulted(i, now_ms)) {
      InstantActions cancel;
      cancel.actions.push_back({"cancelOrder", fmt::format("{}-cancel-{}", a.serial, stats_.periods), "HARD", {}});
      send(a, TopicKind::instant_actions, to_json(cancel));
      ++stats_.instant_actions;
      ++stats_.cancels;
      a.last_cancel_ms = now_ms;
      a.builder.reset();
      a.released.clear();
      a.wanted.clear();
      a.unconfirmed_since = -1;
      a.action_sent = false;
    }
    // An order the master does not know is under way: cancel it.
    if (!standing && (!a.builder.active() || a.reported_order != a.builder.order_id()) && !faulted(i, now_ms) &&
        now_ms - a.last_cancel_ms > config_.resync_ms) {
      InstantActions cancel;
      cancel.actions.push_back({"cancelOrder", fmt::format("{}-cancel-{}", a.serial, stats_.periods), "HARD", {}});
      send(a, TopicKind::instant_actions, to_json(cancel));
      ++stats_.instant_actions;
      a.last_cancel_ms = now_ms;
    }
    const bool fault = faulted(i, now_ms);
    if (!fault && !a.task) {
      a.task = next_task();
      a.loaded = false;
      a.action_sent = false;
      if (a.task) ++stats_.assigned_tasks;
    }
    const int decision = a.builder.active() && !a.released.empty() ? a.released.back().first : a.node;
    int goal = -1, next_goal = -1;
    if (a.task) {
      goal = plant_.index_of(a.loaded ? a.task->dropoff : a.task->pickup);
      if (!a.loaded) next_goal = plant_.index_of(a.task->dropoff);
    }
    // At the goal with nothing left to drive: the pick or drop goes as an instant action.
    if (!fault && goal == a.node && a.released.empty() && standing && !a.action_sent) {
      InstantActions act;
      act.actions = goal_action(a, a.node);
      send(a, TopicKind::instant_actions, to_json(act));
      ++stats_.instant_actions;
    }
    a.stall = a.task && a.node == a.period_start_node ? a.stall + 1 : 0;
    a.period_start_node = a.node;
    AgvStatus st;
    st.node = decision;
    st.goal = goal;
    st.next_goal = next_goal;
    st.loaded = a.loaded;
    st.stall_periods = a.stall;
    st.no_progress_periods = fault ? a.progress.periods() : a.progress.update(distances_, a.node, goal);
    st.broken_steps = fault ? config_.fault_steps : 0;
    status.push_back(st);
  }
  if (controller_agvs_ != size()) restart_controller();
  const int horizon = config_.candidates.horizon;
  const FleetSnapshot snapshot(plant_, distances_, static_cast<int>(stats_.periods - 1),
                               static_cast<int>((stats_.periods - 1) * horizon), std::move(status));
  const PlannedMoves moves = controller_->plan(snapshot);
  for (int i = 0; i < size(); ++i) {
    Agv& a = *agvs_[i];
    a.wanted.clear();
    if (faulted(i, now_ms) || i >= static_cast<int>(moves.nodes.size())) continue;
    for (int n : moves.nodes[i])
      if (n >= 0 && n < plant_.num_nodes()) a.wanted.push_back(n);
  }
  release(now_ms);
  stats_.plan_ms.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
}

}  // namespace agvroute::vda5050
