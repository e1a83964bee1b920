// agvroute plant convert: plants from MovingAI, RHCR and openTCS to our JSON, and ours to
// grid maps. Extends the "plant" command (order 50), hence order 60.
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "io/plant_formats.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute::cli {

namespace {

struct ConvertFlags {
  std::string input, from, to = "json", out;
};

void run_convert(const ConvertFlags& flags) {
  const std::string text = read_text_file(flags.input);
  const std::string from = flags.from.empty() ? guess_plant_format(flags.input, text) : flags.from;
  if (from.empty())
    fail_input(flags.input, "cannot tell the format from the name; give --from movingai|rhcr-grid|rhcr-map|opentcs|json");
  std::string output, summary;
  if (from == "json") {
    if (flags.to == "json") fail_input("--to", "converting JSON to JSON: give --to movingai or --to rhcr-grid");
    const Plant plant = Plant::load(flags.input);
    output = flags.to == "movingai" ? export_movingai(plant, flags.input) : export_rhcr_grid(plant, flags.input);
  } else {
    if (flags.to != "json") fail_input("--to", "a " + from + " plant converts to json; convert that file further");
    const ImportedPlant imported = import_plant(text, from, flags.input);
    const Plant plant = Plant::from_json(imported.plant, flags.input);
    output = imported.plant.dump(1) + "\n";
    summary = fmt::format("plant convert: {} nodes ({} stations), {} roads{}\n", plant.num_nodes(),
               plant.stations().size(), imported.plant["edges"].size(),
               imported.dropped_nodes ? fmt::format("; dropped {} nodes outside the largest strongly connected part",
                                                    imported.dropped_nodes)
                                      : "");
  }
  if (flags.out.empty()) {
    fmt::print("{}", output);
  } else {
    write_text_file_atomically(flags.out, output);
  }
  // Only once the output is complete: an error after it would make two lines.
  finish_standard_output();
  fmt::print(stderr, "{}", summary);
}

void add_plant_convert_command(CLI::App& app) {
  auto flags = std::make_shared<ConvertFlags>();
  CLI::App* cmd = app.get_subcommand("plant")->add_subcommand(
      "convert", "convert a MovingAI, RHCR or openTCS plant to plant JSON, or plant JSON to a grid map");
  cmd->add_option("input", flags->input, "plant file to read")->required()->check(CLI::ExistingFile);
  cmd->add_option("--from", flags->from,
                  "movingai | rhcr-grid | rhcr-map | opentcs | json; default: from the file name (.map, .grid, .xml, .json)")
      ->check(CLI::IsMember({"movingai", "rhcr-grid", "rhcr-map", "opentcs", "json"}));
  cmd->add_option("--to", flags->to, "json (from the other formats), or movingai | rhcr-grid (from json)")
      ->capture_default_str()
      ->check(CLI::IsMember({"json", "movingai", "rhcr-grid"}));
  cmd->add_option("--out", flags->out, "output file; default: standard output")->check(output_file());
  cmd->callback([flags] { run_convert(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(60, add_plant_convert_command);

}  // namespace agvroute::cli
