#pragma once
// What the controller's traffic policies may tell the problem builder about one AGV, in the
// problem's own terms (arcs, nodes, costs). routing/ knows these restrictions, not the policies
// that set them (control/policies/); every solver then obeys them, because they shape the
// candidate routes and their costs.
#include <memory>
#include <vector>

namespace agvroute {

struct RouteRestrictions {
  // An arc no candidate route may take (a route is cut before it). In d*, the remaining
  // distance at a route's end, the arc costs `surcharge` extra arcs: the expected wait for an
  // arc shut for now, or more than any way round for an arc that stays shut while the AGV is
  // where it is, so that going on and round is progress.
  struct ClosedArc {
    int arc = -1;
    long surcharge = 0;
  };
  std::vector<ClosedArc> closed_arcs;
  // Arcs a route may take at a price: extra arcs in the route searches, in d* and for a route
  // that takes them within the period (the expected wait for opposing traffic,
  // control/policies/congestion_pricing.hpp). Shared: every AGV gets the same prices.
  // Each priced arc once, `surcharge` its price.
  std::shared_ptr<const std::vector<ClosedArc>> priced_arcs;
  // Nodes no route may end on; waiting on one costs more than any way round.
  std::vector<int> no_stop;
  // A path another AGV needs (node indices), and where that AGV stands: the AGV gets a
  // siding route to the nearest node off the path that does not pass through `pusher_node`.
  std::vector<int> keep_clear;
  int pusher_node = -1;
  // Give way: the AGV's goal routes are cut before they run onto `keep_clear`, its weight
  // drops to CandidateOptions::yield_weight, and routes that end on `keep_clear` cost more.
  bool give_way = false;
  // The AGV cannot move (broken down): its only route is to stay put.
  bool immobile = false;

  bool empty() const {
    return closed_arcs.empty() && !priced_arcs && no_stop.empty() && keep_clear.empty() && !give_way && !immobile;
  }
};

}  // namespace agvroute
