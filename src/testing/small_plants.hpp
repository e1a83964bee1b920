#pragma once
// Tiny plants for tests whose rules are easiest to see on a few nodes.
#include <cstdint>
#include <string>

#include "plant/plant.hpp"

namespace agvroute::testkit {

// A two-way corridor 0 - 1 - ... - 8 with stations at both ends and a one-node pocket 9
// beside node 4 (node id = index, x = id, y = 0; the pocket at (4, 1)).
Plant corridor_with_pocket();

// `plant generate --family FAMILY --width W --height H --seed S` (plant/generate.hpp).
Plant generated(const std::string& family, int width, int height, std::uint64_t seed = 1);

// A random road network of 6 x 5 junctions (`plant generate --family random --width 6
// --height 5`), a share of its roads one-way.
Plant random_roads(std::uint64_t seed, double one_way_share);

// RHCR's kiva.map, node for node: `plant generate --family kiva --width 3 --height 8`
// (1,278 nodes, 480 stations; bench lifelong's default plant).
Plant kiva_map();

}  // namespace agvroute::testkit
