// The controllers' behaviour, pinned: greedy, exact, sa-onehot and pibt on the default plant and
// on the two-way warehouse, step for step. The hashes were recorded from the code before the
// world/controller split (docs/architecture.md), and re-recorded where the jam rescue
// (control/jam_rescue.hpp) changed the runs (greedy on the default plant; greedy, exact and
// sa-onehot on the two-way plants), and where the exact solver's presolve of dominated routes
// made CBC pick another of several equally good plans (exact on all three plants), where the
// tight QUBO penalties changed sa-onehot's reads, and where deadlock-aware routes began to go on
// past a pick-up, and again past a drop-off with the next task reserved (greedy, exact and
// sa-onehot on all three plants, both times), and where PIBT's plan joined the candidates
// by default (greedy, exact and sa-onehot on all three plants), and where sa-onehot began to
// plan by conflict components after the presolve of dominated routes (sa-onehot, all three), and
// where the corridor flow became one only where the traffic contests a corridor (greedy, exact
// and sa-onehot on the two-way warehouse; the others have no two-way through corridor), and
// where exact and sa-onehot began to get timed routes by default (routing/wait_variants.hpp;
// exact and sa-onehot, all three), and where period-based controllers began to plan every step
// and loaded AGVs to reserve their next task only within reach of the drop-off, and a corridor
// to get its flow only after four contests in a row (greedy, exact and sa-onehot, all three), and
// where the jam rescue began to lead AGVs that get no closer to their goals (greedy on the two
// two-way plants, exact on the mixed one; greedy's livelock on the two-way warehouse, 81 tasks,
// is gone), and where PIBT's suggested paths began to follow the fleet's clock and ties to go to
// them on one-way roads (greedy, exact and sa-onehot, all three), and where the congestion
// prices left the arcs they cannot steer anyone off (control/policies/steerable_arcs.hpp:
// sa-onehot on the two two-way plants), and where task swaps became the default (control/
// task_swap.hpp: every controller on all three plants, PIBT too), and then the assignment
// dispatch (control/task_assignment.hpp: all again); a change of any AGV's position,
// task or event in any step changes them. When a change of
// behaviour is intended, rerun with AGVROUTE_PRINT_TRACE_HASHES=1 to print the new hashes, and
// say why in the commit.
#include <cstdint>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "control/simulator.hpp"
#include "control/pibt.hpp"
#include "plant/plant.hpp"

using namespace agvroute;

namespace {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

struct Golden {
  const char* plant;
  const char* solver;
  std::uint64_t hash;
};

Plant plant_named(const std::string& name) {
  if (name == "default") return Plant::default_plant();
  return Plant::load(std::string(AGVROUTE_SOURCE_DIR) + "/plants/" + name + ".json");
}

}  // namespace

class GoldenTraces : public ::testing::TestWithParam<Golden> {};

TEST_P(GoldenTraces, StepForStepAsRecorded) {
  const Golden golden = GetParam();
  const Plant plant = plant_named(golden.plant);
  SolverOptions options;
  options.reads = 20;
  auto controller = make_controller(golden.solver, options);
  SimulationConfig config;
  config.agvs = 20;
  config.iterations = 200;
  config.seed = 3;
  const SimulationResult result = simulate(plant, *controller, config);
  const std::uint64_t hash = fnv1a(trace_json(result).dump());
  if (std::getenv("AGVROUTE_PRINT_TRACE_HASHES"))
    std::printf("{\"%s\", \"%s\", 0x%016llxull},  // %d tasks\n", golden.plant, golden.solver,
                static_cast<unsigned long long>(hash), result.completed_tasks);
  EXPECT_EQ(hash, golden.hash) << golden.plant << " " << golden.solver << ": " << result.completed_tasks << " tasks";
  EXPECT_EQ(result.collisions, 0);
}

INSTANTIATE_TEST_SUITE_P(Controllers, GoldenTraces,
                         ::testing::Values(
                             Golden{"default", "greedy", 0xa62347ff915ffeb0ull}  /* 471 tasks */,
                             Golden{"default", "exact", 0xf68fe944593de6f0ull}  /* 475 tasks */,
                             Golden{"default", "sa-onehot", 0x925f1cc0133efdc0ull}  /* 470 tasks */,
                             Golden{"default", "pibt", 0xf64c4ebfdfa3c049ull}  /* 475 tasks */,
                             Golden{"warehouse-two-way", "greedy", 0x84b1c9d251cf6537ull}  /* 308 tasks */,
                             Golden{"warehouse-two-way", "exact", 0x3bc8372bb0736772ull}  /* 341 tasks */,
                             Golden{"warehouse-two-way", "sa-onehot", 0xa2437075d664de8bull}  /* 332 tasks */,
                             Golden{"warehouse-two-way", "pibt", 0x21587d010cfcdc1cull}  /* 42 tasks */,
                             Golden{"mixed", "greedy", 0x343cdb1811783663ull}  /* 305 tasks */,
                             Golden{"mixed", "exact", 0xc4fa9c75db945b2cull}  /* 318 tasks */,
                             Golden{"mixed", "sa-onehot", 0x31ebe8ee128ac1d7ull}  /* 330 tasks */,
                             Golden{"mixed", "pibt", 0x8582444e10c446d2ull}  /* 7 tasks */),
                         [](const auto& info) {
                           std::string name = std::string(info.param.plant) + "_" + info.param.solver;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });
