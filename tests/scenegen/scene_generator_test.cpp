#include "hernav/scenegen/scene_generator.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "hernav/core/config_schema.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"

namespace hernav::scenegen {
namespace {

namespace fs = std::filesystem;
using namespace hernav::sim;  // the generated rooms are read back with the simulator's loaders

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hernav_gen_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::map<std::string, std::string> read_tree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).string()] = read_file(entry.path());
  return files;
}

GeneratorOptions options(const std::string& category, int count, std::uint64_t seed, const fs::path& out) {
  GeneratorOptions o;
  o.category = category;
  o.count = count;
  o.seed = seed;
  o.out = out;
  return o;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

SceneFile read_scene(const fs::path& path) {
  SceneFile scene;
  config::Document::load(path, {}).read_into(scene);
  return scene;
}

struct Aabb {
  double x0 = 1e9, y0 = 1e9, z0 = 1e9, x1 = -1e9, y1 = -1e9, z1 = -1e9;
};

// Imports the mesh (it must have triangles and name only textures that exist) and returns its
// bounds in the room, after the object's rotation about y and translation.
Aabb import_mesh(const SceneObjectFile& object) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(object.mesh.value, aiProcess_Triangulate | aiProcess_PreTransformVertices);
  Aabb box;
  EXPECT_NE(scene, nullptr) << object.mesh.value << ": " << importer.GetErrorString();
  if (!scene) return box;
  EXPECT_GT(scene->mNumMeshes, 0u) << object.mesh.value;
  const double angle = object.rotation_deg[1] * M_PI / 180.0, c = std::cos(angle), s = std::sin(angle);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    EXPECT_GT(mesh->mNumFaces, 0u) << object.mesh.value;
    EXPECT_TRUE(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) << object.mesh.value;
    EXPECT_TRUE(mesh->HasTextureCoords(0)) << object.mesh.value;
    aiString texture;
    if (scene->mMaterials[mesh->mMaterialIndex]->GetTexture(aiTextureType_DIFFUSE, 0, &texture) == AI_SUCCESS) {
      const fs::path image = fs::path(object.mesh.value).parent_path() / texture.C_Str();
      EXPECT_TRUE(fs::is_regular_file(image)) << object.mesh.value << " names a missing texture " << image;
    }
    // Triangles run counter-clockwise seen from outside: their winding agrees with the normals
    // (a renderer may cull back faces).
    // The exporter writes normals for every mesh (scenegen/mesh_export.cpp); without them nothing
    // below would be checked.
    EXPECT_TRUE(mesh->HasNormals()) << object.mesh.value << ": no normals";
    int against = 0, checked = 0;
    for (unsigned f = 0; f < mesh->mNumFaces && mesh->HasNormals(); ++f) {
      const unsigned* i = mesh->mFaces[f].mIndices;
      const aiVector3D cross = (mesh->mVertices[i[1]] - mesh->mVertices[i[0]]) ^ (mesh->mVertices[i[2]] - mesh->mVertices[i[0]]);
      if (cross.Length() < 1e-8f) continue;  // a degenerate triangle has no winding
      const aiVector3D n = mesh->mNormals[i[0]] + mesh->mNormals[i[1]] + mesh->mNormals[i[2]];
      against += (cross * n) <= 0.0f;
      ++checked;
    }
    EXPECT_GT(checked, 0) << object.mesh.value << ": no triangle's winding was checked";
    EXPECT_EQ(against, 0) << object.mesh.value << ": triangles wound against their normals";
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const double x = c * p.x + s * p.z + object.position[0], z = -s * p.x + c * p.z + object.position[2];
      const double y = p.y + object.position[1];
      box.x0 = std::min(box.x0, x), box.y0 = std::min(box.y0, y), box.z0 = std::min(box.z0, z);
      box.x1 = std::max(box.x1, x), box.y1 = std::max(box.y1, y), box.z1 = std::max(box.z1, z);
    }
  }
  return box;
}

bool is_wall(const std::string& kind) { return kind.size() == 6 && kind.rfind("wall_", 0) == 0 && std::isdigit(kind[5]); }

std::string kind_of(const SceneObjectFile& object) {
  std::string stem = fs::path(object.mesh.value).stem().string();
  const auto underscore = stem.find_last_of('_');
  if (underscore != std::string::npos && std::isdigit(static_cast<unsigned char>(stem[underscore + 1])) && !is_wall(stem))
    stem.resize(underscore);
  return stem;
}

// What every scene must satisfy: it reads back, its meshes import, furniture stays inside the
// room, there is variety, and the start is on free floor.
void check_scene(const fs::path& path, const std::string& category) {
  SCOPED_TRACE(path.string());
  const SceneFile scene = read_scene(path);
  EXPECT_EQ(std::string(config::name_of(scene.category)), category);
  ASSERT_EQ(scene.bounds.size(), 4u);
  ASSERT_EQ(scene.start.size(), 2u);
  const double x0 = scene.bounds[0], z0 = scene.bounds[1], x1 = scene.bounds[2], z1 = scene.bounds[3];
  const double sx = scene.start[0], sz = scene.start[1];
  EXPECT_TRUE(sx > x0 && sx < x1 && sz > z0 && sz < z1) << "start outside bounds";
  EXPECT_GE(scene.objects.size(), 8u);
  std::set<std::string> kinds;
  bool floor = false, ceiling = false;
  int walls = 0;
  double clearance = std::min({sx - x0, x1 - sx, sz - z0, z1 - sz});
  for (const auto& object : scene.objects) {
    const Aabb b = import_mesh(object);
    const std::string kind = kind_of(object);
    if (kind == "floor" || kind == "ceiling" || is_wall(kind)) {
      floor = floor || kind == "floor";
      ceiling = ceiling || kind == "ceiling";
      walls += is_wall(kind);
      EXPECT_EQ(object.collide, is_wall(kind)) << kind;
      continue;
    }
    kinds.insert(kind);
    EXPECT_GE(b.x0, x0 - 1e-3) << kind;
    EXPECT_LE(b.x1, x1 + 1e-3) << kind;
    EXPECT_GE(b.z0, z0 - 1e-3) << kind;
    EXPECT_LE(b.z1, z1 + 1e-3) << kind;
    EXPECT_GE(b.y0, -1e-3) << kind;
    if (kind == "rug" || kind == "bath_mat" || kind == "painting" || kind == "window" || kind == "door") {
      EXPECT_FALSE(object.collide) << kind;
    }
    if (object.collide && b.y0 < 1.0) {
      const double dx = std::max({b.x0 - sx, 0.0, sx - b.x1}), dz = std::max({b.z0 - sz, 0.0, sz - b.z1});
      clearance = std::min(clearance, std::hypot(dx, dz));
    }
  }
  EXPECT_TRUE(floor && ceiling);
  EXPECT_EQ(walls, 4);
  EXPECT_GE(kinds.size(), 8u);
  EXPECT_TRUE(kinds.count("door")) << "every room has a door";
  EXPECT_GE(clearance, 0.4 - 1e-6) << "start too close to an obstacle";
}

TEST(SceneGenerator, SameSeedWritesIdenticalFilesAnotherSeedDiffers) {
  const fs::path a = fresh_dir("a"), b = fresh_dir("b"), c = fresh_dir("c");
  generate_scenes(options("living_room", 1, 5, a));
  generate_scenes(options("living_room", 1, 5, b));
  generate_scenes(options("living_room", 1, 6, c));
  const auto fa = read_tree(a), fb = read_tree(b), fc = read_tree(c);
  EXPECT_GT(fa.size(), 20u);
  EXPECT_TRUE(fa == fb) << "the same seed wrote different files";
  EXPECT_NE(fa.at("living_room_01/scene.yaml"), fc.at("living_room_01/scene.yaml"));
  EXPECT_NE(fa.at("living_room_01/textures/floor.png"), fc.at("living_room_01/textures/floor.png"));
  for (const auto& dir : {a, b, c}) fs::remove_all(dir);
}

TEST(SceneGenerator, RoomOfASeedDoesNotDependOnTheCount) {
  const fs::path a = fresh_dir("one"), b = fresh_dir("two");
  generate_scenes(options("bathroom", 1, 9, a));
  generate_scenes(options("bathroom", 2, 9, b));
  const auto one = read_tree(a / "bathroom_01"), first = read_tree(b / "bathroom_01"), second = read_tree(b / "bathroom_02");
  EXPECT_TRUE(one == first);
  EXPECT_NE(first.at("scene.yaml"), second.at("scene.yaml"));
  EXPECT_NE(first.at("textures/wall_0.png"), second.at("textures/wall_0.png"));
  // Rooms are made two at a time on threads of their own: each folder holds its own room's files.
  const fs::path c = fresh_dir("three");
  generate_scenes(options("bathroom", 3, 9, c));
  for (int i = 1; i <= 3; ++i) {
    const std::string name = "bathroom_0" + std::to_string(i);
    const auto on_disk = read_tree(c / name);
    const GeneratedRoom made = generate_room("bathroom", 9, i, 0, 0, name);
    ASSERT_EQ(on_disk.size(), made.files.size()) << name;
    for (const auto& [path, bytes] : made.files) EXPECT_EQ(on_disk.at(path), bytes) << name << "/" << path;
  }
  fs::remove_all(a), fs::remove_all(b), fs::remove_all(c);
}

TEST(SceneGenerator, EveryCategoryReadsBackAndImports) {
  const fs::path dir = fresh_dir("all");
  const auto paths = generate_scenes(options("all", 1, 3, dir));
  ASSERT_EQ(paths.size(), 4u);
  const auto& categories = generator_categories();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    EXPECT_EQ(paths[i], dir / (categories[i] + "_01") / "scene.yaml");
    check_scene(paths[i], categories[i]);
  }
  fs::remove_all(dir);
}

TEST(SceneGenerator, ForcedSizeAndFlatOutput) {
  const fs::path dir = fresh_dir("flat");
  GeneratorOptions o = options("kitchen", 1, 2, dir);
  o.width = 5.0, o.depth = 4.6, o.flat = true;
  const auto paths = generate_scenes(o);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0], dir / "scene.yaml");
  const SceneFile scene = read_scene(paths[0]);
  EXPECT_EQ(scene.bounds, (std::vector<double>{-2.5, -2.3, 2.5, 2.3}));
  // --force replaces the room, and leaves what is not the room's alone.
  write_file_atomic(dir / "notes.txt", "mine");
  EXPECT_NE(error_of([&] { generate_scenes(o); }).find("not empty"), std::string::npos);
  o.force = true;
  o.seed = 4;
  generate_scenes(o);
  EXPECT_EQ(read_file(dir / "notes.txt"), "mine");
  check_scene(dir / "scene.yaml", "kitchen");
  fs::remove_all(dir);
}

TEST(SceneGenerator, BundledScenesReadBackAndImport) {
  for (const auto& category : generator_categories())
    check_scene(fs::path(HERNAV_SOURCE_DIR) / "scenes" / category / "scene.yaml", category);
}

TEST(SceneGenerator, BadOptionsAreClearErrors) {
  const fs::path dir = fresh_dir("bad");
  auto message = [&](GeneratorOptions o) { return error_of([&] { generate_scenes(o); }); };
  EXPECT_NE(message(options("garage", 1, 1, dir)).find("unknown room category 'garage'"), std::string::npos);
  EXPECT_NE(message(options("kitchen", 0, 1, dir)).find("count must be at least 1, got 0"), std::string::npos);
  EXPECT_NE(message(options("kitchen", -3, 1, dir)).find("count must be at least 1"), std::string::npos);
  GeneratorOptions sized = options("kitchen", 1, 1, dir);
  sized.width = 1.0, sized.depth = 5.0;
  EXPECT_NE(message(sized).find("room size must be"), std::string::npos);
  GeneratorOptions flat = options("all", 1, 1, dir);
  flat.flat = true;
  EXPECT_NE(message(flat).find("flat output holds one room"), std::string::npos);
  EXPECT_NE(message(options("kitchen", 1, 1, "")).find("no output folder"), std::string::npos);
  // A folder that cannot be made: its parent is a file.
  make_directories(dir);
  write_file_atomic(dir / "file", "x");
  EXPECT_NE(message(options("kitchen", 1, 1, dir / "file" / "rooms")).find("cannot create folder"), std::string::npos);
  EXPECT_NE(message(options("kitchen", 1, 1, dir / "file")).find("is not a folder"), std::string::npos);
  EXPECT_NE(message(options("kitchen", 1, 1, dir)).find("not empty"), std::string::npos);
  EXPECT_EQ(read_tree(dir).size(), 1u) << "a failed run wrote files";
  fs::remove_all(dir);
}

// Runs the hernav binary; returns its exit code and what it printed.
int run_hernav(const std::string& args, std::string& output) {
  FILE* pipe = ::popen((std::string(HERNAV_BINARY) + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buffer[512];
  output.clear();
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SceneGenerator, CommandPrintsPathsAndOneLineErrors) {
  const fs::path dir = fresh_dir("cmd");
  std::string out;
  EXPECT_EQ(run_hernav("-q gen-scenes --category bathroom --count 1 --seed 2 --out " + dir.string(), out), 0) << out;
  EXPECT_EQ(out, (dir / "bathroom_01" / "scene.yaml").string() + "\n");
  const std::pair<std::string, std::string> bad[] = {
      {"--category garage --out " + dir.string(), "unknown room category"},
      {"--category kitchen --count 0 --out " + dir.string(), "count must be at least 1"},
      {"--category kitchen --out " + dir.string(), "not empty"},
      {"--category kitchen --size 5x4 --out " + dir.string() + "/x", "--size expects W,D"},
  };
  for (const auto& [args, expected] : bad) {
    EXPECT_EQ(run_hernav("gen-scenes " + args, out), 1) << args;
    EXPECT_NE(out.find(expected), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  }
  EXPECT_EQ(run_hernav("gen-scenes --help", out), 0);
  EXPECT_NE(out.find("--category"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hernav::scenegen
