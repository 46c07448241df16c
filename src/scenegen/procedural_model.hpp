// Furniture and room shells built from boxes and cylinders, in metres (y up). A Model keeps one
// triangle batch per material, which is what the OBJ exporter writes as one `usemtl` group.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hernav::scenegen {

using Colour = std::array<double, 3>;  // RGB in 0..1

struct Material {
  std::string name;              // unique within a room; the MTL entry's name
  Colour color{1.0, 1.0, 1.0};   // diffuse colour; white under a texture so the picture shows as drawn
  std::string texture;           // texture file stem under textures/ (empty: plain colour)
};

struct Box3 {
  double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
};

// How a face's texture coordinates run: `metres` tiles a texture every metre (GL_REPEAT), `fit`
// stretches one copy over the face (paintings, screens, window views).
enum class Uv { metres, fit };

class Model {
 public:
  struct Batch {
    Material material;
    std::vector<std::array<float, 3>> positions;
    std::vector<std::array<float, 3>> normals;
    std::vector<std::array<float, 2>> uvs;
    std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  };

  explicit Model(std::string kind) : kind_(std::move(kind)) {}
  // What the model is ("sofa", "chair"): names its mesh file and counts towards a room's variety.
  const std::string& kind() const { return kind_; }

  // An axis-aligned box.
  void box(const Material& material, const Box3& b, Uv uv = Uv::metres);
  // An upright cylinder from y0 to y1 (a cone frustum when the radii differ; r_top 0 is a cone).
  void cylinder(const Material& material, double cx, double cz, double y0, double y1, double r_bottom,
                double r_top, int segments = 12);

  const std::vector<Batch>& batches() const { return batches_; }
  // The bounding box of each box or cylinder added.
  const std::vector<Box3>& parts() const { return parts_; }
  Box3 bounds() const;
  // Bounds of the parts whose bottom is below `height`: what an agent that tall can bump into.
  // False when every part is higher.
  bool bounds_below(double height, Box3& out) const;
  std::size_t triangle_count() const;
  // Moves the model so that its footprint is centred on the origin (its floor stays at y 0), so
  // that turning it in a scene file never moves its footprint.
  void recentre_xz();

 private:
  Batch& batch(const Material& material);
  void quad(Batch& b, const std::array<std::array<double, 3>, 4>& corners, const std::array<double, 3>& normal,
            const std::array<std::array<double, 2>, 4>& uvs);

  std::string kind_;
  std::vector<Batch> batches_;
  std::vector<Box3> parts_;
};

}  // namespace hernav::scenegen
