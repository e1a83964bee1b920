#pragma once
// Priced closures: the candidate route searches weigh an arc closed by a traffic policy as the
// objective does (its d* surcharge, routing/route_restrictions.hpp), not as forbidden.
//
// After Chen, Harabor, Li & Stuckey, "Traffic flow optimisation for lifelong multi-agent path
// finding" (AAAI 2024): guide paths are planned on edge costs of 1 plus the expected delay from
// opposing traffic, so an agent goes round a contraflow only where going round is cheaper than
// waiting for it. Here the expected delay of a closed arc is its surcharge, which d* already
// charges at a route's end. With closed arcs forbidden in the searches (the default), every
// candidate of an AGV whose shortest way runs against a corridor's flow goes round, even where
// d* rates waiting for the flow to turn as better: the AGV is offered only detours and standing
// still, and takes the detour or stands where it could have closed up. Priced, the first
// candidate is the way d* rates best (cut before the closed arc, so the AGV closes up and waits
// there), and the penalty method's further candidates still offer the way round.
// A route is still never planned through a closed arc (routing/candidates.cpp cuts it there).

namespace agvroute {

// The search weight, on top of 1, of an arc closed with d* surcharge `surcharge`.
inline long priced_closure_weight(long surcharge) { return surcharge; }

}  // namespace agvroute
