#include "hernav/exp/training_rooms.hpp"

#include <sstream>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/progress.hpp"
#include "hernav/scenegen/scene_generator.hpp"

namespace hernav::exp {
namespace {

namespace fs = std::filesystem;

fs::path list_file(const fs::path& dir) { return dir / "rooms.txt"; }

// rooms.txt's first line: what made the rooms, so a changed seed or category list remakes them.
std::string origin_line(const GeneratedRoomsConfig& rooms) {
  std::string line = cat("seed=", rooms.seed, " categories=");
  for (std::size_t i = 0; i < rooms.categories.size(); ++i) line += (i ? "," : "") + rooms.categories[i];
  return line;
}

// rooms.txt: the origin line, then one scene.yaml per line (relative to the rooms folder), in
// training order. Empty when the file is missing.
std::vector<std::string> read_list(const fs::path& dir, std::string& origin) {
  std::vector<std::string> rooms;
  origin.clear();
  if (!is_file(list_file(dir))) return rooms;
  std::istringstream in(read_file(list_file(dir)));
  std::getline(in, origin);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rooms.push_back(line);
  return rooms;
}

}  // namespace

fs::path training_rooms_dir(const fs::path& root) { return root / "shared" / "rooms"; }
fs::path room_set_dir(const fs::path& root, const std::string& set) { return root / "shared" / ("rooms-" + set); }

void prepare_training_rooms(const GeneratedRoomsConfig& rooms, const fs::path& root, int count) {
  prepare_rooms(rooms, training_rooms_dir(root), count, "training rooms");
}

void prepare_rooms(const GeneratedRoomsConfig& rooms, const fs::path& dir, int count, const char* what) {
  if (count <= 0) return;
  std::string origin;
  if (read_list(dir, origin).size() >= static_cast<std::size_t>(count) && origin == origin_line(rooms)) return;
  // Room names carry the count's digits (kitchen_07, kitchen_007), so a larger set starts afresh.
  std::error_code ec;
  fs::remove_all(dir, ec);
  make_directories(dir);
  const int kinds = static_cast<int>(rooms.categories.size());
  const int per_category = (count + kinds - 1) / kinds;
  Progress progress(what, std::int64_t(kinds) * per_category);
  std::int64_t done = 0;
  std::vector<std::vector<fs::path>> made;
  for (const auto& category : rooms.categories) {
    scenegen::GeneratorOptions options;
    options.category = category;
    options.count = per_category;
    options.seed = static_cast<std::uint64_t>(rooms.seed);
    options.out = dir;
    options.force = true;
    options.room_written = [&] { progress.update(++done); };
    made.push_back(scenegen::generate_scenes(options));
  }
  progress.finish();
  // Room i is of category i mod kinds: the first N rooms share the categories evenly for any N.
  std::string text = origin_line(rooms) + "\n";
  for (int i = 0; i < kinds * per_category; ++i)
    text += fs::relative(made[static_cast<std::size_t>(i % kinds)][static_cast<std::size_t>(i / kinds)], dir).string() +
            "\n";
  write_file_atomic(list_file(dir), text);  // last: the list names only rooms that are there
}

std::vector<fs::path> listed_rooms(const fs::path& dir, int count) {
  std::string origin;
  const auto listed = read_list(dir, origin);
  if (listed.size() < static_cast<std::size_t>(count))
    fail(list_file(dir).string(), ": ", listed.size(), " generated rooms, ", count,
         " needed; run the experiment's shared stage again (hernav experiment FILE --shared-only)");
  std::vector<fs::path> scenes;
  for (int i = 0; i < count; ++i) scenes.push_back(dir / listed[static_cast<std::size_t>(i)]);
  return scenes;
}

std::vector<fs::path> training_rooms(const fs::path& root, int count) { return listed_rooms(training_rooms_dir(root), count); }

}  // namespace hernav::exp
