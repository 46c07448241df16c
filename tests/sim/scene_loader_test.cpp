// Loading scenes: the test room's content, and one clear error for each kind of bad input.
#include <gtest/gtest.h>

#include "hernav/core/error.hpp"
#include "hernav/sim/scene.hpp"
#include "hernav/sim/scene_world.hpp"
#include "sim_test_support.hpp"

namespace hernav {
namespace {

std::string load_error(const std::filesystem::path& scene_yaml, const sim::SimConfig& config = {}) {
  try {
    sim::load_scene_world(scene_yaml, config);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kCube =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 2 3 4\nf 5 6 7 8\nf 1 2 6 5\nf 4 3 7 8\nf 1 4 8 5\nf 2 3 7 6\n";

TEST(SceneLoader, TestRoomHasItsMeshesMaterialsAndTexture) {
  const sim::Scene scene = sim::load_scene(test::small_room());
  EXPECT_EQ(scene.name, "small_room");
  EXPECT_EQ(scene.parts.size(), 6u);  // floor, four walls, crate
  EXPECT_EQ(scene.triangle_count(), 2u + 5 * 12u);
  ASSERT_EQ(scene.textures.size(), 1u);
  EXPECT_EQ(scene.textures[0].cols, 32);
  EXPECT_DOUBLE_EQ(scene.bounds[2], 1.2);
}

TEST(SceneLoader, MissingMeshNamesTheObject) {
  test::ScratchDir dir("missing_mesh");
  const auto scene = dir.write("scene.yaml", "start: [0, 0]\nobjects:\n  - mesh: nowhere.obj\n");
  const std::string e = load_error(scene);
  EXPECT_NE(e.find("objects[0].mesh: file not found"), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere.obj"), std::string::npos) << e;
}

// Found by fuzzing (tests/fuzz): a mesh name longer than the file system allows escaped as
// std::filesystem's "File name too long" (an internal error, not one clear line).
TEST(SceneLoader, AMeshNameTooLongIsOneClearError) {
  test::ScratchDir dir("long_mesh_name");
  const auto scene = dir.write("scene.yaml", "start: [0, 0]\nobjects:\n  - mesh: " + std::string(400, 'm') + ".obj\n");
  const std::string e = load_error(scene);
  EXPECT_NE(e.find("objects[0].mesh: file not found"), std::string::npos) << e;
  EXPECT_NE(e.find("File name too long"), std::string::npos) << e;
}

TEST(SceneLoader, MissingTextureNamesTheFile) {
  test::ScratchDir dir("missing_texture");
  dir.write("cube.obj", std::string("mtllib cube.mtl\nusemtl m\n") + kCube);
  dir.write("cube.mtl", "newmtl m\nKd 1 1 1\nmap_Kd gone.png\n");
  const auto scene = dir.write("scene.yaml", "start: [0, 0]\nobjects:\n  - mesh: cube.obj\n");
  const std::string e = load_error(scene);
  EXPECT_NE(e.find("texture not found"), std::string::npos) << e;
  EXPECT_NE(e.find("gone.png"), std::string::npos) << e;
}

TEST(SceneLoader, UnsupportedFormatSaysAssimpCannotLoadIt) {
  test::ScratchDir dir("bad_format");
  dir.write("thing.xyz123", "this is not a mesh\n");
  const auto scene = dir.write("scene.yaml", "start: [0, 0]\nobjects:\n  - mesh: thing.xyz123\n");
  const std::string e = load_error(scene);
  EXPECT_NE(e.find("thing.xyz123: assimp cannot load this mesh"), std::string::npos) << e;
}

TEST(SceneLoader, MeshWithoutTrianglesIsRejected) {
  test::ScratchDir dir("no_triangles");
  dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1\np 2\np 3\n");
  const auto scene = dir.write("scene.yaml", "start: [0, 0]\nobjects:\n  - mesh: points.obj\n");
  const std::string e = load_error(scene);
  EXPECT_TRUE(e.find("has no triangles") != std::string::npos || e.find("assimp cannot load") != std::string::npos) << e;
  EXPECT_NE(e.find("points.obj"), std::string::npos) << e;
}

TEST(SceneLoader, BadKeyInSceneFileNamesLineAndKey) {
  test::ScratchDir dir("bad_key");
  dir.write("cube.obj", kCube);
  const auto scene = dir.write("scene.yaml", "start: [0, 0]\nobjects:\n  - mesh: cube.obj\n    colour: [1, 0, 0]\n");
  const std::string e = load_error(scene);
  EXPECT_NE(e.find("scene.yaml:4: objects[0].colour: unknown key (did you mean 'color'?)"), std::string::npos) << e;
}

TEST(SceneLoader, StartInsideAnObstacleIsRejected) {
  test::ScratchDir dir("start_inside");
  dir.write("cube.obj", kCube);
  // The agent's cylinder (radius 0.15) at x = 0.05 cuts through the cube's face at x = 0.
  const auto scene = dir.write("scene.yaml", "start: [0.05, 0.5]\nbounds: [-2, -2, 2, 2]\nobjects:\n  - mesh: cube.obj\n");
  const std::string e = load_error(scene);
  EXPECT_NE(e.find("is inside an obstacle"), std::string::npos) << e;
}

TEST(SceneLoader, StartWithoutReachableNeighbourIsRejected) {
  test::ScratchDir dir("boxed_in");
  dir.write("cube.obj", kCube);
  // Bounds no larger than one cell: the start is free but has nowhere to go.
  const auto scene = dir.write("scene.yaml", "start: [3, 3]\nbounds: [2.95, 2.95, 3.05, 3.05]\nobjects:\n  - mesh: cube.obj\n");
  const std::string e = load_error(scene);
  EXPECT_NE(e.find("has no reachable neighbour"), std::string::npos) << e;
}

TEST(SceneLoader, StartOutsideBoundsIsRejected) {
  test::ScratchDir dir("outside");
  dir.write("cube.obj", kCube);
  const auto scene = dir.write("scene.yaml", "start: [9, 9]\nbounds: [-2, -2, 2, 2]\nobjects:\n  - mesh: cube.obj\n");
  EXPECT_NE(load_error(scene).find("lies outside the bounds"), std::string::npos);
}

}  // namespace
}  // namespace hernav
