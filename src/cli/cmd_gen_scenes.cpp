// `hernav gen-scenes --category C --count N --seed S --out DIR`: furnished rooms for training.
#include <cstdlib>
#include <iostream>

#include "hernav/cli/cli.hpp"
#include "hernav/core/error.hpp"
#include "hernav/scenegen/scene_generator.hpp"

namespace hernav::cli {
namespace {

// "6,5.5" -> 6 x 5.5 metres.
void parse_size(const std::string& text, double& width, double& depth) {
  const auto comma = text.find(',');
  char* end = nullptr;
  bool ok = comma != std::string::npos;
  if (ok) {
    const std::string w = text.substr(0, comma), d = text.substr(comma + 1);
    width = std::strtod(w.c_str(), &end);
    ok = !w.empty() && *end == '\0';
    depth = std::strtod(d.c_str(), &end);
    ok = ok && !d.empty() && *end == '\0';
  }
  if (!ok) fail("--size expects W,D in metres (e.g. 6,5.5), got '", text, "'");
}

}  // namespace

void add_gen_scenes_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "gen-scenes",
      "generate furnished rooms: OBJ meshes, PNG textures and a scene.yaml per room, the same files for the same seed");
  auto options = std::make_shared<scenegen::GeneratorOptions>();
  auto size = std::make_shared<std::string>();
  cmd->add_option("--category", options->category,
                  "kitchen, living_room, bedroom, bathroom, or all (COUNT rooms of each)")
      ->required();
  cmd->add_option("--count", options->count, "rooms per category")->capture_default_str();
  cmd->add_option("--seed", options->seed, "seed; room N of a seed is the same whatever the count")->capture_default_str();
  cmd->add_option("--out", options->out, "folder for the rooms: DIR/<category>_<NN>/scene.yaml, meshes/, textures/")
      ->required();
  cmd->add_option("--size", *size, "room size W,D in metres (default: drawn, 4.5-7 m a side, bathrooms 3-4.5 m)")
      ->type_name("W,D");
  cmd->add_flag("--force", options->force, "write into a non-empty folder, replacing the rooms' own files");
  cmd->add_flag("--flat", options->flat, "write the one room (--count 1, one category) straight into DIR");
  cmd->footer(
      "Prints the path of each scene.yaml written; a summary of each room goes to stderr.\n"
      "Examples:\n"
      "  hernav gen-scenes --category all --count 30 --seed 1 --out scenes/generated\n"
      "  hernav gen-scenes --category bathroom --seed 4 --size 3.5,3 --flat --out my_bathroom");
  cmd->callback([options, size] {
    if (!size->empty()) parse_size(*size, options->width, options->depth);
    for (const auto& path : scenegen::generate_scenes(*options)) std::cout << path.string() << "\n";
  });
}

}  // namespace hernav::cli
