#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "plant/plant.hpp"
#include "util/files.hpp"

namespace agvroute::cli {

namespace {

void add_plant_command(CLI::App& app) {
  CLI::App* plant_cmd = app.add_subcommand("plant", "inspect, export and convert plants");
  plant_cmd->require_subcommand(1);

  auto info_file = std::make_shared<std::string>();
  CLI::App* info = plant_cmd->add_subcommand("info", "check a plant file and print its size");
  info->add_option("file", *info_file, "plant file; default: the built-in plant")->check(CLI::ExistingFile);
  info->callback([info_file] {
    const Plant plant = info_file->empty() ? Plant::default_plant() : Plant::load(*info_file);
    int two_way = 0;
    for (int s = 0; s < plant.num_segments(); ++s) two_way += plant.segment_is_two_way(s);
    fmt::print("{}: {} nodes ({} stations), {} unit arcs, {} road segments ({} two-way)\n",
               plant.name().empty() ? "plant" : plant.name(), plant.num_nodes(), plant.stations().size(),
               plant.num_arcs(), plant.num_segments(), two_way);
  });

  auto out_file = std::make_shared<std::string>();
  CLI::App* def = plant_cmd->add_subcommand("default", "write the built-in default plant as JSON");
  def->add_option("--out", *out_file, "output file; default: standard output")->check(output_file());
  def->callback([out_file] {
    const std::string text = Plant::default_plant().to_json().dump(1) + "\n";
    if (out_file->empty()) {
      fmt::print("{}", text);
    } else {
      write_text_file_atomically(*out_file, text);
    }
  });
}

}  // namespace

AGVROUTE_COMMAND(50, add_plant_command);

}  // namespace agvroute::cli
