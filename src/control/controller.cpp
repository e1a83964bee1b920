// The controllers --solver can name: every solver of the registry as a period controller, and
// the controllers that plan on the plant themselves. Add a controller here.
#include "control/controller.hpp"

#include <algorithm>
#include <functional>
#include <map>

#include "control/period_controller.hpp"
#include "control/pibt.hpp"
#include "util/errors.hpp"

namespace agvroute {

namespace {

using ControllerFactory = std::function<std::unique_ptr<Controller>(const SolverOptions&)>;

const std::map<std::string, ControllerFactory>& plant_controllers() {
  static const std::map<std::string, ControllerFactory> table = {
      {"pibt", [](const SolverOptions&) { return std::make_unique<PibtController>(); }},
  };
  return table;
}

}  // namespace

std::unique_ptr<Controller> make_controller(const std::string& name, const SolverOptions& options) {
  if (auto it = plant_controllers().find(name); it != plant_controllers().end()) return it->second(options);
  const std::vector<std::string> solvers = solver_names();
  if (std::find(solvers.begin(), solvers.end(), name) == solvers.end()) {
    std::string known;
    for (const auto& key : controller_names()) known += (known.empty() ? "" : ", ") + key;
    fail_input("--solver", "unknown solver \"" + name + "\" (known: " + known + ")");
  }
  return std::make_unique<PeriodController>(make_solver(name, options));
}

std::vector<std::string> controller_names() {
  std::vector<std::string> names = solver_names();
  for (const auto& [name, factory] : plant_controllers()) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace agvroute
