// The deadlock-aware problem's and the controller's policy flags, shared by `simulate` and the
// benchmarks that run whole simulations (docs/deadlocks.md).
#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"

namespace agvroute::cli {

void add_policy_options(CLI::App& cmd, SimulationConfig& config) {
  add_choice_option(cmd, "--objective", config.candidates.objective,
                    {{"deadlock-aware", Objective::deadlock_aware}, {"paper", Objective::paper}},
                    "deadlock-aware (default: traffic blocks on single-lane corridors, evasion routes, sidings; "
                    "the paper's problem on one-way plants; docs/deadlocks.md) or paper (the paper's plain d* problem)",
                    "deadlock-aware");
  add_choice_option(cmd, "--route-search", config.candidates.route_search,
                    {{"auto", RouteSearch::automatic}, {"full", RouteSearch::full}, {"windowed", RouteSearch::windowed}},
                    "full (a shortest path to the goal per candidate route), windowed (only the period's arcs are "
                    "searched, the rest priced by the distance to the goal: a cost that does not grow with the plant; "
                    "routing/windowed_routes.hpp) or auto (full up to 5e7 AGVs x plant nodes, windowed above)",
                    "auto");
  cmd.add_option("--window-radius", config.candidates.window_radius,
                 "--route-search windowed: closed arcs are priced in within this many arcs of the AGV (at least the "
                 "horizon)")
      ->capture_default_str()->check(whole_number(1, 1'000'000));
  cmd.add_option("--max-waits", config.candidates.max_waits,
                 "deadlock-aware: every candidate route also with up to this many waits before its last arc (wait "
                 "for a junction to clear, then cross it; routing/wait_variants.hpp); 0: prefixes only. Default: "
                 "the solver's, 1 for exact and sa-onehot, 0 for the others")
      ->check(whole_number(0, 100));
  cmd.add_option("--onward-past-pickup", config.candidates.onward_past_pickup,
                 "deadlock-aware: a route that reaches its pick-up within the period goes on towards the drop-off")
      ->capture_default_str();
  cmd.add_option("--onward-past-dropoff", config.candidates.onward_past_dropoff,
                 "deadlock-aware: a loaded AGV's next task is reserved for it, and a route that reaches the "
                 "drop-off within the period goes on towards that task's pick-up")
      ->capture_default_str();
  cmd.add_option("--evasion-routes", config.candidates.evasion_routes,
                 "deadlock-aware: give blocked or stalled AGVs routes that step aside or back up")
      ->capture_default_str();
  cmd.add_option("--sidings", config.traffic.sidings,
                 "deadlock-aware: siding routes and the rule for who yields in a head-on meeting")
      ->capture_default_str();
  cmd.add_option("--traffic-blocks", config.traffic.traffic_blocks,
                 "deadlock-aware: one-direction blocks on single-lane corridors, last-in-first-out dead ends")
      ->capture_default_str();
  cmd.add_option("--corridor-flow", config.traffic.corridor_flow,
                 "deadlock-aware: one direction at a time on single-lane corridors (with --traffic-blocks)")
      ->capture_default_str();
  cmd.add_option("--corridor-flow-contested", config.traffic.corridor_flow_contested,
                 "deadlock-aware: a corridor gets a flow only once the traffic contests it (AGVs face each other "
                 "at or in it in two periods at most 3 apart); false: every corridor in use has one")
      ->capture_default_str();
  cmd.add_option("--corridor-flow-memory", config.traffic.corridor_flow_memory,
                 "deadlock-aware: periods a contested corridor keeps its flow after its last contest, at least "
                 "(and while AGVs are in it or heading in)")
      ->capture_default_str()->check(whole_number(1, 1'000'000));
  cmd.add_option("--corridor-flow-contests", config.traffic.corridor_flow_contests,
                 "deadlock-aware: contests in a row (each at most 3 periods after the one before) that give a "
                 "corridor its flow")
      ->capture_default_str()->check(whole_number(1, 1'000'000));
  cmd.add_option("--corridor-flow-only-ways", config.traffic.corridor_flow_only_ways,
                 "deadlock-aware: also give a flow to a corridor that is the only way from one of its ends to the "
                 "other (closing it sends nobody round; by default the conflict rows and the yield rule settle who "
                 "goes first there)")
      ->capture_default_str();
  cmd.add_option("--priced-closures", config.candidates.priced_closures,
                 "deadlock-aware: route searches weigh a closed arc by its d* surcharge instead of as forbidden "
                 "(routes are still cut before it)")
      ->capture_default_str();
  cmd.add_option("--congestion-price", config.traffic.congestion_price,
                 "deadlock-aware: an arc costs this many extra arcs, in the route searches and in d*, per AGV whose "
                 "preferred path takes it the other way soon (expected waiting; control/policies/"
                 "congestion_pricing.hpp); 0: off")
      ->capture_default_str()->check(finite_number(0, 1000));
  cmd.add_option("--congestion-lookahead", config.traffic.congestion_lookahead,
                 "--congestion-price: arcs of each AGV's preferred path that count as its traffic (0: the horizon)")
      ->capture_default_str()->check(whole_number(0, 1'000'000));
  cmd.add_option("--congestion-cap", config.traffic.congestion_cap,
                 "--congestion-price: an arc's price in arcs at most")
      ->capture_default_str()->check(whole_number(1, 1'000'000));
  cmd.add_option("--congestion-steerable-only", config.traffic.congestion_steerable_only,
                 "--congestion-price: price only arcs a price can steer anyone off (not a dead end's, nor a "
                 "corridor's in a direction without a way round; control/policies/steerable_arcs.hpp); false: every arc")
      ->capture_default_str();
  cmd.add_option("--dead-end-stack", config.traffic.dead_end_stack,
                 "deadlock-aware: a dead end takes a further AGV when all inside are deeper in than it must go "
                 "(false: one AGV at a time)")
      ->capture_default_str();
  cmd.add_option("--rescue-after", config.traffic.rescue_after,
                 "deadlock-aware: periods an AGV with a task may stand before PIBT leads it out (0: off)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd.add_option("--rescue-hold", config.traffic.rescue_hold,
                 "deadlock-aware: periods a rescued AGV stays led by PIBT")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd.add_option("--rescue-no-progress", config.traffic.rescue_no_progress,
                 "deadlock-aware: periods an AGV with a task may go without coming closer to its goal, moving or "
                 "not, before PIBT leads it (a livelock; 0: off)")
      ->capture_default_str()->check(whole_number(0, 1'000'000));
  cmd.add_option("--fault-traps", config.traffic.fault_traps,
                 "keep AGVs out of the nodes a broken-down AGV or a blocked resource cuts off from the rest of the "
                 "plant, unless their goal is there (docs/faults.md)")
      ->capture_default_str();
  cmd.add_option("--pibt-candidates", config.traffic.pibt_candidates,
                 "deadlock-aware: PIBT's plan for the period as one more candidate route per AGV")
      ->capture_default_str();
  cmd.add_option("--pibt-tie-cost", config.candidates.suggestion_tie_cost,
                 "deadlock-aware, with --pibt-candidates: what every route but PIBT's costs more, so that ties "
                 "between plans go to PIBT's (0: off)")
      ->capture_default_str()->check(finite_number(0, 1e6));
  add_choice_option(cmd, "--parking", config.traffic.parking,
                    {{"marked", ParkingMode::marked}, {"auto", ParkingMode::automatic}, {"off", ParkingMode::off}},
                    "deadlock-aware: idle AGVs go to parking places: marked (the plant's \"parking\" nodes), "
                    "auto (those, else every non-station node that blocks nobody's only way) or off "
                    "(control/parking.hpp)",
                    "marked");
  cmd.add_option("--aging", config.candidates.aging, "deadlock-aware: weight added per stalled period")
      ->capture_default_str()->check(finite_number(0, 1e6));
  cmd.add_option("--priority-weight", config.candidates.priority,
                 "deadlock-aware: weight spread of the priority order")
      ->capture_default_str()->check(finite_number(0, 1e6));
  cmd.add_option("--deadlock-wait", config.deadlock_wait,
                 "periods of waiting on a chain into a cycle or a parked AGV that count as a deadlock")
      ->capture_default_str()->check(whole_number(1, 1'000'000));
  add_choice_option(cmd, "--dispatch", config.dispatch,
                    {{"auto", TaskDispatch::automatic},
                     {"first-come", TaskDispatch::first_come},
                     {"assignment", TaskDispatch::assignment}},
                    fmt::format("first-come (a free AGV takes the next task), assignment (free AGVs matched to the "
                                "open tasks by least distance, ties to the longest-waiting task; "
                                "control/task_assignment.hpp) or auto (assignment up to {} AGVs, first-come above "
                                "and under --objective paper)",
                                kFleetDispatchUpTo),
                    config.dispatch == TaskDispatch::first_come   ? "first-come"
                    : config.dispatch == TaskDispatch::assignment ? "assignment"
                                                                  : "auto");
  const std::string swaps_default = config.task_swaps ? (*config.task_swaps ? "true" : "false")
                                                      : fmt::format("true up to {} AGVs, false above", kFleetDispatchUpTo);
  cmd.add_option_function<bool>(
      "--task-swaps", [&config](const bool& on) { config.task_swaps = on; },
      "AGVs on their way to their pick-ups exchange tasks where that shortens both ways in sum (undoes crossings; "
      "control/task_swap.hpp); never under --objective paper. Default: " + swaps_default);
  cmd.add_option("--dispatch-lookahead", config.dispatch_lookahead,
                 "assignment: open tasks in the window beyond one per AGV asking")
      ->capture_default_str()->check(whole_number(0, 10'000));
  cmd.add_option("--replan-every", config.replan_every,
                 "period-based solvers: execute this many steps of each plan, then plan again from a fresh snapshot, "
                 "still H steps ahead (rolling re-planning; 0: once per period, as the paper). Default: every step "
                 "up to 500 AGVs, once per period above and under --objective paper")
      ->check(whole_number(0, 100));
  cmd.add_option("--component-fallback", config.component_fallback,
                 "period-based solvers: a plan that breaks a constraint takes the greedy plan's routes only in the "
                 "conflict components where it does; false: the greedy plan for the whole period, as the paper")
      ->capture_default_str();
}

}  // namespace agvroute::cli
