// `hernav gen-scenes`: furnished rooms of the thesis's four categories, written as OBJ meshes
// (through assimp's exporter), PNG textures (OpenCV) and a scene.yaml that the simulator loads
// the same way as a user's own scene. The same options always write byte-identical files.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hernav/sim/scene_file.hpp"

namespace hernav::scenegen {

struct GeneratorOptions {
  std::string category;       // kitchen | living_room | bedroom | bathroom | all (each of the four)
  int count = 1;              // rooms per category
  std::uint64_t seed = 1;
  std::filesystem::path out;  // rooms go to out/<category>_<NN>/
  bool force = false;         // write into a non-empty folder, replacing the rooms it names
  double width = 0.0;         // room size in metres (x and z); 0: drawn from the category's range
  double depth = 0.0;
  bool flat = false;          // write the single room straight into `out` (bundled scenes)
  // Called after each room is written (collect's progress bar); when set, no line per room is logged.
  std::function<void()> room_written;
};

// The categories the generator knows, in the order `all` writes them.
const std::vector<std::string>& generator_categories();

// Writes the rooms and returns their scene.yaml paths. Bad options are an Error.
std::vector<std::filesystem::path> generate_scenes(const GeneratorOptions& options);

// One room held in memory, before it is written.
struct GeneratedRoom {
  sim::SceneFile scene;
  std::vector<std::pair<std::string, std::string>> files;  // path relative to the room folder, bytes
  double width = 0, depth = 0, height = 0;
  int kinds = 0;                // distinct kinds of furniture and fittings
  std::size_t triangles = 0;
  int reachable_estimate = 0;   // grid cells of 0.18 m an agent of radius 0.15 m reaches from start
};

// Room `index` (1-based) of `category` for `seed`, called `name` (empty: <category>_<NN>);
// width/depth 0 draw the size.
GeneratedRoom generate_room(const std::string& category, std::uint64_t seed, int index, double width, double depth,
                            const std::string& name = "");

}  // namespace hernav::scenegen
