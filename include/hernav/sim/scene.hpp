// A room in memory: triangle meshes with materials and flags, read from scene.yaml through
// assimp, in world coordinates (metres, y up).
#pragma once
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace hernav::sim {

struct Material {
  Eigen::Vector3f color{0.8f, 0.8f, 0.8f};  // diffuse colour, multiplied with the texture
  int texture = -1;                          // index into Scene::textures, -1 for none
};

// One mesh of one object, already transformed into the world.
struct MeshPart {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector2f> uvs;  // empty when the mesh has no texture coordinates
  std::vector<std::uint32_t> indices;  // three per triangle
  int material = 0;
  bool render = true;
  bool collide = true;
  std::size_t triangle_count() const { return indices.size() / 3; }
};

struct Scene {
  std::string name;
  std::string category;
  std::filesystem::path file;
  float floor_height = 0.0f;
  Eigen::Vector2d start{0.0, 0.0};          // (x, z); doubles, so grid positions are exact
  Eigen::Vector4d bounds{0, 0, 0, 0};       // min_x, min_z, max_x, max_z
  Eigen::Vector3f light_direction{0.3f, -1.0f, 0.2f};
  float ambient = 0.35f;
  bool cull_back_faces = false;
  std::vector<Material> materials;
  std::vector<cv::Mat> textures;  // RGB8
  std::vector<MeshPart> parts;

  std::size_t triangle_count() const;
  std::size_t rendered_triangle_count() const;
};

// Loads scene.yaml and every mesh and texture it names. Any problem (missing file, a format
// assimp cannot read, a mesh without triangles, a bad key) is an Error naming the file.
Scene load_scene(const std::filesystem::path& scene_yaml);

}  // namespace hernav::sim
