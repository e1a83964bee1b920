#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "render/render.hpp"
#include "util/files.hpp"

namespace agvroute::cli {

namespace {

struct RenderFlags {
  std::string plant_file, sim_dir, out_file;
  bool labels = false;
};

void add_render_command(CLI::App& app) {
  CLI::App* render = app.add_subcommand("render", "draw a plant (SVG) or a replay of a simulation (HTML)");
  render->require_subcommand(1);
  auto flags = std::make_shared<RenderFlags>();

  CLI::App* plant_cmd = render->add_subcommand("plant", "draw the plant as SVG, in the style of the paper's figures");
  plant_cmd->add_option("--plant", flags->plant_file, "plant file (JSON); default: the built-in factory floor")
      ->check(CLI::ExistingFile);
  plant_cmd->add_flag("--labels", flags->labels, "write node ids beside the nodes");
  plant_cmd->add_option("--out", flags->out_file, "output SVG file")->required()->check(output_file());
  plant_cmd->callback([flags] {
    const Plant plant = flags->plant_file.empty() ? Plant::default_plant() : Plant::load(flags->plant_file);
    SvgOptions options;
    options.labels = flags->labels;
    write_text_file_atomically(flags->out_file, plant_svg(plant, options));
    fmt::print("plant drawing written to {}\n", flags->out_file);
  });

  CLI::App* replay_cmd = render->add_subcommand(
      "replay", "write one self-contained HTML page that replays a simulation directory");
  replay_cmd->add_option("simdir", flags->sim_dir, "directory written by `agvroute simulate --out`")->required();
  replay_cmd->add_option("--out", flags->out_file, "output HTML file")->required()->check(output_file());
  replay_cmd->callback([flags] {
    const Replay replay = load_replay(flags->sim_dir);
    write_text_file_atomically(flags->out_file, replay_html(replay));
    fmt::print("replay of {} AGVs over {} steps written to {}\n", replay.agvs(), replay.steps(), flags->out_file);
  });
}

}  // namespace

AGVROUTE_COMMAND(70, add_render_command);

}  // namespace agvroute::cli
