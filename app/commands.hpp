#pragma once
// Each command lives in its own file under app/commands/ and registers itself with
// AGVROUTE_COMMAND(order, function): `function(CLI::App&)` adds its subcommand(s) and a
// callback that does the work through the library. Commands are thin: they read flags,
// call library functions and print. `order` fixes the order in --help (and lets a command
// extend another one's subcommand, e.g. "plant convert" after "plant").
#include <CLI/CLI.hpp>

#include "control/faults.hpp"
#include "control/simulator.hpp"
#include "solvers/solver.hpp"

namespace agvroute::cli {

using CommandFunction = void (*)(CLI::App&);
struct CommandRegistrar {
  CommandRegistrar(int order, CommandFunction add);
};
void add_registered_commands(CLI::App& app);

// Adds solver tuning flags (--time-limit, --reads, --threads, ...) to `command`.
void add_solver_options(CLI::App& command, SolverOptions& options);
// After parsing: a solver flag given on the command line that `solver` does not read is an
// InputError naming the flag (the registry, solvers/solver.hpp, says what each solver reads).
void check_solver_flags(const CLI::App& command, const std::string& solver);
// The deadlock-aware problem's and the controller's policy flags (--objective, --sidings,
// --corridor-flow, --rescue-after, --dispatch, ...; app/commands/policy_flags.cpp).
void add_policy_options(CLI::App& command, SimulationConfig& config);
// The fault-model flags (app/commands/fault_flags.cpp), and the FaultConfig they make on a plant
// (InputError naming the flag or file on a bad one).
struct FaultFlags {
  FaultConfig config;
  std::vector<int> breakdown_steps, person_steps;
  std::string blocked_file;
  std::vector<std::string> manual_moves, breakdowns;
};
void add_fault_options(CLI::App& command, FaultFlags& flags);
FaultConfig fault_config(const FaultFlags& flags, const Plant& plant, int agvs);

// "greedy, exact, ..." for help texts.
std::string solver_list();

}  // namespace agvroute::cli

#define AGVROUTE_COMMAND_CAT2(a, b) a##b
#define AGVROUTE_COMMAND_CAT(a, b) AGVROUTE_COMMAND_CAT2(a, b)
#define AGVROUTE_COMMAND(order, function) \
  static const ::agvroute::cli::CommandRegistrar AGVROUTE_COMMAND_CAT(agvroute_command_, __LINE__){order, function}
