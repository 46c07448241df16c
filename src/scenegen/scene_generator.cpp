#include "hernav/scenegen/scene_generator.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "hernav/core/config_schema.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/prefetch.hpp"
#include "hernav/core/rng.hpp"
#include "mesh_export.hpp"
#include "procedural_textures.hpp"
#include "room_layout.hpp"
#include "room_recipes.hpp"
#include "room_style.hpp"

namespace hernav::scenegen {
namespace {

constexpr double kAgentRadius = 0.15;  // the sim's default agent_radius
constexpr double kGrid = 0.18;         // ... and grid_size
constexpr double kPassage = 0.5;       // narrowest gap the layout leaves between obstacles
constexpr double kStartClearance = 0.4;
constexpr int kMinKinds = 8;
constexpr int kAttempts = 16;

// Each room has its own stream, so room 3 is the same whether 3 or 30 rooms are asked for.
std::uint64_t room_seed(std::uint64_t seed, const std::string& category, int index) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the category name
  for (const unsigned char c : category) h = (h ^ c) * 1099511628211ull;
  return splitmix64(splitmix64(seed) ^ h ^ splitmix64(static_cast<std::uint64_t>(index)));
}

struct SizeRange {
  double lo, hi;
};
SizeRange size_range(const std::string& category) {
  if (category == "bathroom") return {3.0, 4.5};
  return {4.5, 7.0};
}

std::string room_name(const std::string& category, int index, int count) {
  const int digits = std::max(2, static_cast<int>(std::to_string(count).size()));
  std::string number = std::to_string(index);
  number.insert(0, static_cast<std::size_t>(std::max(0, digits - static_cast<int>(number.size()))), '0');
  return category + "_" + number;
}

sim::SceneObjectFile object_file(const std::string& mesh, const Placement& p) {
  sim::SceneObjectFile o;
  o.mesh = config::Path{mesh};
  o.position = {p.x, p.y, p.z};
  o.rotation_deg = {0.0, 90.0 * p.quarter_turns, 0.0};
  o.collide = p.collide;
  return o;
}

}  // namespace

const std::vector<std::string>& generator_categories() {
  static const std::vector<std::string> categories{"kitchen", "living_room", "bedroom", "bathroom"};
  return categories;
}

GeneratedRoom generate_room(const std::string& category, std::uint64_t seed, int index, double width, double depth,
                            const std::string& name) {
  Rng rng(room_seed(seed, category, index));
  const SizeRange range = size_range(category);
  GeneratedRoom room;
  room.width = width > 0 ? width : std::round(rng.uniform(range.lo, range.hi) * 10) / 10;
  room.depth = depth > 0 ? depth : std::round(rng.uniform(range.lo, range.hi) * 10) / 10;
  room.height = draw(rng, 2.5, 2.8);
  Rng style_rng(rng.split());
  const RoomStyle style = make_style(category, style_rng);

  // Furnish until the room has enough variety and a start with room around it.
  std::unique_ptr<RoomLayout> layout;
  double sx = 0, sz = 0;
  for (int attempt = 0;; ++attempt) {
    if (attempt == kAttempts)
      fail("cannot furnish a ", category, " of ", room.width, " x ", room.depth, " m with ", kMinKinds,
           " kinds of objects and a free start; try a larger size");
    Rng furnish_rng(rng.split());
    layout = std::make_unique<RoomLayout>(room.width, room.depth, room.height, kAgentRadius, kPassage);
    furnish(category, furnish_rng, *layout, style, room.height);
    std::set<std::string> kinds;
    for (const auto& p : layout->placements()) kinds.insert(p.model->kind());
    room.kinds = static_cast<int>(kinds.size());
    double clearance = 0;
    if (room.kinds < kMinKinds || !layout->choose_start(sx, sz, clearance) || clearance < kStartClearance) continue;
    break;
  }
  room.reachable_estimate = layout->estimate_reachable(kGrid, sx, sz);

  // The shell, in world coordinates, then the furniture.
  std::vector<Placement> all;
  auto shell = [&](Model m, bool collide) {
    Placement p;
    p.model = std::make_shared<const Model>(std::move(m));
    p.collide = collide;
    all.push_back(std::move(p));
  };
  shell(floor_slab(room.width, room.depth, style.floor), false);
  shell(ceiling_slab(room.width, room.depth, room.height, style.ceiling), false);
  for (int w = 0; w < 4; ++w) shell(wall_slab(w, room.width, room.depth, room.height, style.walls[w], style.skirting), true);
  all.insert(all.end(), layout->placements().begin(), layout->placements().end());

  // One mesh file per distinct model (chairs of a set share theirs), named by kind.
  std::map<std::string, int> models_of_kind;
  std::map<const Model*, std::string> stem_of;
  for (const auto& p : all)
    if (!stem_of.count(p.model.get())) stem_of[p.model.get()] = "", ++models_of_kind[p.model->kind()];
  std::map<std::string, int> numbered;
  std::set<std::string> textures;
  sim::SceneFile& scene = room.scene;
  for (const auto& p : all) {
    std::string& stem = stem_of[p.model.get()];
    if (stem.empty()) {
      const std::string& kind = p.model->kind();
      stem = models_of_kind[kind] > 1 ? kind + "_" + std::to_string(++numbered[kind]) : kind;
      for (auto& file : export_obj(*p.model, stem, "../textures/"))
        room.files.emplace_back("meshes/" + file.name, std::move(file.bytes));
      for (const auto& b : p.model->batches())
        if (!b.material.texture.empty()) textures.insert(b.material.texture);
    }
    room.triangles += p.model->triangle_count();
    scene.objects.push_back(object_file("meshes/" + stem + ".obj", p));
  }
  for (const auto& t : textures) room.files.emplace_back("textures/" + t + ".png", encode_png(style.textures.at(t)));

  scene.name = name.empty() ? room_name(category, index, 1) : name;
  scene.category = config::from_name<sim::RoomCategory>(category).value();  // furnish() took only known ones
  scene.cull_back_faces = true;  // every part is a closed box or cylinder wound outwards
  scene.floor_height = 0.0;
  scene.start = {sx, sz};
  scene.bounds = {-room.width / 2, -room.depth / 2, room.width / 2, room.depth / 2};
  {
    Rng light_rng(rng.split());
    const double lx = std::round(light_rng.uniform(-0.5, 0.5) * 100) / 100;
    const double lz = std::round(light_rng.uniform(-0.5, 0.5) * 100) / 100;
    scene.light.direction = {lx, -1.0, lz};
    scene.light.ambient = std::round(light_rng.uniform(0.3, 0.45) * 100) / 100;
  }
  std::string label = category;
  std::replace(label.begin(), label.end(), '_', ' ');
  const std::string header = cat("# ", scene.name, ": ", label, " of ", room.width, " x ", room.depth, " m, ceiling ",
                                 room.height, " m; written by `hernav gen-scenes` (seed ", seed, ", room ", index,
                                 ").\n# Regenerate it rather than edit it; the format is docs/scenes.md.\n");
  room.files.emplace_back("scene.yaml", header + config::to_yaml(scene));
  return room;
}

std::vector<std::filesystem::path> generate_scenes(const GeneratorOptions& o) {
  namespace fs = std::filesystem;
  const auto& known = generator_categories();
  std::vector<std::string> categories;
  if (o.category == "all")
    categories = known;
  else if (std::find(known.begin(), known.end(), o.category) != known.end())
    categories = {o.category};
  else
    fail("unknown room category '", o.category, "': expected kitchen, living_room, bedroom, bathroom or all");
  if (o.count <= 0) fail("count must be at least 1, got ", o.count);
  if (o.count > 9999) fail("count must be at most 9999, got ", o.count);
  const bool sized = o.width != 0 || o.depth != 0;
  if (sized && !(o.width >= 2.5 && o.width <= 15 && o.depth >= 2.5 && o.depth <= 15))
    fail("room size must be 2.5 to 15 m a side, got ", o.width, " x ", o.depth);
  if (o.flat && (o.count != 1 || categories.size() != 1))
    fail("flat output holds one room: use count 1 and a single category");
  if (o.out.empty()) fail("no output folder given");

  std::error_code ec;
  if (fs::exists(o.out, ec) && !fs::is_directory(o.out, ec)) fail(o.out.string(), ": exists and is not a folder");
  if (fs::is_directory(o.out, ec) && !fs::is_empty(o.out, ec) && !o.force)
    fail(o.out.string(), ": folder is not empty (pass --force to replace the rooms in it)");
  make_directories(o.out);
  if (::access(o.out.c_str(), W_OK) != 0) fail(o.out.string(), ": folder is not writable");

  // Rooms are made two at a time on threads of their own (each room's files depend on its seed
  // alone) and written in order on this one.
  struct Job {
    std::string category;
    int index;
    std::string name;
  };
  std::vector<Job> jobs;
  for (const auto& category : categories)
    for (int i = 1; i <= o.count; ++i) jobs.push_back({category, i, room_name(category, i, o.count)});
  Prefetch<GeneratedRoom> making(jobs.size(), 2, [&](std::size_t i) {
    return generate_room(jobs[i].category, o.seed, jobs[i].index, o.width, o.depth, jobs[i].name);
  });
  std::vector<fs::path> written;
  for (const Job& job : jobs) {
    GeneratedRoom room = making.next();
    const std::string& name = job.name;
    const fs::path dir = o.flat ? o.out : o.out / name;
    // Only what a room consists of is replaced; anything else in the folder stays.
    if (o.force) {
      fs::remove(dir / "scene.yaml", ec);
      fs::remove_all(dir / "meshes", ec);
      fs::remove_all(dir / "textures", ec);
    }
    make_directories(dir / "meshes");
    make_directories(dir / "textures");
    // scene.yaml last, so that it only appears once everything it names is there.
    for (const auto& [path, bytes] : room.files)
      if (path != "scene.yaml") write_file_atomic(dir / path, bytes);
    for (const auto& [path, bytes] : room.files)
      if (path == "scene.yaml") write_file_atomic(dir / path, bytes);
    sim::SceneFile check;
    config::Document::load(dir / "scene.yaml", {}).read_into(check);
    if (o.room_written)
      o.room_written();
    else
      log::info(name, ": ", room.width, " x ", room.depth, " x ", room.height, " m, ", room.scene.objects.size(),
                " objects (", room.kinds, " kinds), ", room.triangles, " triangles, about ", room.reachable_estimate,
                " reachable cells of ", kGrid, " m");
    written.push_back(dir / "scene.yaml");
  }
  return written;
}

}  // namespace hernav::scenegen
