#pragma once
// The plant: a directed road network of 1 m arcs between nodes (intersections, mid-points and
// pick-up/drop-off stations). One arc is one time step of an AGV.
//
// Plant file (JSON):
//   {"name": "demo",
//    "nodes": [{"id": 0, "x": 0, "y": 0}, {"id": 1, "x": 3, "y": 0, "station": true}],
//    "edges": [{"from": 0, "to": 1, "length": 3, "bidirectional": true}]}
// Node ids are integers in 0..2^31-1 or non-empty strings ("Point-0001", "w0_0"); edges and
// task files name nodes by the same ids. An id is identified by its text (a string as it is,
// an integer in decimal), so 1 and "1" are the same id and may not both appear; a command
// line's "1" names either.
// An edge of length L > 1 (whole metres) becomes L unit arcs through L-1 new mid-point nodes.
// When every id is an integer, the mid-points' ids continue after the largest id in the file;
// otherwise mid-point m of the edge from A to B is named "A~B/m". A bidirectional edge is one
// physical road with an arc each way; two one-way edges between the same nodes in opposite
// directions are also taken as one road (AGVs cannot pass each other on it).
// Limits: at most kMaxNodes nodes after subdivision (checked before any is made), coordinates
// finite with magnitude at most 1e9 m.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

namespace agvroute {

struct Node {
  // The node's number, which the engine (routes, tasks, positions) carries: the node's id in
  // a plant whose ids are all integers, its index otherwise. Plant::id_json gives the id.
  int id = 0;
  double x = 0, y = 0;
  bool station = false;
  bool midpoint = false;  // created by splitting a long edge
  bool parking = false;   // a place where idle AGVs park (control/parking.hpp)
};

struct Arc {
  int from = 0, to = 0;  // node indices
  int segment = 0;       // physical road segment; shared by the two arcs of a two-way road
};

// Number -> id, for plants with string ids (where a node's number is its index).
using NodeIdTable = std::vector<nlohmann::json>;

class Plant {
 public:
  static constexpr int kMaxNodes = 2'000'000;        // after subdivision
  static constexpr long long kMaxIntegerId = 2147483647;  // 2^31 - 1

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

  // Whether some id in the file is a string (node numbers are then indices).
  bool has_string_ids() const { return ids_ != nullptr; }
  // A node's id as users see it (an integer or a string), and as text.
  nlohmann::json id_json(int index) const;
  std::string id_text(int index) const;
  // Node index of a number (Node::id), or -1.
  int index_of(int number) const;
  // Node index of an id given by a user: a JSON integer or string, or text (a command line's)
  // equal to an id's text; -1 if there is none.
  int find(const nlohmann::json& id) const;
  int find_text(std::string_view text) const;
  // Number -> id for outputs; null when the numbers are the ids.
  std::shared_ptr<const NodeIdTable> id_table() const { return ids_; }

  // The arc from u to v (node indices), or -1.
  int arc_between(int u, int v) const;
  // Whether the segment is a two-way road (has an arc each way).
  bool segment_is_two_way(int segment) const { return segment_two_way_[segment]; }

 private:
  void finish(const std::string& source);  // index, adjacency, segments, checks
  void check_stations_reachable(const std::string& source) const;

  std::string name_;
  std::vector<Node> nodes_;
  std::vector<Arc> arcs_;
  std::vector<std::vector<int>> out_arcs_, in_arcs_;
  std::vector<int> stations_;
  std::shared_ptr<const NodeIdTable> ids_;             // string-id plants only
  std::unordered_map<std::string, int> index_of_text_;  // string-id plants only
  std::vector<int> dense_index_;                       // integer ids: number -> index, when compact
  std::unordered_map<int, int> sparse_index_;          // integer ids: otherwise
  int num_segments_ = 0;
  std::vector<bool> segment_two_way_;
};

// Shortest-path distances (in arcs) to a goal node, computed lazily: the row of a goal (its
// distance from every node, by one backward breadth-first search) is made the first time
// that goal is asked for and kept, as in the distance table of LaCAM (K. Okumura, "LaCAM:
// Search-Based Algorithm for Quick Multi-Agent Pathfinding", AAAI 2023). The answers do not
// depend on the order of the questions, nor on which rows are held. Safe to query from several
// threads at once: a row is published through an atomic pointer after it is filled under a mutex.
class DistanceTable {
 public:
  explicit DistanceTable(const Plant& plant);
  ~DistanceTable();
  DistanceTable(const DistanceTable&) = delete;
  DistanceTable& operator=(const DistanceTable&) = delete;

  static constexpr int kUnreachable = 1 << 29;
  // One goal's row: row[v] is the distance from v, kUnreachable if there is no path. A plant of
  // fewer than 65,535 nodes has every distance below 65,535, so its rows are kept in 2 bytes
  // a node (half the memory of a fleet's goals on a large plant); larger plants get 4.
  class Row {
   public:
    Row(const std::uint16_t* narrow, const int* wide) : narrow_(narrow), wide_(wide) {}
    int operator[](int v) const {
      if (narrow_ == nullptr) return wide_[v];
      return narrow_[v] == kNarrowUnreachable ? kUnreachable : narrow_[v];
    }

   private:
    const std::uint16_t* narrow_;
    const int* wide_;
  };
  static constexpr std::uint16_t kNarrowUnreachable = 0xffff;

  // Distance from node `from` to node `goal` (node indices), kUnreachable if there is no path.
  int distance(int from, int goal) const { return row(goal)[from]; }
  int to_station(int from, int station) const { return distance(from, station); }  // the older name
  bool is_station(int node) const { return station_[node]; }
  // The whole row of a goal.
  Row row(int goal) const {
    const void* r = row_[goal].load(std::memory_order_acquire);
    if (r == nullptr) r = fill(goal);
    return narrow_ ? Row(static_cast<const std::uint16_t*>(r), nullptr) : Row(nullptr, static_cast<const int*>(r));
  }
  // Rows held now.
  int rows_filled() const;
  // Frees the row of every goal not in `goals` (node indices; -1 is skipped): a row asked for
  // again is made again, the same. Bounds the memory of a long run by the goals the fleet holds
  // instead of every station ever asked. Not while any thread reads the table (between periods).
  void keep_rows(const std::vector<int>& goals);

 private:
  const void* fill(int goal) const;

  int num_nodes_ = 0;
  bool narrow_ = false;
  std::vector<int> in_begin_, in_from_;  // reverse adjacency, compressed
  std::vector<bool> station_;
  std::unique_ptr<std::atomic<const void*>[]> row_;  // null until filled
  struct Storage;                                    // the rows, and the mutex filling them
  std::unique_ptr<Storage> storage_;
};

}  // namespace agvroute
