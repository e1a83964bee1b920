#include <gtest/gtest.h>

#include <deque>
#include <set>

#include "plant/generate.hpp"
#include "plant/plant.hpp"
#include "util/errors.hpp"

using namespace agvroute;

namespace {

// Nodes reachable from node 0 along arcs (forward) or against them (backward).
int reachable(const Plant& plant, bool forward) {
  std::vector<bool> seen(plant.num_nodes(), false);
  std::deque<int> queue{0};
  seen[0] = true;
  int count = 1;
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (int a : forward ? plant.out_arcs(v) : plant.in_arcs(v)) {
      const int w = forward ? plant.arc(a).to : plant.arc(a).from;
      if (!seen[w]) seen[w] = true, ++count, queue.push_back(w);
    }
  }
  return count;
}

bool strongly_connected(const Plant& plant) {
  return reachable(plant, true) == plant.num_nodes() && reachable(plant, false) == plant.num_nodes();
}

int two_way_segments(const Plant& plant) {
  int n = 0;
  for (int s = 0; s < plant.num_segments(); ++s) n += plant.segment_is_two_way(s);
  return n;
}

// Nodes with a single neighbour: the ends of dead ends.
int dead_end_tips(const Plant& plant) {
  int n = 0;
  for (int v = 0; v < plant.num_nodes(); ++v) {
    std::set<int> neighbours;
    for (int a : plant.out_arcs(v)) neighbours.insert(plant.arc(a).to);
    for (int a : plant.in_arcs(v)) neighbours.insert(plant.arc(a).from);
    n += neighbours.size() == 1;
  }
  return n;
}

Plant generated(GenerateOptions o) { return Plant::from_json(generate_plant(o), "generated"); }

std::string error_of(GenerateOptions o) {
  try {
    generate_plant(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(GeneratePlant, EveryFamilySeedAndSizeIsAStronglyConnectedValidPlant) {
  for (const std::string& family : plant_families()) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      for (int size : {0, 3, 7}) {
        GenerateOptions o;
        o.family = family;
        o.seed = seed;
        o.width = size;
        o.height = size;
        if (family == "random") o.one_way_share = 0.5 + 0.08 * static_cast<double>(seed - 1) - (seed > 3 ? 0.5 : 0);
        SCOPED_TRACE(family + " seed " + std::to_string(seed) + " size " + std::to_string(size));
        const Plant plant = generated(o);
        EXPECT_TRUE(strongly_connected(plant));
        EXPECT_GE(plant.stations().size(), 2u);
      }
    }
  }
}

TEST(GeneratePlant, SameSeedSamePlantOtherSeedOtherPlant) {
  // Every family draws something from the seed, so a benchmark's seeds are different plants.
  // kiva is RHCR's fixed warehouse layout, sized by W x H only: its seed changes nothing.
  for (const std::string& family : plant_families()) {
    if (family == "kiva") continue;
    GenerateOptions a;
    a.family = family;
    GenerateOptions b = a;
    b.seed = 2;
    EXPECT_EQ(generate_plant(a), generate_plant(a)) << family;
    EXPECT_NE(generate_plant(a)["nodes"], generate_plant(b)["nodes"]) << family;
  }
}

TEST(GeneratePlant, FamiliesHaveTheirShape) {
  GenerateOptions o;
  o.family = "grid";
  Plant grid = generated(o);
  EXPECT_EQ(two_way_segments(grid), grid.num_segments());
  EXPECT_EQ(dead_end_tips(grid), 0);

  o.family = "sorting";
  Plant sorting = generated(o);
  EXPECT_EQ(two_way_segments(sorting), 0);  // a one-way Manhattan grid needs no repair
  EXPECT_GE(sorting.stations().size(), 10u);

  o.family = "fishbone";
  Plant fishbone = generated(o);
  // Six places for spurs, on one or both sides: 6..12 dead ends, a station at every tip.
  EXPECT_GE(dead_end_tips(fishbone), 6);
  EXPECT_LE(dead_end_tips(fishbone), 12);
  for (int v = 0; v < fishbone.num_nodes(); ++v) {
    const bool tip = fishbone.out_arcs(v).size() == 1 && fishbone.in_arcs(v).size() == 1 &&
                     fishbone.arc(fishbone.out_arcs(v)[0]).to == fishbone.arc(fishbone.in_arcs(v)[0]).from;
    if (tip) {
      EXPECT_TRUE(fishbone.node(v).station) << "tip " << v;
    }
  }
  EXPECT_GT(fishbone.num_segments(), two_way_segments(fishbone));  // the one-way loop

  o.family = "aisles";
  Plant one_way_ring = generated(o);
  o.ring_two_way = true;
  Plant two_way_ring = generated(o);
  EXPECT_EQ(two_way_segments(two_way_ring), two_way_ring.num_segments());
  EXPECT_LT(two_way_segments(one_way_ring), one_way_ring.num_segments());
  // Stations inside the aisles: on a two-way road, with roads on both sides.
  for (int s : one_way_ring.stations()) {
    EXPECT_EQ(one_way_ring.out_arcs(s).size(), 2u);
    for (int a : one_way_ring.out_arcs(s)) EXPECT_TRUE(one_way_ring.segment_is_two_way(one_way_ring.arc(a).segment));
  }

  o = {};
  o.family = "random";
  o.one_way_share = 0;
  Plant all_two_way = generated(o);
  EXPECT_EQ(two_way_segments(all_two_way), all_two_way.num_segments());
  o.one_way_share = 1;
  Plant mostly_one_way = generated(o);
  EXPECT_TRUE(strongly_connected(mostly_one_way));  // the repair pass made it so
  EXPECT_LT(two_way_segments(mostly_one_way), mostly_one_way.num_segments());
}

TEST(GeneratePlant, KivaIsRhcrsKivaMapAndScales) {
  GenerateOptions o;
  o.family = "kiva";
  const Plant kiva = generated(o);  // kiva.map: 33 x 46 cells, 240 of them shelves, 480 endpoints
  EXPECT_EQ(kiva.num_nodes(), 33 * 46 - 240);
  EXPECT_EQ(kiva.stations().size(), 480u);
  EXPECT_EQ(two_way_segments(kiva), kiva.num_segments());
  EXPECT_EQ(dead_end_tips(kiva), 0);
  for (int s : kiva.stations()) EXPECT_LE(kiva.out_arcs(s).size(), 3u);  // a shelf beside it
  o.width = 12;
  o.height = 32;
  const Plant big = generated(o);
  EXPECT_EQ(big.num_nodes(), 14865);
  EXPECT_EQ(big.stations().size(), 7680u);
  o.one_way_aisles = true;
  const Plant one_way = generated(o);
  EXPECT_EQ(one_way.num_nodes(), 14865);
  EXPECT_TRUE(strongly_connected(one_way));
  EXPECT_LT(two_way_segments(one_way), one_way.num_segments() / 100);
}

TEST(GeneratePlant, BadOptionsNameTheFlag) {
  GenerateOptions o;
  o.family = "maze";
  EXPECT_NE(error_of(o).find("--family"), std::string::npos);
  o = {};
  o.width = 1;
  EXPECT_NE(error_of(o).find("--width"), std::string::npos);
  o = {};
  o.height = 61;
  EXPECT_NE(error_of(o).find("--height"), std::string::npos);
  o = {};
  o.stations = 5000;
  EXPECT_NE(error_of(o).find("--stations"), std::string::npos);
  o = {};
  o.stations = 200;  // in range, but a 5 x 4 grid has fewer road nodes
  EXPECT_NE(error_of(o).find("--stations"), std::string::npos);
  o = {};
  o.family = "fishbone";
  o.stations = 4;
  EXPECT_NE(error_of(o).find("--stations"), std::string::npos);
  o.stations = 0;
  o.cross = 2;
  EXPECT_NE(error_of(o).find("--cross-aisles"), std::string::npos);
  o = {};
  o.family = "aisles";
  o.cross = 9;
  EXPECT_NE(error_of(o).find("--cross-aisles"), std::string::npos);
  o = {};
  o.one_way_share = 1.5;
  EXPECT_NE(error_of(o).find("--one-way-share"), std::string::npos);
}
