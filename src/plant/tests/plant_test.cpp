#include <thread>

#include <gtest/gtest.h>

#include "plant/plant.hpp"
#include "util/errors.hpp"

using namespace agvroute;
using nlohmann::json;

namespace {

json two_station_plant() {
  return json::parse(R"({"name": "line",
    "nodes": [{"id": 0, "x": 0, "y": 0, "station": true}, {"id": 5, "x": 4, "y": 0, "station": true}],
    "edges": [{"from": 0, "to": 5, "length": 4, "bidirectional": true}]})");
}

std::string error_of(const json& doc) {
  try {
    Plant::from_json(doc, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Plant, SplitsLongEdgesIntoUnitArcsThroughMidpoints) {
  const Plant plant = Plant::from_json(two_station_plant(), "test.json");
  EXPECT_EQ(plant.num_nodes(), 5);   // 2 given + 3 mid-points
  EXPECT_EQ(plant.num_arcs(), 8);    // 4 unit arcs each way
  EXPECT_EQ(plant.num_segments(), 4);
  for (int s = 0; s < plant.num_segments(); ++s) EXPECT_TRUE(plant.segment_is_two_way(s));
  EXPECT_EQ(plant.node(2).id, 6);  // new ids continue after the largest
  EXPECT_DOUBLE_EQ(plant.node(2).x, 1.0);
  const DistanceTable d(plant);
  EXPECT_EQ(d.to_station(plant.index_of(0), plant.index_of(5)), 4);
}

TEST(Plant, RoundTripsThroughItsJsonForm) {
  const Plant plant = Plant::from_json(two_station_plant(), "test.json");
  const Plant again = Plant::from_json(plant.to_json(), "again.json");
  EXPECT_EQ(again.num_nodes(), plant.num_nodes());
  EXPECT_EQ(again.num_arcs(), plant.num_arcs());
  EXPECT_EQ(again.num_segments(), plant.num_segments());
  EXPECT_EQ(again.stations(), plant.stations());
}

TEST(Plant, DefaultPlantIsAStronglyConnectedOneWayFactory) {
  const Plant plant = Plant::default_plant();
  EXPECT_GE(plant.num_nodes(), 100);
  EXPECT_LE(plant.num_nodes(), 200);
  EXPECT_GE(plant.stations().size(), 10u);
  EXPECT_LE(plant.stations().size(), 20u);
  for (int s = 0; s < plant.num_segments(); ++s) EXPECT_FALSE(plant.segment_is_two_way(s));
  // Strong connectivity: from_json already checks every node reaches every station; check
  // every station reaches every node too, by breadth-first search.
  for (int s : plant.stations()) {
    std::vector<bool> seen(plant.num_nodes(), false);
    std::vector<int> stack{s};
    seen[s] = true;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int a : plant.out_arcs(v))
        if (!seen[plant.arc(a).to]) stack.push_back(plant.arc(a).to), seen[plant.arc(a).to] = true;
    }
    for (int v = 0; v < plant.num_nodes(); ++v) EXPECT_TRUE(seen[v]);
  }
}

TEST(PlantErrors, EachBadInputNamesTheItem) {
  json doc = two_station_plant();
  doc["nodes"][1]["id"] = 0;
  EXPECT_EQ(error_of(doc), "test.json: nodes[1]: duplicate node id 0 (also nodes[0])");

  doc = two_station_plant();
  doc["edges"][0]["to"] = 9;
  EXPECT_EQ(error_of(doc), "test.json: edges[0]: unknown node id 9");

  doc = two_station_plant();
  doc["edges"][0]["length"] = 0;
  EXPECT_EQ(error_of(doc), "test.json: edges[0]: \"length\" must be a positive whole number of metres, got 0");

  doc = two_station_plant();
  doc["edges"][0]["length"] = -2;
  EXPECT_NE(error_of(doc).find("edges[0]: \"length\" must be a positive"), std::string::npos);

  doc = two_station_plant();
  doc["edges"][0]["length"] = 1.5;
  EXPECT_EQ(error_of(doc), "test.json: edges[0]: \"length\" must be a whole number, got 1.5");

  doc = two_station_plant();
  doc["edges"][0]["length"] = 4294967299LL;  // 2^32 + 3: refused, not wrapped to 3
  EXPECT_NE(error_of(doc).find("edges[0]: \"length\" 4294967299 is more than the limit"), std::string::npos);

  doc = two_station_plant();
  doc["edges"][0]["length"] = 100000000;  // 1e8 mid-points: refused before any is made
  EXPECT_NE(error_of(doc).find("edges[0]: \"length\" 100000000 is more than the limit"), std::string::npos);

  doc = two_station_plant();
  doc["edges"][0]["to"] = "5";  // the text of an integer id names it
  EXPECT_EQ(error_of(doc), "");

  doc = two_station_plant();
  doc["nodes"][1]["id"] = "0";  // 0 and "0" are the same id
  EXPECT_EQ(error_of(doc), "test.json: nodes[1]: duplicate node id 0 (also nodes[0])");

  doc = two_station_plant();
  doc["nodes"][1]["id"] = 4294967296LL;
  EXPECT_NE(error_of(doc).find("nodes[1]: \"id\" must be a whole number in 0..2147483647"), std::string::npos);

  doc = two_station_plant();
  doc["nodes"][1]["id"] = -1;
  EXPECT_NE(error_of(doc).find("nodes[1]: \"id\" must be a whole number in 0..2147483647"), std::string::npos);

  doc = two_station_plant();
  doc["nodes"][1]["id"] = 2147483647;  // the largest id, but its mid-points would pass it
  doc["edges"][0]["to"] = 2147483647;
  EXPECT_NE(error_of(doc).find("edges[0]: mid-point ids would pass 2147483647"), std::string::npos);

  doc = two_station_plant();
  doc["nodes"][1]["id"] = "";
  EXPECT_EQ(error_of(doc), "test.json: nodes[1]: \"id\" must not be the empty string");

  doc = two_station_plant();
  doc["nodes"][0]["x"] = 1e300;
  EXPECT_NE(error_of(doc).find("nodes[0]: \"x\" must be a number of metres in -1e9..1e9"), std::string::npos);

  doc = two_station_plant();
  doc["edges"][0].erase("bidirectional");  // one-way: station 0 cannot be reached from 5
  EXPECT_NE(error_of(doc).find("node 5: station 0 cannot be reached from it"), std::string::npos);

  doc = two_station_plant();
  doc["nodes"][1]["station"] = false;
  EXPECT_EQ(error_of(doc), "test.json: a plant needs at least two station nodes");

  doc = two_station_plant();
  doc["edges"].push_back({{"from", 5}, {"to", 0}});
  EXPECT_NE(error_of(doc).find("edges[1]: duplicate edge 5 -> 0"), std::string::npos);

  doc = two_station_plant();
  doc["nodes"][0].erase("x");
  EXPECT_EQ(error_of(doc), "test.json: nodes[0]: missing \"x\"");
}

namespace {

json named_plant() {
  return json::parse(R"({"name": "named",
    "nodes": [{"id": "Point-0001", "x": 0, "y": 0, "station": true},
              {"id": "w0_0", "x": 2, "y": 0},
              {"id": 7, "x": 2, "y": 2, "station": true}],
    "edges": [{"from": "Point-0001", "to": "w0_0", "length": 2, "bidirectional": true},
              {"from": "w0_0", "to": 7, "bidirectional": true}]})");
}

}  // namespace

TEST(PlantIds, StringIdsAreKeptAndMidpointsGetDerivedNames) {
  const Plant plant = Plant::from_json(named_plant(), "named.json");
  ASSERT_TRUE(plant.has_string_ids());
  ASSERT_EQ(plant.num_nodes(), 4);
  EXPECT_EQ(plant.id_json(0), "Point-0001");
  EXPECT_EQ(plant.id_json(2), 7);  // integers stay integers
  EXPECT_TRUE(plant.id_json(2).is_number_integer());
  EXPECT_EQ(plant.id_json(3), "Point-0001~w0_0/1");
  EXPECT_TRUE(plant.node(3).midpoint);
  for (int v = 0; v < plant.num_nodes(); ++v) {
    EXPECT_EQ(plant.node(v).id, v);  // numbers are indices
    EXPECT_EQ(plant.index_of(plant.node(v).id), v);
    EXPECT_EQ(plant.find(plant.id_json(v)), v);
    EXPECT_EQ(plant.find_text(plant.id_text(v)), v);
  }
  EXPECT_EQ(plant.find(json("7")), 2);  // the text of an integer id names it
  EXPECT_EQ(plant.find_text("7"), 2);
  EXPECT_EQ(plant.find(json("w0_1")), -1);
  EXPECT_EQ(plant.find(json(3)), -1);  // numbers are not ids here
  const auto table = plant.id_table();
  ASSERT_NE(table, nullptr);
  EXPECT_EQ((*table)[1], "w0_0");

  // The effective plant keeps the ids, and loads again to the same plant.
  const json doc = plant.to_json();
  EXPECT_EQ(doc["nodes"][0]["id"], "Point-0001");
  EXPECT_EQ(doc["nodes"][2]["id"], 7);
  EXPECT_EQ(doc["nodes"][3]["id"], "Point-0001~w0_0/1");
  const Plant again = Plant::from_json(doc, "again.json");
  EXPECT_EQ(again.to_json(), doc);
  const DistanceTable d(plant);
  EXPECT_EQ(d.distance(plant.find(json("Point-0001")), plant.find(json(7))), 3);
}

TEST(PlantIds, IntegerIdPlantsKeepTheirNumbering) {
  const Plant plant = Plant::from_json(two_station_plant(), "test.json");
  EXPECT_FALSE(plant.has_string_ids());
  EXPECT_EQ(plant.id_table(), nullptr);
  EXPECT_EQ(plant.id_json(1), 5);
  EXPECT_EQ(plant.id_json(4), 8);
  EXPECT_EQ(plant.to_json()["nodes"][4]["id"], 8);
  EXPECT_EQ(plant.find_text("05"), -1);  // not the canonical text of 5
  EXPECT_EQ(plant.find_text("5"), 1);
  EXPECT_EQ(plant.find(json(5.0)), 1);
  EXPECT_EQ(plant.index_of(9), -1);
  EXPECT_EQ(plant.index_of(-3), -1);
}

TEST(PlantIds, LargeSparseIdsLoadWithoutAHugeTable) {
  json doc = two_station_plant();
  doc["nodes"][1]["id"] = 999999999;
  doc["edges"][0]["to"] = 999999999;
  const Plant plant = Plant::from_json(doc, "test.json");
  EXPECT_EQ(plant.index_of(999999999), 1);
  EXPECT_EQ(plant.node(2).id, 1000000000);  // mid-points continue after the largest id
  EXPECT_EQ(plant.index_of(1000000002), 4);
  EXPECT_EQ(plant.index_of(5), -1);
}

TEST(PlantIds, DerivedNameThatIsAlreadyAnIdIsRefused) {
  json doc = named_plant();
  doc["nodes"].push_back({{"id", "Point-0001~w0_0/1"}, {"x", 9}, {"y", 9}});
  EXPECT_NE(error_of(doc).find("test.json: edges[0]: mid-point id \"Point-0001~w0_0/1\" is already the id"),
            std::string::npos);
  doc = named_plant();
  doc["nodes"][2]["id"] = "Point-0001";
  doc["edges"][1]["to"] = "Point-0001";
  EXPECT_EQ(error_of(doc), "test.json: nodes[2]: duplicate node id Point-0001 (also nodes[0])");
  doc = named_plant();
  doc["edges"][1]["to"] = "nowhere";
  EXPECT_EQ(error_of(doc), "test.json: edges[1]: unknown node id \"nowhere\"");
}

TEST(PlantReachability, NamesANodeThatCannotReachTheStations) {
  // A ring 0 -> 1 -> 2 -> 0 of stations and a dead end 3 hanging off 1.
  const json doc = json::parse(R"({"nodes": [{"id": 0, "x": 0, "y": 0, "station": true},
      {"id": 1, "x": 1, "y": 0, "station": true}, {"id": 2, "x": 1, "y": 1}, {"id": 3, "x": 2, "y": 0}],
    "edges": [{"from": 0, "to": 1}, {"from": 1, "to": 2}, {"from": 2, "to": 0}, {"from": 1, "to": 3}]})");
  EXPECT_EQ(error_of(doc), "test.json: node 3: station 0 cannot be reached from it");
  // Station 1 only reachable by a one-way arc that leaves the ring: s0 = 0 reaches 1? No.
  const json lonely = json::parse(R"({"nodes": [{"id": 0, "x": 0, "y": 0, "station": true},
      {"id": 1, "x": 1, "y": 0}, {"id": 2, "x": 2, "y": 0, "station": true}],
    "edges": [{"from": 0, "to": 1, "bidirectional": true}, {"from": 2, "to": 1}]})");
  EXPECT_EQ(error_of(lonely), "test.json: node 0: station 2 cannot be reached from it");
}

TEST(DistanceTable, FillsRowsLazilyAndAnswersForAnyGoal) {
  const Plant plant = Plant::default_plant();
  const DistanceTable lazy(plant);
  EXPECT_EQ(lazy.rows_filled(), 0);  // nothing until asked
  const int s = plant.stations()[3];
  const int far = plant.num_nodes() - 1;  // any node may be a goal
  // Reference: forward breadth-first search from every node (the other direction).
  auto forward = [&](int from) {
    std::vector<int> dist(plant.num_nodes(), DistanceTable::kUnreachable);
    std::vector<int> queue{from};
    dist[from] = 0;
    for (std::size_t h = 0; h < queue.size(); ++h)
      for (int a : plant.out_arcs(queue[h]))
        if (dist[plant.arc(a).to] == DistanceTable::kUnreachable) {
          dist[plant.arc(a).to] = dist[queue[h]] + 1;
          queue.push_back(plant.arc(a).to);
        }
    return dist;
  };
  for (int v = 0; v < plant.num_nodes(); ++v) {
    const std::vector<int> d = forward(v);
    EXPECT_EQ(lazy.to_station(v, s), d[s]);
    EXPECT_EQ(lazy.distance(v, far), d[far]);
  }
  EXPECT_EQ(lazy.rows_filled(), 2);  // one row per goal asked for, kept
  EXPECT_TRUE(lazy.is_station(s));
  EXPECT_EQ(lazy.is_station(far), plant.node(far).station);
}

// Rows are 2 bytes a node below 65,535 nodes and 4 above; both give every distance (above
// 65,535 on the large plant), and kUnreachable where there is no path.
TEST(DistanceTable, NarrowAndWideRowsGiveTheSameDistances) {
  for (const int n : {1000, 70000}) {  // a one-way ring 0 -> 1 -> ... -> n-1 -> 0, and a spur n -> 0
    nlohmann::json doc = {{"nodes", nlohmann::json::array()}, {"edges", nlohmann::json::array()}};
    for (int v = 0; v <= n; ++v) doc["nodes"].push_back({{"id", v}, {"x", v}, {"y", 0}, {"station", v == 0 || v == n - 1}});
    for (int v = 0; v + 1 < n; ++v) doc["edges"].push_back({{"from", v}, {"to", v + 1}});
    doc["edges"].push_back({{"from", n - 1}, {"to", 0}});
    doc["edges"].push_back({{"from", n}, {"to", 0}});
    const Plant plant = Plant::from_json(doc, "ring");
    const DistanceTable table(plant);
    auto d = [&](int from, int to) { return table.distance(plant.index_of(from), plant.index_of(to)); };
    EXPECT_EQ(d(0, n - 1), n - 1) << n;
    EXPECT_EQ(d(n / 2, n - 1), n - 1 - n / 2) << n;
    EXPECT_EQ(d(n - 1, 0), 1) << n;
    EXPECT_EQ(d(1, 0), n - 1) << n;
    EXPECT_EQ(d(n, n - 1), n) << n;
    EXPECT_EQ(d(0, n), DistanceTable::kUnreachable) << n;
    EXPECT_EQ(d(0, 0), 0) << n;
  }
}

TEST(DistanceTable, ConcurrentFirstQueriesAgree) {
  const Plant plant = Plant::default_plant();
  const DistanceTable shared(plant), alone(plant);
  std::vector<long> sums(4, 0);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (int goal = 0; goal < plant.num_nodes(); ++goal)
        for (int v = 0; v < plant.num_nodes(); v += 7) sums[k] += shared.distance(v, goal);
    });
  for (auto& t : threads) t.join();
  long expected = 0;
  for (int goal = 0; goal < plant.num_nodes(); ++goal)
    for (int v = 0; v < plant.num_nodes(); v += 7) expected += alone.distance(v, goal);
  for (long sum : sums) EXPECT_EQ(sum, expected);
  EXPECT_EQ(shared.rows_filled(), plant.num_nodes());
}

// keep_rows frees the rows of the goals not named; asked again, a freed row is made again with
// the same distances (the test fails if a freed row were left published or made differently).
TEST(DistanceTable, KeepRowsFreesTheOthersAndRemakesThemTheSame) {
  const Plant plant = Plant::default_plant();
  DistanceTable table(plant);
  const DistanceTable reference(plant);
  const std::vector<int>& s = plant.stations();
  for (int k = 0; k < 4; ++k) table.distance(0, s[k]);
  ASSERT_EQ(table.rows_filled(), 4);
  table.keep_rows({s[1], -1, s[3], s[3]});
  EXPECT_EQ(table.rows_filled(), 2);
  for (int v = 0; v < plant.num_nodes(); ++v)  // s[0] and s[2] made again, s[1] and s[3] kept
    for (int k = 0; k < 4; ++k) ASSERT_EQ(table.distance(v, s[k]), reference.distance(v, s[k])) << v << " " << k;
  EXPECT_EQ(table.rows_filled(), 4);
  table.keep_rows({});
  EXPECT_EQ(table.rows_filled(), 0);
  EXPECT_EQ(table.distance(s[2], s[2]), 0);
  EXPECT_EQ(table.rows_filled(), 1);
}
