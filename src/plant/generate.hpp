#pragma once
// Seeded plant generators: layouts of the kinds fleets are deployed in, for testing
// controllers on plants nobody tuned them for (`agvroute plant generate`, `bench robustness`).
// Every edge is 1 m; every generated plant is strongly connected (a last pass turns one-way
// roads between strongly connected parts into two-way ones until it is), so Plant accepts it.
//
//   grid      two-way grid of W x H intersections, `spacing` m apart, stations on the roads
//             (the open grids of RHCR's and the League of Robot Runners' random maps).
//   aisles    a warehouse of W single-lane two-way aisles of H m, joined by `cross` two-way
//             cross aisles at rows drawn from the seed, two stations inside every aisle at
//             places drawn from the seed, and a perimeter ring (top and
//             bottom roads) that is one-way or two-way (`ring_two_way`): the picker-to-parts
//             layout of Tompkins et al., Facilities Planning (4th ed., 2010), ch. 10.
//   fishbone  a two-way spine with W dead-end spurs on each side, each 1..H m long (drawn from
//             the seed; at one place in four one side has none), a station at every spur's
//             end and one inside spurs of 3 m or more, and a one-way return loop below (Gue & Meller,
//             "Aisle configurations for unit-load warehouses", IIE Transactions 41, 2009).
//   sorting   a one-way grid of W x H intersections, rows and columns alternating direction
//             (Manhattan), induct stations as lay-bys on the west column and eject stations as
//             lay-bys inside the grid, three places in four taken, drawn from the seed (the parcel-sorting maps of Li et al., "Lifelong
//             multi-agent path finding in large-scale warehouses", AAAI 2021).
//   kiva      RHCR's kiva.map scaled: W x H shelf blocks (`spacing` shelves long, default 10) in
//             bands of endpoint row, shelf row, endpoint row, aisle row, a 6-column margin each
//             side; every endpoint (a cell beside a shelf) is a station; aisles two-way, or one-way
//             alternating (`one_way_aisles`). The defaults (3 x 8) are kiva.map itself (1,278
//             nodes, 480 stations); 12 x 32 has 14,865 nodes and 7,680 stations; 24 x 56 has
//             48,885 nodes (Li et al., "Lifelong multi-agent path finding in large-scale
//             warehouses", AAAI 2021).
//   random    a W x H grid with a random share of its roads removed, each remaining road
//             one-way (random direction) with probability `one_way_share`, else two-way;
//             stations at random road nodes.
// The same family, seed and sizes give the same plant on every machine (util/rng.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace agvroute {

struct GenerateOptions {
  std::string family = "grid";
  std::uint64_t seed = 1;
  // 0 = the family's default: grid 5 x 4, aisles 8 aisles of 8 m, fishbone 6 spurs of 3 m a
  // side, sorting 6 x 6, random 5 x 5, kiva 3 x 8; spacing 3 m (fishbone 2 m, kiva 10 m);
  // 12 stations (grid, random).
  int width = 0;    // grid/sorting/random: intersections across; aisles: aisles; fishbone: spurs a side;
                    // kiva: shelf blocks across (up to 40)
  int height = 0;   // grid/sorting/random: intersections down; aisles: aisle length (m); fishbone: spur length (m);
                    // kiva: shelf bands down (up to 80)
  int spacing = 0;  // m between intersections / aisles / spurs; kiva: shelf length (up to 20)
  int stations = 0; // grid, random: number of stations (the other families place their own)
  int cross = 1;    // aisles: number of cross aisles
  bool ring_two_way = false;    // aisles: two-way perimeter ring
  bool one_way_aisles = false;  // kiva: one-way aisles
  double one_way_share = 0.5;   // random: share of one-way roads
};

std::vector<std::string> plant_families();  // in the order above

// Whether the seed draws the family's layout: false for kiva, whose sizes alone fix it (its
// seeds differ in name only), so that a benchmark over seeds must vary something else there.
// InputError (--family) for an unknown family.
bool seed_draws_layout(const std::string& family);

// Checks the options (InputError naming the flag: --family, --width, ...) and fills in the
// family's defaults; call before generating anything.
GenerateOptions checked_generate_options(GenerateOptions options);

// The plant JSON (plant/plant.hpp's format), named "<family>-<seed>". Checks the options first.
nlohmann::json generate_plant(const GenerateOptions& options);

}  // namespace agvroute
