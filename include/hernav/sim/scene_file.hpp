// scene.yaml: what a room is made of. Users drop in their own meshes this way, and the
// procedural generator writes the same format.
//
//   name: kitchen_01
//   category: kitchen                  # kitchen | living_room | bedroom | bathroom | other
//   floor_height: 0.0                  # y of the floor, metres
//   start: [0.0, 0.0]                  # agent start (x, z); the grid is laid out from here
//   bounds: [-2.5, -2.5, 2.5, 2.5]     # navigable area: min_x, min_z, max_x, max_z
//   cull_back_faces: false             # true only for closed, outward-wound meshes (faster)
//   light: {direction: [0.3, -1.0, 0.2], ambient: 0.35}
//   objects:
//     - mesh: meshes/table.obj         # anything assimp reads; relative to this file
//       units: file                    # file: the file's own unit (FBX's); or m, cm, mm, in, ft
//       align: origin                  # origin, or floor_centre / centre of its bounding box
//       position: [1.0, 0.0, -0.5]     # where that point goes
//       rotation_deg: [0, 90, 0]       # Euler angles about x, y, z, applied in that order
//       scale: [1, 1, 1]               # on top of the units
//       render: true                   # drawn by the camera
//       collide: true                  # an obstacle for the agent
//       color: []                      # optional [r, g, b] in 0..1 replacing the mesh's colour
//       texture: ""                    # optional image replacing the mesh's diffuse texture
//
// Coordinates: y up, metres; the world is right-handed (a heading of 0 looks along +z).
#pragma once
#include <string>
#include <vector>

#include "hernav/core/config_schema.hpp"

namespace hernav::sim {

enum class RoomCategory { kitchen, living_room, bedroom, bathroom, other };
constexpr auto enum_names(RoomCategory) {
  return config::names<RoomCategory>({{RoomCategory::kitchen, "kitchen"},
                                      {RoomCategory::living_room, "living_room"},
                                      {RoomCategory::bedroom, "bedroom"},
                                      {RoomCategory::bathroom, "bathroom"},
                                      {RoomCategory::other, "other"}});
}

// The length unit of a mesh file's coordinates. `file` takes the file's own word for it
// (assimp's global scale: an FBX file's UnitScaleFactor; glTF is metres by its specification;
// OBJ, PLY and STL say nothing and are read as metres).
enum class MeshUnits { file, m, cm, mm, in, ft };
constexpr auto enum_names(MeshUnits) {
  return config::names<MeshUnits>({{MeshUnits::file, "file"},
                                   {MeshUnits::m, "m"},
                                   {MeshUnits::cm, "cm"},
                                   {MeshUnits::mm, "mm"},
                                   {MeshUnits::in, "in"},
                                   {MeshUnits::ft, "ft"}});
}

// Which point of a model `position` places: its file's origin (models often sit far from it),
// or a point of its bounding box after rotation and scale.
enum class MeshAlign { origin, floor_centre, centre };
constexpr auto enum_names(MeshAlign) {
  return config::names<MeshAlign>(
      {{MeshAlign::origin, "origin"}, {MeshAlign::floor_centre, "floor_centre"}, {MeshAlign::centre, "centre"}});
}

struct SceneObjectFile {
  config::Path mesh;
  MeshUnits units = MeshUnits::file;
  MeshAlign align = MeshAlign::origin;
  std::vector<double> position{0.0, 0.0, 0.0};
  std::vector<double> rotation_deg{0.0, 0.0, 0.0};
  std::vector<double> scale{1.0, 1.0, 1.0};
  bool render = true;
  bool collide = true;
  std::vector<double> color;
  config::Path texture;

  template <class V>
  void visit(V& v) {
    v.field("mesh", mesh, "mesh file (glTF/GLB, OBJ, PLY, FBX, ... anything assimp reads)");
    v.field("units", units, "the mesh's length unit: file (the file's own: FBX's unit scale; others metres), m, cm, mm, in, ft");
    v.field("align", align,
            "the point `position` places: origin (the file's), floor_centre (the bounding box's bottom centre) or centre");
    v.field("position", position, "where the aligned point goes [x, y, z], metres", config::Size{3});
    v.field("rotation_deg", rotation_deg, "Euler angles [x, y, z] in degrees, applied x then y then z",
            config::Size{3});
    v.field("scale", scale, "scale [x, y, z]", config::Size{3}, config::Range{1e-6, 1e6});
    v.field("render", render, "drawn by the camera");
    v.field("collide", collide, "an obstacle for the agent");
    v.field("color", color, "optional [r, g, b] in 0..1 replacing the mesh's diffuse colour",
            config::Range{0.0, 1.0});
    v.field("texture", texture, "optional image replacing the mesh's diffuse texture");
  }
};

struct LightFile {
  std::vector<double> direction{0.3, -1.0, 0.2};
  double ambient = 0.35;

  template <class V>
  void visit(V& v) {
    v.field("direction", direction, "direction the light travels [x, y, z]", config::Size{3});
    v.field("ambient", ambient, "ambient share of the light", config::Range{0.0, 1.0});
  }
};

struct SceneFile {
  std::string name = "scene";
  RoomCategory category = RoomCategory::other;
  double floor_height = 0.0;
  std::vector<double> start{0.0, 0.0};
  std::vector<double> bounds;  // empty: the bounding box of the colliding geometry
  bool cull_back_faces = false;  // true only when every mesh is closed and wound outwards
  LightFile light;
  std::vector<SceneObjectFile> objects;

  template <class V>
  void visit(V& v) {
    v.field("name", name, "scene name");
    v.field("category", category, "room category");
    v.field("floor_height", floor_height, "height of the floor (y) in metres");
    v.field("start", start, "agent start position [x, z]; the grid is laid out from it", config::Size{2});
    v.field("bounds", bounds, "navigable area [min_x, min_z, max_x, max_z]");
    v.field("cull_back_faces", cull_back_faces,
            "skip triangles seen from behind (faster; only for closed meshes wound outwards, as the generator writes)");
    v.section("light", light);
    v.list("objects", objects, "meshes that make up the room");
  }
};

}  // namespace hernav::sim
