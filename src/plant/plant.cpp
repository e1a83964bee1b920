#include "plant/plant.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <string_view>

#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute {

namespace embedded {
extern const std::string_view default_plant_json;
}

namespace {

using nlohmann::json;

const json& require(const json& object, const char* key, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end()) fail_input(where, std::string("missing \"") + key + "\"");
  return *it;
}

int whole_number(const json& value, const std::string& where, const char* what) {
  if (value.is_number_integer()) return value.get<int>();
  if (value.is_number_float()) {
    const double d = value.get<double>();
    if (std::floor(d) == d && std::abs(d) < 1e9) return static_cast<int>(d);
    fail_input(where, std::string(what) + " must be a whole number, got " + value.dump());
  }
  fail_input(where, std::string(what) + " must be a whole number, got " + value.dump());
}

double number(const json& value, const std::string& where, const char* what) {
  if (!value.is_number()) fail_input(where, std::string(what) + " must be a number");
  return value.get<double>();
}

bool boolean(const json& object, const char* key, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end()) return false;
  if (!it->is_boolean()) fail_input(where, std::string("\"") + key + "\" must be true or false");
  return it->get<bool>();
}

}  // namespace

Plant Plant::from_json(const json& doc, const std::string& source) {
  if (!doc.is_object()) fail_input(source, "a plant must be a JSON object");
  Plant plant;
  if (auto it = doc.find("name"); it != doc.end() && it->is_string()) plant.name_ = *it;
  const json& nodes = require(doc, "nodes", source);
  const json& edges = require(doc, "edges", source);
  if (!nodes.is_array() || nodes.empty()) fail_input(source, "\"nodes\" must be a non-empty array");
  if (!edges.is_array()) fail_input(source, "\"edges\" must be an array");

  std::map<int, int> index_of_id;
  int max_id = -1;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const std::string where = source + ": nodes[" + std::to_string(k) + "]";
    const json& n = nodes[k];
    if (!n.is_object()) fail_input(where, "a node must be an object");
    Node node;
    node.id = whole_number(require(n, "id", where), where, "\"id\"");
    if (node.id < 0) fail_input(where, "node id must be >= 0, got " + std::to_string(node.id));
    node.x = number(require(n, "x", where), where, "\"x\"");
    node.y = number(require(n, "y", where), where, "\"y\"");
    node.station = boolean(n, "station", where);
    if (!index_of_id.emplace(node.id, static_cast<int>(plant.nodes_.size())).second)
      fail_input(where, "duplicate node id " + std::to_string(node.id));
    max_id = std::max(max_id, node.id);
    plant.nodes_.push_back(node);
  }

  // Unit arcs; a long edge is split through new mid-points shared by both directions.
  std::map<std::pair<int, int>, std::size_t> seen_edges;
  int next_id = max_id + 1;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const std::string where = source + ": edges[" + std::to_string(k) + "]";
    const json& e = edges[k];
    if (!e.is_object()) fail_input(where, "an edge must be an object");
    const int from_id = whole_number(require(e, "from", where), where, "\"from\"");
    const int to_id = whole_number(require(e, "to", where), where, "\"to\"");
    auto from_it = index_of_id.find(from_id);
    auto to_it = index_of_id.find(to_id);
    if (from_it == index_of_id.end()) fail_input(where, "unknown node id " + std::to_string(from_id));
    if (to_it == index_of_id.end()) fail_input(where, "unknown node id " + std::to_string(to_id));
    if (from_id == to_id) fail_input(where, "an edge must join two different nodes");
    int length = 1;
    if (auto it = e.find("length"); it != e.end()) {
      length = whole_number(*it, where, "\"length\"");
      if (length < 1) fail_input(where, "\"length\" must be a positive whole number of metres, got " + it->dump());
    }
    const bool two_way = boolean(e, "bidirectional", where);
    for (auto key : {std::pair{from_id, to_id}, std::pair{to_id, from_id}}) {
      if (key.first == to_id && !two_way) break;
      if (auto [it, fresh] = seen_edges.emplace(key, k); !fresh)
        fail_input(where, "duplicate edge " + std::to_string(key.first) + " -> " +
                              std::to_string(key.second) + " (also edges[" +
                              std::to_string(it->second) + "])");
    }
    std::vector<int> chain{from_it->second};
    const Node a = plant.nodes_[from_it->second], b = plant.nodes_[to_it->second];
    for (int m = 1; m < length; ++m) {
      Node mid;
      mid.id = next_id++;
      mid.x = a.x + (b.x - a.x) * m / length;
      mid.y = a.y + (b.y - a.y) * m / length;
      mid.midpoint = true;
      chain.push_back(static_cast<int>(plant.nodes_.size()));
      plant.nodes_.push_back(mid);
    }
    chain.push_back(to_it->second);
    for (std::size_t c = 0; c + 1 < chain.size(); ++c) {
      plant.arcs_.push_back({chain[c], chain[c + 1], -1});
      if (two_way) plant.arcs_.push_back({chain[c + 1], chain[c], -1});
    }
  }
  plant.finish(source);
  return plant;
}

void Plant::finish(const std::string& source) {
  const int n = num_nodes();
  int max_id = 0;
  for (const Node& node : nodes_) max_id = std::max(max_id, node.id);
  id_to_index_.assign(max_id + 1, -1);
  for (int i = 0; i < n; ++i) id_to_index_[nodes_[i].id] = i;

  out_arcs_.assign(n, {});
  in_arcs_.assign(n, {});
  std::map<std::pair<int, int>, int> segment_of;
  segment_two_way_.clear();
  for (int a = 0; a < num_arcs(); ++a) {
    Arc& arc = arcs_[a];
    const auto key = std::minmax(arc.from, arc.to);
    auto [it, fresh] = segment_of.emplace(std::pair{key.first, key.second}, num_segments_);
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

  // Every node must reach every station, or an AGV could be stranded with a task it cannot do.
  // That holds iff every node reaches the first station and it reaches every station: one
  // backward and one forward search, linear in the plant's size.
  const int first = stations_.front();
  auto reached_from_first = [&](bool forward) {
    std::vector<bool> seen(n, false);
    std::vector<int> stack{first};
    seen[first] = true;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int a : forward ? out_arcs_[v] : in_arcs_[v]) {
        const int w = forward ? arcs_[a].to : arcs_[a].from;
        if (!seen[w]) seen[w] = true, stack.push_back(w);
      }
    }
    return seen;
  };
  const std::vector<bool> reaches_first = reached_from_first(false), from_first = reached_from_first(true);
  auto unreachable = [&](int v, int s) {
    fail_input(source, "node " + std::to_string(nodes_[v].id) + ": station " + std::to_string(nodes_[s].id) +
                           " cannot be reached from it");
  };
  for (int v = 0; v < n; ++v)
    if (!reaches_first[v]) unreachable(v, first);
  for (int s : stations_)
    if (!from_first[s]) unreachable(first, s);
}

Plant Plant::load(const std::filesystem::path& path) {
  return from_json(read_json_file(path), path.string());
}

Plant Plant::default_plant() {
  return from_json(json::parse(embedded::default_plant_json), "built-in default plant");
}

json Plant::to_json() const {
  json nodes = json::array();
  for (const Node& node : nodes_) {
    json n = {{"id", node.id}, {"x", node.x}, {"y", node.y}};
    if (node.station) n["station"] = true;
    nodes.push_back(std::move(n));
  }
  json edges = json::array();
  std::vector<bool> written(num_segments_, false);
  for (const Arc& arc : arcs_) {
    if (segment_two_way_[arc.segment]) {
      if (written[arc.segment]) continue;
      written[arc.segment] = true;
      edges.push_back({{"from", nodes_[arc.from].id}, {"to", nodes_[arc.to].id}, {"bidirectional", true}});
    } else {
      edges.push_back({{"from", nodes_[arc.from].id}, {"to", nodes_[arc.to].id}});
    }
  }
  return {{"name", name_}, {"nodes", nodes}, {"edges", edges}};
}

int Plant::index_of(int id) const {
  if (id < 0 || id >= static_cast<int>(id_to_index_.size())) return -1;
  return id_to_index_[id];
}

int Plant::arc_between(int u, int v) const {
  for (int a : out_arcs_[u])
    if (arcs_[a].to == v) return a;
  return -1;
}

DistanceTable::DistanceTable(const Plant& plant) : slot_(plant.num_nodes(), -1) {
  for (int s : plant.stations()) {
    slot_[s] = static_cast<int>(table_.size());
    std::vector<int> dist(plant.num_nodes(), kUnreachable);
    std::deque<int> queue{s};
    dist[s] = 0;
    while (!queue.empty()) {
      const int v = queue.front();
      queue.pop_front();
      for (int a : plant.in_arcs(v)) {
        const int u = plant.arc(a).from;
        if (dist[u] == kUnreachable) {
          dist[u] = dist[v] + 1;
          queue.push_back(u);
        }
      }
    }
    table_.push_back(std::move(dist));
  }
}

}  // namespace agvroute
