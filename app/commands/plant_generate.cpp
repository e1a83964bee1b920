// agvroute plant generate: a seeded plant of one of the layout families (plant/generate.hpp).
// Extends the "plant" command (order 50), hence order 61.
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "plant/generate.hpp"
#include "plant/plant.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute::cli {

namespace {

struct GenerateFlags {
  GenerateOptions options;
  std::string ring = "one-way";
  std::string aisles = "two-way";
  std::string out;
};

void run_generate(GenerateFlags flags) {
  if (flags.ring != "one-way" && flags.ring != "two-way")
    fail_input("--ring", "must be one-way or two-way, got \"" + flags.ring + "\"");
  flags.options.ring_two_way = flags.ring == "two-way";
  if (flags.aisles != "one-way" && flags.aisles != "two-way")
    fail_input("--aisles", "must be one-way or two-way, got \"" + flags.aisles + "\"");
  flags.options.one_way_aisles = flags.aisles == "one-way";
  if (!flags.out.empty() && std::filesystem::is_directory(flags.out)) fail_input(flags.out, "is a folder, not a file");
  const nlohmann::json doc = generate_plant(flags.options);  // checks the flags first
  const Plant plant = Plant::from_json(doc, doc.value("name", "generated plant"));
  const std::string text = doc.dump(1) + "\n";
  if (flags.out.empty()) {
    fmt::print("{}", text);
  } else {
    write_text_file_atomically(flags.out, text);
  }
  int two_way = 0;
  for (int s = 0; s < plant.num_segments(); ++s) two_way += plant.segment_is_two_way(s);
  fmt::print(stderr, "plant generate: {}: {} nodes ({} stations), {} road segments ({} two-way)\n", plant.name(),
             plant.num_nodes(), plant.stations().size(), plant.num_segments(), two_way);
}

void add_plant_generate_command(CLI::App& app) {
  auto flags = std::make_shared<GenerateFlags>();
  GenerateOptions& o = flags->options;
  const std::vector<std::string> families = plant_families();
  CLI::App* cmd = app.get_subcommand("plant")->add_subcommand(
      "generate", "write a seeded plant of a layout family: " + fmt::format("{}", fmt::join(families, ", ")));
  cmd->add_option("--family", o.family, "layout family (plant/generate.hpp describes each)")->required();
  cmd->add_option("--seed", o.seed, "seed")->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--width", o.width,
                  "grid/sorting/random: intersections across; aisles: aisles; fishbone: spurs per side; kiva: shelf blocks "
                  "across (0: default)");
  cmd->add_option("--height", o.height,
                  "grid/sorting/random: intersections down; aisles: aisle length m; fishbone: spur length m; kiva: shelf "
                  "bands down (0: default)");
  cmd->add_option("--spacing", o.spacing, "m between intersections, aisles or spurs; kiva: shelf length (0: default)");
  cmd->add_option("--stations", o.stations, "grid, random: number of stations (0: default)");
  cmd->add_option("--cross-aisles", o.cross, "aisles: number of two-way cross aisles")->capture_default_str();
  cmd->add_option("--ring", flags->ring, "aisles: one-way or two-way perimeter ring")->capture_default_str();
  cmd->add_option("--aisles", flags->aisles, "kiva: one-way or two-way aisles")->capture_default_str();
  cmd->add_option("--one-way-share", o.one_way_share, "random: share of one-way roads")->capture_default_str();
  cmd->add_option("--out", flags->out, "output file; default: standard output");
  cmd->callback([flags] { run_generate(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(61, add_plant_generate_command);

}  // namespace agvroute::cli
