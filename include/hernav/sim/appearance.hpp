// How a room looks to the camera: its light, its materials' colours and textures and the camera's
// height and pitch. Domain randomisation (sim.randomize) draws each room a look of its own, seeded
// by the room's name, so the same room always looks the same (the pose cache and the latent table
// hold) while an agent trained over many rooms meets many looks.
#pragma once
#include <Eigen/Core>

#include <vector>

#include "hernav/sim/scene.hpp"
#include "hernav/sim/sim_config.hpp"

namespace hernav::sim {

struct Appearance {
  Eigen::Vector3f light_direction{0.3f, -1.0f, 0.2f};  // as scene.yaml gives it (its length scales the light)
  float ambient = 0.35f;
  std::vector<Eigen::Vector3f> material_colour;  // per Scene::materials entry, light strength included
  std::vector<cv::Mat> textures;                  // per Scene::textures entry (RGB8); empty: the scene's own
  float camera_height_m = 0.9f;
  float camera_pitch_rad = 0.0f;  // positive looks up
};

// The look the scene file and camera config give.
Appearance scene_appearance(const Scene& scene, const CameraConfig& camera);
// The room's randomised look; scene_appearance when `randomize` moves nothing.
Appearance randomized_appearance(const Scene& scene, const CameraConfig& camera, const RandomizeConfig& randomize);

}  // namespace hernav::sim
