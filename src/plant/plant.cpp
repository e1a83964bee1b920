#include "plant/plant.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string_view>

#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute {

namespace embedded {
extern const std::string_view default_plant_json;
}

namespace {

using nlohmann::json;

constexpr double kMaxCoordinate = 1e9;  // metres

// A JSON value as it appears in a message: its JSON text, cut short when long.
std::string shown(const json& value) {
  std::string text = value.dump();
  if (text.size() > 64) text = text.substr(0, 60) + "...";
  return text;
}

const json& require(const json& object, const char* key, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end()) fail_input(where, std::string("missing \"") + key + "\"");
  return *it;
}

// The exact integer a JSON number stands for (a whole float included), saturated to the
// range of long long instead of wrapping; nullopt for anything else.
std::optional<long long> exact_integer(const json& value) {
  if (value.is_number_unsigned()) {
    const std::uint64_t u = value.get<std::uint64_t>();
    return u > static_cast<std::uint64_t>(LLONG_MAX) ? LLONG_MAX : static_cast<long long>(u);
  }
  if (value.is_number_integer()) return value.get<std::int64_t>();
  if (value.is_number_float()) {
    const double d = value.get<double>();
    if (!std::isfinite(d) || std::floor(d) != d) return std::nullopt;
    if (d >= 9e18) return LLONG_MAX;
    if (d <= -9e18) return LLONG_MIN;
    return static_cast<long long>(d);
  }
  return std::nullopt;
}

double coordinate(const json& value, const std::string& where, const char* what) {
  if (!value.is_number()) fail_input(where, std::string(what) + " must be a number, got " + shown(value));
  const double d = value.get<double>();
  if (!std::isfinite(d) || std::abs(d) > kMaxCoordinate)
    fail_input(where, std::string(what) + " must be a number of metres in -1e9..1e9, got " + shown(value));
  return d;
}

bool boolean(const json& object, const char* key, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end()) return false;
  if (!it->is_boolean()) fail_input(where, std::string("\"") + key + "\" must be true or false");
  return it->get<bool>();
}

// An id read from the nodes list: an integer in 0..kMaxIntegerId, or a non-empty string.
struct ParsedId {
  bool is_string = false;
  long long number = 0;
  std::string text;
};

ParsedId parse_id(const json& value, const std::string& where) {
  ParsedId id;
  if (value.is_string()) {
    id.is_string = true;
    id.text = value.get<std::string>();
    if (id.text.empty()) fail_input(where, "\"id\" must not be the empty string");
    return id;
  }
  const auto number = exact_integer(value);
  if (!number || *number < 0 || *number > Plant::kMaxIntegerId)
    fail_input(where, "\"id\" must be a whole number in 0..2147483647 or a non-empty string, got " + shown(value));
  id.number = *number;
  id.text = std::to_string(*number);
  return id;
}

// The canonical decimal form of an integer id ("17", not "017" or "+17"), or nullopt.
std::optional<long long> decimal_id(std::string_view text) {
  if (text.empty() || text.size() > 10 || (text.size() > 1 && text[0] == '0')) return std::nullopt;
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < 0 || value > Plant::kMaxIntegerId)
    return std::nullopt;
  return value;
}

struct ParsedEdge {
  int from = 0, to = 0;  // node indices
  long long length = 1;
  bool two_way = false;
};

}  // namespace

Plant Plant::from_json(const json& doc, const std::string& source) {
  if (!doc.is_object()) fail_input(source, "a plant must be a JSON object");
  Plant plant;
  if (auto it = doc.find("name"); it != doc.end() && it->is_string()) plant.name_ = *it;
  const json& nodes = require(doc, "nodes", source);
  const json& edges = require(doc, "edges", source);
  if (!nodes.is_array() || nodes.empty()) fail_input(source, "\"nodes\" must be a non-empty array");
  if (!edges.is_array()) fail_input(source, "\"edges\" must be an array");
  if (nodes.size() > static_cast<std::size_t>(kMaxNodes))
    fail_input(source, "\"nodes\" has " + std::to_string(nodes.size()) + " entries, more than the limit of " +
                           std::to_string(kMaxNodes) + " nodes");

  // Ids first: one string id makes every id a label (and node numbers indices).
  std::vector<ParsedId> ids(nodes.size());
  bool string_ids = false;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const std::string where = source + ": nodes[" + std::to_string(k) + "]";
    if (!nodes[k].is_object()) fail_input(where, "a node must be an object");
    ids[k] = parse_id(require(nodes[k], "id", where), where);
    string_ids = string_ids || ids[k].is_string;
  }
  auto table = string_ids ? std::make_shared<NodeIdTable>() : nullptr;
  long long max_id = -1;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const std::string where = source + ": nodes[" + std::to_string(k) + "]";
    const json& n = nodes[k];
    const int index = static_cast<int>(k);
    Node node;
    node.id = string_ids ? index : static_cast<int>(ids[k].number);
    node.x = coordinate(require(n, "x", where), where, "\"x\"");
    node.y = coordinate(require(n, "y", where), where, "\"y\"");
    node.station = boolean(n, "station", where);
    node.parking = boolean(n, "parking", where);
    const bool fresh = string_ids ? plant.index_of_text_.emplace(ids[k].text, index).second
                                  : plant.sparse_index_.emplace(node.id, index).second;
    if (!fresh) {
      const int first = string_ids ? plant.index_of_text_.at(ids[k].text) : plant.sparse_index_.at(node.id);
      fail_input(where, "duplicate node id " + ids[k].text + " (also nodes[" + std::to_string(first) + "])");
    }
    if (table) table->push_back(ids[k].is_string ? json(ids[k].text) : json(ids[k].number));
    max_id = std::max(max_id, ids[k].number);
    plant.nodes_.push_back(node);
  }
  plant.ids_ = table;

  // Edges, checked whole before any mid-point is made.
  std::vector<ParsedEdge> parsed(edges.size());
  std::unordered_map<std::int64_t, std::size_t> seen_edges;
  const auto n_given = static_cast<std::int64_t>(nodes.size());
  long long midpoints = 0;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const std::string where = source + ": edges[" + std::to_string(k) + "]";
    const json& e = edges[k];
    if (!e.is_object()) fail_input(where, "an edge must be an object");
    ParsedEdge& edge = parsed[k];
    for (const char* key : {"from", "to"}) {
      const json& id = require(e, key, where);
      if (!id.is_string() && !exact_integer(id))
        fail_input(where, std::string("\"") + key + "\" must be a node id (a whole number or a string), got " +
                              shown(id));
      const int index = plant.find(id);
      if (index < 0) fail_input(where, "unknown node id " + shown(id));
      (key[0] == 'f' ? edge.from : edge.to) = index;
    }
    if (edge.from == edge.to) fail_input(where, "an edge must join two different nodes");
    if (auto it = e.find("length"); it != e.end()) {
      const auto length = exact_integer(*it);
      if (!length) fail_input(where, "\"length\" must be a whole number, got " + shown(*it));
      if (*length < 1) fail_input(where, "\"length\" must be a positive whole number of metres, got " + shown(*it));
      if (*length > kMaxNodes)
        fail_input(where, "\"length\" " + shown(*it) + " is more than the limit of " + std::to_string(kMaxNodes) +
                              " metres");
      edge.length = *length;
    }
    edge.two_way = boolean(e, "bidirectional", where);
    for (auto [u, v] : {std::pair{edge.from, edge.to}, std::pair{edge.to, edge.from}}) {
      if (u == edge.to && !edge.two_way) break;
      if (auto [it, fresh] = seen_edges.emplace(u * n_given + v, k); !fresh)
        fail_input(where, "duplicate edge " + plant.id_text(u) + " -> " + plant.id_text(v) + " (also edges[" +
                              std::to_string(it->second) + "])");
    }
    midpoints += edge.length - 1;
    if (n_given + midpoints > kMaxNodes)
      fail_input(where, "the edges' lengths make more than " + std::to_string(kMaxNodes) +
                            " nodes (every metre past the first is a mid-point node)");
    if (!string_ids && max_id + midpoints > kMaxIntegerId)
      fail_input(where, "mid-point ids would pass " + std::to_string(kMaxIntegerId) +
                            " (they continue after the largest id, " + std::to_string(max_id) + ")");
  }

  // Unit arcs; a long edge is split through new mid-points shared by both directions.
  plant.nodes_.reserve(static_cast<std::size_t>(n_given + midpoints));
  if (table) table->reserve(static_cast<std::size_t>(n_given + midpoints));
  long long next_id = max_id + 1;
  for (std::size_t k = 0; k < parsed.size(); ++k) {
    const ParsedEdge& edge = parsed[k];
    const int length = static_cast<int>(edge.length);
    std::vector<int> chain{edge.from};
    const Node a = plant.nodes_[edge.from], b = plant.nodes_[edge.to];
    const std::string stem = table ? plant.id_text(edge.from) + "~" + plant.id_text(edge.to) + "/" : "";
    for (int m = 1; m < length; ++m) {
      const int index = plant.num_nodes();
      Node mid;
      mid.id = table ? index : static_cast<int>(next_id++);
      mid.x = a.x + (b.x - a.x) * m / length;
      mid.y = a.y + (b.y - a.y) * m / length;
      mid.midpoint = true;
      if (table) {
        std::string name = stem + std::to_string(m);
        if (!plant.index_of_text_.emplace(name, index).second)
          fail_input(source + ": edges[" + std::to_string(k) + "]",
                     "mid-point id \"" + name + "\" is already the id of another node");
        table->push_back(std::move(name));
      }
      chain.push_back(index);
      plant.nodes_.push_back(mid);
    }
    chain.push_back(edge.to);
    for (std::size_t c = 0; c + 1 < chain.size(); ++c) {
      plant.arcs_.push_back({chain[c], chain[c + 1], -1});
      if (edge.two_way) plant.arcs_.push_back({chain[c + 1], chain[c], -1});
    }
  }
  plant.finish(source);
  return plant;
}

void Plant::finish(const std::string& source) {
  const int n = num_nodes();
  if (!ids_) {
    // Integer ids: a dense number -> index vector when the ids are compact, else a hash map.
    long long max_id = 0;
    for (const Node& node : nodes_) max_id = std::max<long long>(max_id, node.id);
    sparse_index_.clear();
    dense_index_.clear();
    if (max_id < 2LL * n + 1024) {
      dense_index_.assign(static_cast<std::size_t>(max_id) + 1, -1);
      for (int i = 0; i < n; ++i) dense_index_[nodes_[i].id] = i;
    } else {
      sparse_index_.reserve(n);
      for (int i = 0; i < n; ++i) sparse_index_.emplace(nodes_[i].id, i);
    }
  }

  out_arcs_.assign(n, {});
  in_arcs_.assign(n, {});
  std::unordered_map<std::int64_t, int> segment_of;
  segment_of.reserve(arcs_.size());
  segment_two_way_.clear();
  num_segments_ = 0;
  for (int a = 0; a < num_arcs(); ++a) {
    Arc& arc = arcs_[a];
    const auto key = std::minmax(arc.from, arc.to);
    auto [it, fresh] = segment_of.emplace(static_cast<std::int64_t>(key.first) * n + key.second, num_segments_);
    if (fresh) {
      ++num_segments_;
      segment_two_way_.push_back(false);
    } else {
      segment_two_way_[it->second] = true;
    }
    arc.segment = it->second;
    out_arcs_[arc.from].push_back(a);
    in_arcs_[arc.to].push_back(a);
  }
  stations_.clear();
  for (int i = 0; i < n; ++i)
    if (nodes_[i].station) stations_.push_back(i);
  if (stations_.size() < 2) fail_input(source, "a plant needs at least two station nodes");

  check_stations_reachable(source);
}

// Every node must reach every station, or an AGV could be stranded with a task it cannot do.
// Linear: every node reaches every station exactly when every node reaches the first station
// s0 (one backward search from s0) and s0 reaches every station (one forward search).
void Plant::check_stations_reachable(const std::string& source) const {
  const int n = num_nodes();
  const int s0 = stations_.front();
  auto search = [&](bool forward) {
    std::vector<bool> seen(n, false);
    std::vector<int> stack{s0};
    seen[s0] = true;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int a : forward ? out_arcs_[v] : in_arcs_[v]) {
        const int w = forward ? arcs_[a].to : arcs_[a].from;
        if (!seen[w]) {
          seen[w] = true;
          stack.push_back(w);
        }
      }
    }
    return seen;
  };
  const std::vector<bool> reaches_s0 = search(false);
  for (int v = 0; v < n; ++v)
    if (!reaches_s0[v])
      fail_input(source, "node " + id_text(v) + ": station " + id_text(s0) + " cannot be reached from it");
  const std::vector<bool> from_s0 = search(true);
  for (int s : stations_)
    if (!from_s0[s]) fail_input(source, "node " + id_text(s0) + ": station " + id_text(s) + " cannot be reached from it");
}

Plant Plant::load(const std::filesystem::path& path) {
  return from_json(read_json_file(path), path.string());
}

Plant Plant::default_plant() {
  return from_json(json::parse(embedded::default_plant_json), "built-in default plant");
}

json Plant::to_json() const {
  json nodes = json::array();
  for (int v = 0; v < num_nodes(); ++v) {
    const Node& node = nodes_[v];
    json n = {{"id", id_json(v)}, {"x", node.x}, {"y", node.y}};
    if (node.station) n["station"] = true;
    if (node.parking) n["parking"] = true;
    nodes.push_back(std::move(n));
  }
  json edges = json::array();
  std::vector<bool> written(num_segments_, false);
  for (const Arc& arc : arcs_) {
    if (segment_two_way_[arc.segment]) {
      if (written[arc.segment]) continue;
      written[arc.segment] = true;
      edges.push_back({{"from", id_json(arc.from)}, {"to", id_json(arc.to)}, {"bidirectional", true}});
    } else {
      edges.push_back({{"from", id_json(arc.from)}, {"to", id_json(arc.to)}});
    }
  }
  return {{"name", name_}, {"nodes", nodes}, {"edges", edges}};
}

json Plant::id_json(int index) const {
  return ids_ ? (*ids_)[index] : json(nodes_[index].id);
}

std::string Plant::id_text(int index) const {
  if (!ids_) return std::to_string(nodes_[index].id);
  const json& id = (*ids_)[index];
  return id.is_string() ? id.get<std::string>() : id.dump();
}

int Plant::index_of(int number) const {
  if (ids_) return number >= 0 && number < num_nodes() ? number : -1;
  if (!dense_index_.empty()) return number >= 0 && number < static_cast<int>(dense_index_.size()) ? dense_index_[number] : -1;
  const auto it = sparse_index_.find(number);
  return it == sparse_index_.end() ? -1 : it->second;
}

int Plant::find(const json& id) const {
  if (id.is_string()) return find_text(id.get_ref<const std::string&>());
  const auto number = exact_integer(id);
  if (!number || *number < 0 || *number > kMaxIntegerId) return -1;
  if (ids_) return find_text(std::to_string(*number));
  return index_of(static_cast<int>(*number));
}

int Plant::find_text(std::string_view text) const {
  if (ids_) {
    const auto it = index_of_text_.find(std::string(text));
    return it == index_of_text_.end() ? -1 : it->second;
  }
  const auto number = decimal_id(text);
  return number ? index_of(static_cast<int>(*number)) : -1;
}

int Plant::arc_between(int u, int v) const {
  for (int a : out_arcs_[u])
    if (arcs_[a].to == v) return a;
  return -1;
}

struct DistanceTable::Storage {
  std::mutex mutex;
  std::vector<std::unique_ptr<std::uint16_t[]>> narrow_rows;  // by goal, null where not held
  std::vector<std::unique_ptr<int[]>> wide_rows;
  int held = 0;
  std::vector<int> queue;  // the search's scratch, reused under the mutex
};

DistanceTable::DistanceTable(const Plant& plant)
    : num_nodes_(plant.num_nodes()),
      narrow_(plant.num_nodes() < kNarrowUnreachable),
      in_begin_(plant.num_nodes() + 1, 0),
      station_(plant.num_nodes(), false),
      row_(new std::atomic<const void*>[plant.num_nodes()]),
      storage_(std::make_unique<Storage>()) {
  for (int v = 0; v < num_nodes_; ++v) {
    in_begin_[v + 1] = in_begin_[v] + static_cast<int>(plant.in_arcs(v).size());
    station_[v] = plant.node(v).station;
    row_[v].store(nullptr, std::memory_order_relaxed);
  }
  (narrow_ ? storage_->narrow_rows.resize(num_nodes_) : storage_->wide_rows.resize(num_nodes_));
  in_from_.reserve(in_begin_.back());
  for (int v = 0; v < num_nodes_; ++v)
    for (int a : plant.in_arcs(v)) in_from_.push_back(plant.arc(a).from);
}

DistanceTable::~DistanceTable() = default;

namespace {
// One backward breadth-first search from `goal`, written straight into the row (Value: 2 or
// 4 bytes); `queue` is scratch.
template <class Value>
void breadth_first_row(int goal, int num_nodes, const std::vector<int>& in_begin, const std::vector<int>& in_from,
                       Value unreached, Value* row, std::vector<int>& queue) {
  std::fill(row, row + num_nodes, unreached);
  queue.resize(num_nodes);
  std::size_t tail = 0;
  queue[tail++] = goal;
  row[goal] = 0;
  for (std::size_t head = 0; head < tail; ++head) {
    const int v = queue[head];
    const Value next = static_cast<Value>(row[v] + 1);
    for (int k = in_begin[v]; k < in_begin[v + 1]; ++k) {
      const int u = in_from[k];
      if (row[u] == unreached) {
        row[u] = next;
        queue[tail++] = u;
      }
    }
  }
}
}  // namespace

const void* DistanceTable::fill(int goal) const {
  std::lock_guard lock(storage_->mutex);
  if (const void* done = row_[goal].load(std::memory_order_acquire)) return done;  // filled meanwhile
  const void* row = nullptr;
  if (narrow_) {  // every distance is below num_nodes_ < kNarrowUnreachable
    std::unique_ptr<std::uint16_t[]> narrow(new std::uint16_t[num_nodes_]);
    breadth_first_row<std::uint16_t>(goal, num_nodes_, in_begin_, in_from_, kNarrowUnreachable, narrow.get(),
                                     storage_->queue);
    row = narrow.get();
    storage_->narrow_rows[goal] = std::move(narrow);
  } else {
    std::unique_ptr<int[]> wide(new int[num_nodes_]);
    breadth_first_row<int>(goal, num_nodes_, in_begin_, in_from_, kUnreachable, wide.get(), storage_->queue);
    row = wide.get();
    storage_->wide_rows[goal] = std::move(wide);
  }
  ++storage_->held;
  row_[goal].store(row, std::memory_order_release);
  return row;
}

int DistanceTable::rows_filled() const {
  std::lock_guard lock(storage_->mutex);
  return storage_->held;
}

void DistanceTable::keep_rows(const std::vector<int>& goals) {
  std::lock_guard lock(storage_->mutex);
  std::vector<bool> keep(num_nodes_, false);
  for (int g : goals)
    if (g >= 0 && g < num_nodes_) keep[g] = true;
  for (int v = 0; v < num_nodes_; ++v) {
    if (keep[v] || row_[v].load(std::memory_order_relaxed) == nullptr) continue;
    row_[v].store(nullptr, std::memory_order_relaxed);
    if (narrow_) storage_->narrow_rows[v].reset();
    else storage_->wide_rows[v].reset();
    --storage_->held;
  }
}

}  // namespace agvroute
