// The `sim:` section: scenes, grid, agent body, actions, camera, rendering and randomised looks.
#pragma once
#include <vector>

#include "hernav/core/config_schema.hpp"

namespace hernav::sim {

// sim.actions: core {ahead, turn left, turn right}; extended adds back, left and right.
enum class ActionSet { core, extended };
constexpr auto enum_names(ActionSet) {
  return config::names<ActionSet>({{ActionSet::core, "core"}, {ActionSet::extended, "extended"}});
}
// How many actions the set has (nav_grid.hpp's kCoreActions and kExtendedActions).
constexpr int action_count(ActionSet actions) { return actions == ActionSet::extended ? 6 : 3; }

// sim.renderer, the EGL platform: automatic (a GPU device, else Mesa surfaceless), device or surfaceless.
enum class EglPlatform { automatic, device, surfaceless };
constexpr auto enum_names(EglPlatform) {
  return config::names<EglPlatform>(
      {{EglPlatform::automatic, "auto"}, {EglPlatform::device, "device"}, {EglPlatform::surfaceless, "surfaceless"}});
}

struct CameraConfig {
  int width = 256;
  int height = 256;
  double fov_deg = 90.0;  // vertical field of view
  double height_m = 0.9;  // camera height above the floor
  double pitch_deg = 0;   // positive looks up
  bool depth = false;     // also read back a depth image

  template <class V>
  void visit(V& v) {
    v.field("width", width, "image width in pixels", config::Range{8, 4096});
    v.field("height", height, "image height in pixels", config::Range{8, 4096});
    v.field("fov_deg", fov_deg, "vertical field of view in degrees", config::Range{10, 170});
    v.field("height_m", height_m, "camera height above the floor in metres", config::Range{0.05, 3.0});
    v.field("pitch_deg", pitch_deg, "camera pitch in degrees (positive looks up)", config::Range{-60.0, 60.0});
    v.field("depth", depth, "also render a depth image");
  }
};

// sim.randomize: how far each room's look may move from its scene file's; 0 leaves it as it is.
struct RandomizeConfig {
  double colour = 0;           // each material's colour times (1 + U(-colour, colour)) per channel (textures too)
  double light_deg = 0;        // the light direction turned by up to this many degrees
  double light_intensity = 0;  // every colour times U(1 - light_intensity, 1 + light_intensity)
  double camera_height_m = 0;  // the camera height plus U(-camera_height_m, camera_height_m)
  double camera_pitch_deg = 0; // the camera pitch plus U(-camera_pitch_deg, camera_pitch_deg)
  double texture = 0;          // each texture mirrored at random, its hue turned by U(-t, t) x 180 degrees
                               // and its saturation times (1 + U(-t, t))
  int seed = 1;                // with the room's name, which look each room gets

  bool any() const {
    return colour > 0 || light_deg > 0 || light_intensity > 0 || camera_height_m > 0 || camera_pitch_deg > 0 || texture > 0;
  }

  template <class V>
  void visit(V& v) {
    v.field("colour", colour, "per-room tint of every material: colour x (1 + U(-c, c)) per channel", config::Range{0.0, 1.0});
    v.field("light_deg", light_deg, "per-room turn of the light direction, up to this many degrees", config::Range{0.0, 90.0});
    v.field("light_intensity", light_intensity, "per-room light strength x U(1 - a, 1 + a)", config::Range{0.0, 0.9});
    v.field("camera_height_m", camera_height_m, "per-room camera height jitter, +- metres", config::Range{0.0, 1.0});
    v.field("camera_pitch_deg", camera_pitch_deg, "per-room camera pitch jitter, +- degrees", config::Range{0.0, 45.0});
    v.field("texture", texture,
            "per-room change of every texture: mirrored at random, hue turned by up to t x 180 degrees, saturation x (1 +- t)",
            config::Range{0.0, 1.0});
    v.field("seed", seed, "seed of the looks (with each room's name)", config::Range{0, 1000000000});
  }
};

struct SimConfig {
  std::vector<config::Path> scenes;       // each reset draws one of these
  double grid_size = 0.18;                // metres between neighbouring cells
  double agent_radius = 0.15;             // the agent is an upright cylinder of this radius
  double agent_height = 1.0;              // ... and this height
  ActionSet actions = ActionSet::core;    // core {ahead, left, right}; extended adds back, sideways
  bool pose_cache = true;                 // render each (cell, heading) once and reuse it
  EglPlatform renderer = EglPlatform::automatic;  // auto | device | surfaceless (EGL platform)
  int render_threads = 2;                 // 2: llvmpipe draws a batch's later half on a second display
  CameraConfig camera;
  RandomizeConfig randomize;              // domain randomisation: a look of its own per room

  template <class V>
  void visit(V& v) {
    v.field("scenes", scenes, "scene.yaml files; each episode draws one");
    v.field("grid_size", grid_size, "grid cell size in metres", config::Range{0.01, 5.0});
    v.field("agent_radius", agent_radius, "agent cylinder radius in metres", config::Range{0.01, 2.0});
    v.field("agent_height", agent_height, "agent cylinder height in metres", config::Range{0.05, 3.0});
    v.field("actions", actions, "core (ahead, turn left/right) or extended (+ back, left, right)");
    v.field("pose_cache", pose_cache, "render each (cell, heading) once and reuse the frame");
    v.field("renderer", renderer, "EGL platform: auto (GPU device, else Mesa surfaceless), device, surfaceless");
    v.field("render_threads", render_threads,
            "threads drawing frames asked for together: 2 adds a second llvmpipe display (the same pixels, more "
            "frames per second on a CPU; a GPU draws with 1)",
            config::Range{1, 2});
    v.section("camera", camera);
    v.section("randomize", randomize);
  }
};

}  // namespace hernav::sim
