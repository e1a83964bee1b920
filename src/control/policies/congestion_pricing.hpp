#pragma once
// Expected waiting priced into the routes: an arc that AGVs are heading along the other way
// costs more, in the route searches and in d*, so the candidates and the objective look past
// congestion instead of only at the distance (issue 14).
//
// After Chen, Harabor, Li & Stuckey, "Traffic flow optimisation for lifelong multi-agent path
// finding" (AAAI 2024): guide paths are planned on edge costs of 1 plus the expected delay from
// opposing traffic, so that agents spread over parallel aisles instead of meeting head-on in
// one. Here the opposing traffic of an arc u -> v is the number of AGVs whose preferred path
// (FleetSnapshot::preferred_path) takes v -> u within its next `lookahead` arcs, and the arc's
// price is `price` arcs per such AGV (rounded, at most `cap`). An AGV with a task pays them in
// its route searches, in d* and for the priced arcs its route takes within the period. Every AGV
// gets the same prices (its own path never runs against itself); they are extra costs, not
// closures: a route may take a priced arc, and pays its price (routing/route_restrictions.hpp,
// priced_arcs). With `steerable_only` (the default), only arcs a price can steer anyone off are
// priced (control/policies/steerable_arcs.hpp): not a dead end's, nor those of a corridor's
// direction that has no way round.
#include <memory>
#include <vector>

#include "control/traffic_policy.hpp"
#include "routing/candidates.hpp"

namespace agvroute {

// Whether the prices run: a price above 0, the deadlock-aware objective (the paper's runs no
// traffic policy) and the full route search (`search` as effective_route_search resolved it):
// with prices every AGV's d* becomes a search of its own, which the windowed search is there
// to avoid (docs/bench/scale.md, "Congestion prices"). The controller and summary.json ask this.
inline bool congestion_prices_run(double price, Objective objective, RouteSearch search) {
  return price > 0 && objective == Objective::deadlock_aware && search != RouteSearch::windowed;
}

class CongestionPricing final : public TrafficPolicy {
 public:
  // `plant`: the plant it prices, whose steerable arcs it works out once.
  CongestionPricing(const Plant& plant, double price, int lookahead, int cap, bool steerable_only = true);
  void apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) override;

  // The prices of one snapshot: every arc with opposing traffic and its price, by arc index.
  std::vector<RouteRestrictions::ClosedArc> prices(const FleetSnapshot& fleet) const;

 private:
  double price_;
  int lookahead_, cap_;
  std::vector<bool> steerable_;  // per arc (control/policies/steerable_arcs.hpp); all true without steerable_only
};

}  // namespace agvroute
