#pragma once
// The arcs a congestion price can steer anyone off (control/policies/congestion_pricing.hpp).
//
// A price on an arc against the coming traffic is there to send AGVs another way (Chen, Harabor,
// Li & Stuckey, "Traffic flow optimisation for lifelong multi-agent path finding", AAAI 2024:
// agents spread over parallel aisles). On an arc of a single-lane corridor
// (control/policies/corridor_map.hpp) that has no way round in the arc's direction there is no
// other way to send anyone: every AGV that must get through pays the price whatever it does,
// and the price only makes waiting look as good as going (its d* grows, what the period's move
// gains does not). So such arcs carry no price: a dead end's arcs, and the arcs of a through
// corridor in a direction with no way round (CorridorMap::has_way_round; a fishbone's spine
// in the direction its one-way return loop does not go). Arcs between junctions, and corridors with a way round,
// keep their prices (every corridor of RHCR's kiva.map has one, so its runs are unchanged).
#include <vector>

#include "plant/plant.hpp"

namespace agvroute {

// Per arc index: whether a price on it can steer an AGV onto another way.
std::vector<bool> steerable_arcs(const Plant& plant);

}  // namespace agvroute
