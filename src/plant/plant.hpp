#pragma once
// The plant: a directed road network of 1 m arcs between nodes (intersections, mid-points and
// pick-up/drop-off stations). One arc is one time step of an AGV.
//
// Plant file (JSON):
//   {"name": "demo",
//    "nodes": [{"id": 0, "x": 0, "y": 0}, {"id": 1, "x": 3, "y": 0, "station": true}],
//    "edges": [{"from": 0, "to": 1, "length": 3, "bidirectional": true}]}
// An edge of length L > 1 (whole metres) becomes L unit arcs through L-1 new mid-point nodes,
// whose ids continue after the largest id in the file. A bidirectional edge is one physical
// road with an arc each way; two one-way edges between the same nodes in opposite
// directions are also taken as one road (AGVs cannot pass each other on it).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace agvroute {

struct Node {
  int id = 0;  // the id users see in files and traces
  double x = 0, y = 0;
  bool station = false;
  bool midpoint = false;  // created by splitting a long edge
};

struct Arc {
  int from = 0, to = 0;  // node indices
  int segment = 0;       // physical road segment; shared by the two arcs of a two-way road
};

class Plant {
 public:
  // Builds and validates a plant from its JSON form. `source` names the file in errors.
  static Plant from_json(const nlohmann::json& doc, const std::string& source);
  static Plant load(const std::filesystem::path& path);
  static Plant default_plant();  // the built-in factory floor (plants/default.json)

  // The plant as used: unit arcs, mid-points included, in the input format.
  nlohmann::json to_json() const;

  const std::string& name() const { return name_; }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_arcs() const { return static_cast<int>(arcs_.size()); }
  int num_segments() const { return num_segments_; }
  const Node& node(int index) const { return nodes_[index]; }
  const std::vector<Node>& nodes() const { return nodes_; }
  const Arc& arc(int index) const { return arcs_[index]; }
  const std::vector<Arc>& arcs() const { return arcs_; }
  const std::vector<int>& out_arcs(int node) const { return out_arcs_[node]; }
  const std::vector<int>& in_arcs(int node) const { return in_arcs_[node]; }
  const std::vector<int>& stations() const { return stations_; }  // node indices
  // Node index of a user id, or -1.
  int index_of(int id) const;
  // The arc from u to v (node indices), or -1.
  int arc_between(int u, int v) const;
  // Whether the segment is a two-way road (has an arc each way).
  bool segment_is_two_way(int segment) const { return segment_two_way_[segment]; }

 private:
  void finish(const std::string& source);  // adjacency, segments, checks
  void check_stations_reachable(const std::string& source) const;

  std::string name_;
  std::vector<Node> nodes_;
  std::vector<Arc> arcs_;
  std::vector<std::vector<int>> out_arcs_, in_arcs_;
  std::vector<int> stations_;
  std::vector<int> id_to_index_;  // dense map over [0, max id]
  int num_segments_ = 0;
  std::vector<bool> segment_two_way_;
};

// Shortest-path distances (in arcs) *to* every station, by one reverse breadth-first search
// per station, computed once per plant.
class DistanceTable {
 public:
  explicit DistanceTable(const Plant& plant);
  static constexpr int kUnreachable = 1 << 29;
  // Distance from node `from` to station node `station` (node indices).
  int to_station(int from, int station) const { return table_[slot_[station]][from]; }
  bool is_station(int node) const { return slot_[node] >= 0; }

 private:
  std::vector<int> slot_;  // node index -> row in table_, -1 for non-stations
  std::vector<std::vector<int>> table_;
};

}  // namespace agvroute
