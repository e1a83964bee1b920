#include <functional>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "control/checker.hpp"
#include "io/plant_formats.hpp"
#include "io/tests/io_test_support.hpp"
#include "util/errors.hpp"

using namespace agvroute;
using namespace agvroute::io_test;

namespace {

struct Sample {
  const char* file;
  const char* format;
  int nodes, stations;
};

const Sample kSamples[] = {
    {"plants/samples/warehouse.map", "movingai", 67, 9},   // E and S cells are the stations
    {"plants/samples/open.map", "movingai", 24, 24},       // no marked cell: every free cell
    {"plants/samples/kiva.map", "rhcr-map", 73, 12},       // the e cells
    {"plants/samples/sorting.grid", "rhcr-grid", 27, 4},   // Induct and Eject cells
    {"plants/samples/opentcs-demo.xml", "opentcs", 33, 4}, // points linked from locations
};

Plant load_sample(const Sample& sample) {
  return Plant::from_json(import_plant_file(source_path(sample.file), sample.format).plant, sample.file);
}

// The model a plant stands for, by coordinates: ids differ between formats (a grid map numbers
// its cells, openTCS names its points).
struct PlantModel {
  std::set<std::tuple<double, double, bool>> nodes;
  std::set<std::tuple<double, double, double, double>> arcs;
  int two_way_segments = 0;
  bool operator==(const PlantModel&) const = default;
};

PlantModel model_of(const Plant& plant) {
  PlantModel m;
  for (const Node& n : plant.nodes()) m.nodes.insert({n.x, n.y, n.station});
  for (const Arc& a : plant.arcs())
    m.arcs.insert({plant.node(a.from).x, plant.node(a.from).y, plant.node(a.to).x, plant.node(a.to).y});
  for (int s = 0; s < plant.num_segments(); ++s) m.two_way_segments += plant.segment_is_two_way(s);
  return m;
}

std::string import_error(const std::string& text, const std::string& format, const std::string& source) {
  return input_error_of([&] { import_plant(text, format, source); });
}

}  // namespace

TEST(IoPlant, SamplesConvertWithTheirStationsAndSimulateWithoutCollisions) {
  for (const Sample& sample : kSamples) {
    SCOPED_TRACE(sample.file);
    const Plant plant = load_sample(sample);
    EXPECT_EQ(plant.num_nodes(), sample.nodes);
    EXPECT_EQ(static_cast<int>(plant.stations().size()), sample.stations);

    SimulationConfig config;
    config.agvs = 4;
    config.iterations = 50;
    config.seed = 3;
    // Imported maps have two-way roads, where the paper's plain objective can jam
    // (docs/deadlocks.md); the deadlock-aware problem keeps these small fleets working.
    config.candidates.objective = Objective::deadlock_aware;
    auto solver = make_controller("greedy", {});
    const SimulationResult result = simulate(plant, *solver, config);
    EXPECT_EQ(result.collisions, 0);
    EXPECT_GT(result.completed_tasks, 0);
    const ReplayReport replay = replay_trace(plant, trace_json(result));
    EXPECT_EQ(replay.collisions, 0);
    EXPECT_TRUE(replay.errors.empty()) << (replay.errors.empty() ? "" : replay.errors.front());
    EXPECT_EQ(replay.completed_tasks, result.completed_tasks);
  }
}

TEST(IoPlant, OneWayWeightsAndPathsStayOneWay) {
  const Plant grid = load_sample(kSamples[3]);
  // The ring of sorting.grid runs clockwise: east along the top row (cells 0 -> 1), never back.
  EXPECT_GE(grid.arc_between(grid.index_of(0), grid.index_of(1)), 0);
  EXPECT_LT(grid.arc_between(grid.index_of(1), grid.index_of(0)), 0);
  // Its middle column (cells 3, 10, 17, ...) is two-way.
  const int a = grid.arc_between(grid.index_of(3), grid.index_of(10));
  ASSERT_GE(a, 0);
  EXPECT_TRUE(grid.segment_is_two_way(grid.arc(a).segment));

  const Plant tcs = load_sample(kSamples[4]);
  // 3000 mm becomes 3 arcs through 2 mid-points; one-way where maxReverseVelocity="0".
  const DistanceTable d(tcs);
  const int p1 = tcs.index_of(0), p3 = tcs.index_of(2);  // Point-0001, Point-0003 (both stations)
  EXPECT_EQ(d.to_station(p1, p3), 6);
  EXPECT_EQ(d.to_station(p3, p1), 12);  // against the ring: down, then across the two-way spokes
  // The locked diagonal Point-0001 -> Point-0005 is left out: no arc leaves Point-0001 towards (1, 1).
  for (int arc : tcs.out_arcs(p1)) EXPECT_FALSE(tcs.node(tcs.arc(arc).to).x > 0 && tcs.node(tcs.arc(arc).to).y > 0);
}

TEST(IoPlant, GridExportsRoundTrip) {
  for (const Sample& sample : kSamples) {
    SCOPED_TRACE(sample.file);
    const Plant plant = load_sample(sample);
    const PlantModel model = model_of(plant);
    const Plant via_grid = Plant::from_json(import_plant(export_rhcr_grid(plant, "p"), "rhcr-grid", "p.grid").plant, "p");
    EXPECT_TRUE(model_of(via_grid) == model);
    if (std::string(sample.format) == "movingai" || std::string(sample.format) == "rhcr-map") {
      const Plant via_map = Plant::from_json(import_plant(export_movingai(plant, "p"), "movingai", "p.map").plant, "p");
      EXPECT_TRUE(model_of(via_map) == model);
    }
  }
}

TEST(IoPlant, KeepsTheLargestConnectedPartAndSaysWhatItDropped) {
  const std::string map = "type octile\nheight 3\nwidth 5\nmap\n.E.@.\nS..@.\n...@.\n";
  const ImportedPlant imported = import_plant(map, "movingai", "pocket.map");
  EXPECT_EQ(imported.dropped_nodes, 3);
  EXPECT_EQ(Plant::from_json(imported.plant, "pocket.map").num_nodes(), 9);
}

TEST(IoPlant, ExportNamesWhatDoesNotFitOnAGrid) {
  const auto error = input_error_of;
  EXPECT_EQ(error([] { export_movingai(Plant::default_plant(), "default"); }),
            "default: node 26 at (1.5, -1) is not on an integer grid; only such plants become grid maps");
  EXPECT_EQ(error([] { export_movingai(load_sample(kSamples[3]), "sorting"); }),
            "sorting: the road from node 0 at (0, 0) to node 1 at (1, 0) is one-way; MovingAI maps are undirected (use "
            "rhcr-grid)");
}

TEST(IoPlant, BadFilesGetOneErrorNamingTheFileAndLineOrElement) {
  // MovingAI
  EXPECT_EQ(import_error("type octile\nheight 2\nwidth 3\nmap\n...\n..\n", "movingai", "a.map"),
            "a.map: line 6: map row 1 has 2 characters, the header says width 3");
  EXPECT_EQ(import_error("type octile\nheight 1\nwidth 3\nmap\n.x.\n", "movingai", "a.map"),
            "a.map: line 5: column 2: unknown map character 'x'");
  EXPECT_EQ(import_error("type octile\nwidth 3\nmap\n...\n", "movingai", "a.map"),
            "a.map: the header needs \"type\", \"height\" and \"width\" lines before \"map\"");
  EXPECT_EQ(import_error("type octile\nheight 0\nwidth 3\nmap\n", "movingai", "a.map"),
            "a.map: line 2: height must be a whole number from 1 to 10000, got \"0\"");
  EXPECT_EQ(import_error("type octile\nheight 1\nwidth 3\nmap\nE@@\n", "movingai", "a.map"),
            "a.map: the largest connected part of the roads (1 nodes) holds 1 station(s); a plant needs at least two");
  // RHCR KIVA .map
  EXPECT_EQ(import_error("2,3\n1\n1\nx\n...\n.e.\n", "rhcr-map", "k.map"),
            "k.map: line 4: expected a whole number (endpoints, agents, max time)");
  EXPECT_EQ(import_error("2;3\n1\n1\n1\n", "rhcr-map", "k.map"), "k.map: line 1: expected \"rows,cols\", got \"2;3\"");
  // RHCR .grid
  const std::string head = "Grid size (x, y)\n1,2\nid,type,station,x,y,n,w,s,e,wait\n";
  EXPECT_EQ(import_error(head + "0,Endpoint,None,0,0,1,inf,inf,inf,1\n1,Endpoint,None,0,1,inf,inf,1,inf\n", "rhcr-grid", "g.grid"),
            "g.grid: line 5: expected 10 comma-separated fields, got 9");
  EXPECT_EQ(import_error(head + "0,Endpoint,None,0,0,1.5,inf,inf,inf,1\n1,Endpoint,None,0,1,inf,inf,1,inf,1\n", "rhcr-grid", "g.grid"),
            "g.grid: line 4: first (NORTH) weight \"1.5\" must be \"inf\" or a whole number of metres from 1 to 10000");
  EXPECT_EQ(import_error(head + "0,Endpoint,None,0,0,1,inf,inf,inf,1\n1,Endpoint,None,0,1,1,inf,1,inf,1\n", "rhcr-grid", "g.grid"),
            "g.grid: line 5: the first (NORTH) weight leads off the grid");
  EXPECT_EQ(import_error(head + "0,Endpoint,None,0,0,1,inf,inf,inf,1\n1,Shelf,None,0,1,inf,inf,1,inf,1\n", "rhcr-grid", "g.grid"),
            "g.grid: line 5: unknown cell type \"Shelf\" (Obstacle, Travel, Endpoint, Home, Induct or Eject)");
  EXPECT_EQ(import_error(head + "0,Endpoint,None,0,0,1,inf,inf,inf,1\n", "rhcr-grid", "g.grid"),
            "g.grid: the file has 1 cell lines after the header, the 1x2 grid needs 2 (file cut short?)");
  // openTCS
  EXPECT_EQ(import_error("<model name=\"m\">\n  <point name=\"A\" positionX=\"0\" positionY=\"0\">\n</model>\n", "opentcs", "t.xml"),
            "t.xml: line 2: malformed XML: XML_ERROR_MISMATCHED_ELEMENT");
  EXPECT_EQ(import_error("<model>\n<point name=\"A\" positionX=\"0\" positionY=\"0\"/>\n"
                         "<path name=\"A-B\" sourcePoint=\"A\" destinationPoint=\"B\" length=\"1000\"/>\n</model>\n",
                         "opentcs", "t.xml"),
            "t.xml: line 3: <path name=\"A-B\">: destinationPoint=\"B\" is no <point>");
  EXPECT_EQ(import_error("<model>\n<point name=\"A\" positionY=\"0\"/>\n</model>\n", "opentcs", "t.xml"),
            "t.xml: line 2: <point name=\"A\">: missing attribute positionX");
  EXPECT_EQ(import_error("<plant/>\n", "opentcs", "t.xml"),
            "t.xml: not an openTCS plant model: the root element must be <model>");
  EXPECT_EQ(import_error("", "pdf", "x.pdf"), "--from: unknown plant format \"pdf\" (movingai, rhcr-grid, rhcr-map, opentcs)");
}

TEST(IoPlant, RefusesSizesAndLengthsBeyondTheLimitsBeforeAllocating) {
  const std::string big = fmt::format("{}", kMaxGridSide + 1);
  EXPECT_EQ(import_error("type octile\nheight 60000\nwidth 60000\nmap\n..\n", "movingai", "a.map"),
            "a.map: line 2: height must be a whole number from 1 to 10000, got \"60000\"");
  // Each side within its limit, the product not: refused at the header, whatever follows.
  EXPECT_EQ(import_error("type octile\nheight 10000\nwidth 10000\nmap\n..\n", "movingai", "a.map"),
            fmt::format("a.map: line 2: a 10000x10000 grid has 100000000 cells, more than the limit of {}", kMaxGridCells));
  EXPECT_EQ(import_error("type octile\nheight 4294967299\nwidth 2\nmap\n..\n", "movingai", "a.map"),
            "a.map: line 2: height must be a whole number from 1 to 10000, got \"4294967299\"");
  EXPECT_EQ(import_error("type octile\nheight 3\nwidth 2\nmap\n..\n", "movingai", "a.map"),
            "a.map: the file has 1 map row lines after the header, the 3x2 grid needs 3 (file cut short?)");
  EXPECT_EQ(import_error("2,4294967298\n1\n1\n1\n", "rhcr-map", "k.map"),
            "k.map: line 1: cols must be a whole number from 1 to 10000, got \"4294967298\"");
  EXPECT_EQ(import_error("Grid size (x, y)\n5000,5000\nh\n", "rhcr-grid", "g.grid"),
            fmt::format("g.grid: line 2: a 5000x5000 grid has 25000000 cells, more than the limit of {}", kMaxGridCells));
  const std::string head = "Grid size (x, y)\n1,2\nid,type,station,x,y,n,w,s,e,wait\n";
  for (const char* weight : {"1e8", "4294967299", "infinity", "nan", "0", "-1"})
    EXPECT_EQ(import_error(head + fmt::format("0,Endpoint,None,0,0,{},inf,inf,inf,1\n", weight) +
                               "1,Endpoint,None,0,1,inf,inf,1,inf,1\n",
                           "rhcr-grid", "g.grid"),
              fmt::format("g.grid: line 4: first (NORTH) weight \"{}\" must be \"inf\" or a whole number of metres "
                          "from 1 to 10000",
                          weight));
  // A weight at the limit is a road of that many metres.
  const ImportedPlant longest = import_plant(head + "0,Endpoint,None,0,0,10000,inf,inf,inf,1\n"
                                                    "1,Endpoint,None,0,1,inf,inf,10000,inf,1\n",
                                             "rhcr-grid", "g.grid");
  EXPECT_EQ(Plant::from_json(longest.plant, "g").num_nodes(), 2 + 9999);
  const std::string points = "<model>\n<point name=\"A\" positionX=\"0\" positionY=\"0\"/>\n"
                             "<point name=\"B\" positionX=\"3000\" positionY=\"0\"/>\n";
  const std::string links = "<location name=\"L\"><link point=\"A\"/><link point=\"B\"/></location>\n</model>\n";
  for (const char* length : {"999999999000", "4294967299000"})
    EXPECT_EQ(import_error(points + fmt::format("<path name=\"P\" sourcePoint=\"A\" destinationPoint=\"B\" length=\"{}\"/>\n",
                                                length) +
                               links,
                           "opentcs", "t.xml"),
              fmt::format("t.xml: line 4: <path name=\"P\">: the length of {} mm is longer than the limit of 10000 m for "
                          "one path",
                          length));
  EXPECT_EQ(import_error("<model>\n<point name=\"A\" positionX=\"1e300\" positionY=\"0\"/>\n</model>\n", "opentcs", "t.xml"),
            "t.xml: line 2: <point name=\"A\">: position (1e+300, 0) mm is beyond the limit of +-1000000000 mm");
  // Roads within the per-road limit whose 1 m arcs add up to more nodes than a plant may have.
  std::string many = "<model>\n";
  for (int k = 0; k <= 500; ++k) many += fmt::format("<point name=\"P{}\" positionX=\"0\" positionY=\"{}\"/>\n", k, k);
  for (int k = 0; k < 500; ++k)
    many += fmt::format("<path name=\"E{}\" sourcePoint=\"P{}\" destinationPoint=\"P{}\" length=\"10000000\"/>\n", k, k, k + 1);
  many += "<location name=\"L\"><link point=\"P0\"/><link point=\"P1\"/></location>\n</model>\n";
  EXPECT_EQ(import_error(many, "opentcs", "many.xml"),
            fmt::format("many.xml: splitting the roads into 1 m arcs gives 5000001 nodes, more than the limit of {}",
                        kMaxImportedNodes));
}

TEST(IoPlant, ExportRefusesAGridBeyondTheLimitsBeforeAllocatingIt) {
  const Plant far = Plant::from_json(nlohmann::json::parse(R"({"nodes": [
      {"id": 0, "x": 0, "y": 0, "station": true}, {"id": 1, "x": 1, "y": 0, "station": true},
      {"id": 2, "x": 90000, "y": 90000}, {"id": 3, "x": 90001, "y": 90000}],
    "edges": [{"from": 0, "to": 1, "bidirectional": true}, {"from": 1, "to": 2, "bidirectional": true},
              {"from": 2, "to": 3, "bidirectional": true}, {"from": 3, "to": 0, "bidirectional": true}]})"),
                                     "far.json");
  for (auto exporter : {export_movingai, export_rhcr_grid})
    EXPECT_EQ(input_error_of([&] { exporter(far, "far.json"); }),
              "far.json: the nodes span 90001x90002 cells; a grid map may have sides up to 10000 and 1048576 cells");
}

TEST(IoPlant, AFileInAnotherFormatGetsTheFromToUse) {
  const std::string kiva = "2,3\n2\n1\n100\n.e.\n.e.\n";
  EXPECT_EQ(import_error(kiva, "rhcr-grid", "kiva.map"),
            "kiva.map: this is not an RHCR .grid: it starts like an RHCR KIVA .map; use --from rhcr-map");
  EXPECT_EQ(import_error(kiva, "movingai", "kiva.map"),
            "kiva.map: this is not a MovingAI map: it starts like an RHCR KIVA .map; use --from rhcr-map");
  EXPECT_EQ(import_error("type octile\nheight 1\nwidth 2\nmap\nEE\n", "opentcs", "m.map"),
            "m.map: this is not an openTCS XML model: it starts like a MovingAI map; use --from movingai");
  EXPECT_EQ(import_error("\n<?xml version=\"1.0\"?>\n<model/>\n", "rhcr-map", "m.xml"),
            "m.xml: this is not an RHCR KIVA .map: it starts like an openTCS XML model; use --from opentcs");
  EXPECT_EQ(import_error("Grid size (x, y)\n1,2\n", "rhcr-map", "g.grid"),
            "g.grid: this is not an RHCR KIVA .map: it starts like an RHCR .grid; use --from rhcr-grid");
  EXPECT_EQ(sniff_plant_format("garbage\n"), "");
  EXPECT_EQ(guess_plant_format("x.map", "type octile\n"), "movingai");
  EXPECT_EQ(guess_plant_format("x.map", "2,3\n"), "rhcr-map");
}

// openTCS park positions become parking places (control/parking.hpp), and survive the JSON.
TEST(IoPlant, OpenTcsParkPositionsBecomeParkingNodes) {
  const std::string model =
      "<model name=\"m\">\n"
      "<point name=\"A\" positionX=\"0\" positionY=\"0\" type=\"HALT_POSITION\"/>\n"
      "<point name=\"B\" positionX=\"1000\" positionY=\"0\" type=\"PARK_POSITION\"/>\n"
      "<point name=\"C\" positionX=\"2000\" positionY=\"0\"/>\n"
      "<path name=\"AB\" sourcePoint=\"A\" destinationPoint=\"B\"/>\n"
      "<path name=\"BC\" sourcePoint=\"B\" destinationPoint=\"C\"/>\n"
      "<location name=\"L1\"><link point=\"A\"/></location>\n"
      "<location name=\"L2\"><link point=\"C\"/></location>\n"
      "</model>\n";
  const Plant plant = Plant::from_json(import_plant(model, "opentcs", "m.xml").plant, "m.xml");
  ASSERT_EQ(plant.num_nodes(), 3);
  for (int v = 0; v < 3; ++v) EXPECT_EQ(plant.node(v).parking, plant.node(v).x == 1) << v;
  const Plant again = Plant::from_json(plant.to_json(), "again.json");
  EXPECT_TRUE(again.node(1).parking);
  EXPECT_FALSE(again.node(0).parking);
}
