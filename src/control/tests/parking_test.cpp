// Parking idle AGVs (control/parking.hpp): where the places are, and that an idle AGV goes to
// one instead of standing on the station its last task ended at.
#include <gtest/gtest.h>

#include "control/parking.hpp"
#include "control/simulator.hpp"
#include "plant/plant.hpp"
#include "testing/small_plants.hpp"

namespace agvroute {
namespace {

using nlohmann::json;

// A two-way line 0 - 1 - 2 - 3 - 4 with stations at 1 and 3; `marked` nodes are parking places.
Plant line(const std::vector<int>& marked = {}) {
  json nodes = json::array(), edges = json::array();
  for (int v = 0; v < 5; ++v) {
    json n = {{"id", v}, {"x", v}, {"y", 0}};
    if (v == 1 || v == 3) n["station"] = true;
    if (std::find(marked.begin(), marked.end(), v) != marked.end()) n["parking"] = true;
    nodes.push_back(n);
    if (v > 0) edges.push_back({{"from", v - 1}, {"to", v}, {"bidirectional", true}});
  }
  return Plant::from_json({{"nodes", nodes}, {"edges", edges}}, "line");
}

TEST(Parking, PlacesAreTheMarkedNodesOrThoseWhoseRemovalSplitsNothing) {
  EXPECT_EQ(parking_places(line({2}), ParkingMode::marked), (std::vector<int>{2}));
  EXPECT_TRUE(parking_places(line(), ParkingMode::marked).empty());  // unmarked plant: nobody parks
  EXPECT_TRUE(parking_places(line({2}), ParkingMode::off).empty());
  EXPECT_EQ(parking_places(line({2}), ParkingMode::automatic), (std::vector<int>{2}));  // marked ones first
  // On a line only the ends can be taken out without cutting the road.
  EXPECT_EQ(parking_places(line(), ParkingMode::automatic), (std::vector<int>{0, 4}));
  // The corridor's pocket (9) and its far ends are stations or cut nothing; no inner node qualifies.
  const Plant pocket = testkit::corridor_with_pocket();
  for (int v : parking_places(pocket, ParkingMode::automatic)) {
    EXPECT_FALSE(pocket.node(v).station) << v;
    EXPECT_TRUE(v == 9) << v;
  }
  // On a one-way ring every node is some other node's only way.
  json nodes = json::array(), edges = json::array();
  for (int v = 0; v < 6; ++v) {
    nodes.push_back({{"id", v}, {"x", v}, {"y", v % 2}, {"station", v % 3 == 0}});
    edges.push_back({{"from", v}, {"to", (v + 1) % 6}});
  }
  EXPECT_TRUE(parking_places(Plant::from_json({{"nodes", nodes}, {"edges", edges}}, "ring"), ParkingMode::automatic).empty());
}

// One task, 1 -> 3: afterwards the AGV stands on station 3 unless it parks.
int final_node(const Plant& plant, ParkingMode mode, const std::string& solver) {
  SimulationConfig config;
  config.agvs = 1;
  config.iterations = 8;
  config.start_nodes = {1};
  config.tasks = std::vector<Task>{{0, 1, 3}};
  config.traffic.parking = mode;
  auto controller = make_controller(solver, {});
  const SimulationResult result = simulate(plant, *controller, config);
  EXPECT_EQ(result.completed_tasks, 1);
  EXPECT_EQ(result.collisions, 0);
  return result.positions.back().at(0);
}

TEST(Parking, AnIdleAgvLeavesTheStationForAPlace) {
  for (const std::string solver : {"greedy", "exact"}) {
    EXPECT_EQ(final_node(line({0}), ParkingMode::marked, solver), 0) << solver;
    EXPECT_EQ(final_node(line({0}), ParkingMode::off, solver), 3) << solver;  // switched off: it stays
    EXPECT_EQ(final_node(line(), ParkingMode::marked, solver), 3) << solver;  // no place marked
    EXPECT_EQ(final_node(line(), ParkingMode::automatic, solver), 4) << solver;  // the nearest end
  }
}

TEST(Parking, EachPlaceTakesOneAgvAndTheRestStay) {
  // Two idle AGVs on the two stations, one place between them: AGV 0 (first in index order)
  // takes it, AGV 1 stays.
  SimulationConfig config;
  config.agvs = 2;
  config.iterations = 4;
  config.start_nodes = {1, 3};
  config.tasks = std::vector<Task>{};
  auto controller = make_controller("exact", {});
  const SimulationResult result = simulate(line({2}), *controller, config);
  EXPECT_EQ(result.collisions, 0);
  EXPECT_EQ(result.positions.back(), (std::vector<int>{2, 3}));
  EXPECT_EQ(summary_json(result)["settings"]["parking"], "marked");
}

}  // namespace
}  // namespace agvroute
