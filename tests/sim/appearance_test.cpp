// Domain randomisation (sim.randomize): each room's look is drawn from its name and the seed,
// each option moves only what it names and no more than it says, and the rendered frame follows:
// colour and light change the pixels but not the geometry, camera height and pitch change both.
#include <gtest/gtest.h>

#include <cmath>

#include "hernav/sim/appearance.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/sim/renderer.hpp"
#include "sim_test_support.hpp"

namespace hernav {
namespace {

using sim::Appearance;
using sim::RandomizeConfig;

constexpr double kPi = 3.14159265358979323846;

sim::Scene small_room_scene() { return sim::load_scene(test::small_room()); }

double angle_deg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::acos(std::clamp(double(a.normalized().dot(b.normalized())), -1.0, 1.0)) * 180.0 / kPi;
}

TEST(Appearance, EachOptionMovesOnlyWhatItNamesWithinItsBound) {
  const sim::Scene scene = small_room_scene();
  const sim::CameraConfig camera;
  const Appearance base = sim::scene_appearance(scene, camera);
  ASSERT_EQ(base.material_colour.size(), scene.materials.size());
  const Appearance same = sim::randomized_appearance(scene, camera, RandomizeConfig{});
  EXPECT_EQ(same.light_direction, base.light_direction);
  EXPECT_EQ(same.material_colour, base.material_colour);
  EXPECT_EQ(same.camera_height_m, base.camera_height_m);

  RandomizeConfig colour;
  colour.colour = 0.3;
  const Appearance tinted = sim::randomized_appearance(scene, camera, colour);
  EXPECT_EQ(tinted.light_direction, base.light_direction);
  EXPECT_NE(tinted.material_colour, base.material_colour);
  for (std::size_t m = 0; m < base.material_colour.size(); ++m)
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(tinted.material_colour[m][k], base.material_colour[m][k] * 0.7f - 1e-6f);
      EXPECT_LE(tinted.material_colour[m][k], base.material_colour[m][k] * 1.3f + 1e-6f);
    }

  RandomizeConfig light;
  light.light_deg = 20;
  light.light_intensity = 0.4;
  const Appearance lit = sim::randomized_appearance(scene, camera, light);
  EXPECT_GT(angle_deg(lit.light_direction, base.light_direction), 0.0);
  EXPECT_LE(angle_deg(lit.light_direction, base.light_direction), 20.0 + 1e-3);
  EXPECT_NEAR(lit.light_direction.norm(), base.light_direction.norm(), 1e-5) << "a turn, not a change of strength";
  // The strength scales every colour by one factor in [0.6, 1.4].
  const float gain = lit.material_colour[0][0] / base.material_colour[0][0];
  EXPECT_GE(gain, 0.6f);
  EXPECT_LE(gain, 1.4f);
  for (std::size_t m = 0; m < base.material_colour.size(); ++m)
    EXPECT_TRUE(lit.material_colour[m].isApprox(base.material_colour[m] * gain, 1e-5f)) << m;

  RandomizeConfig view;
  view.camera_height_m = 0.2;
  view.camera_pitch_deg = 10;
  const Appearance moved = sim::randomized_appearance(scene, camera, view);
  EXPECT_EQ(moved.material_colour, base.material_colour);
  EXPECT_NE(moved.camera_height_m, base.camera_height_m);
  EXPECT_LE(std::abs(moved.camera_height_m - base.camera_height_m), 0.2f + 1e-6f);
  EXPECT_NE(moved.camera_pitch_rad, 0.0f);
  EXPECT_LE(std::abs(moved.camera_pitch_rad), float(10 * kPi / 180) + 1e-6f);
  // Turning another option on leaves these draws as they were (a stream per option).
  view.colour = 0.3;
  EXPECT_EQ(sim::randomized_appearance(scene, camera, view).camera_height_m, moved.camera_height_m);
}

TEST(Appearance, EachRoomKeepsItsOwnLookAndAnotherRoomOrSeedGetsAnother) {
  sim::Scene scene = small_room_scene();
  const sim::CameraConfig camera;
  RandomizeConfig r;
  r.colour = 0.3;
  r.camera_height_m = 0.2;
  const Appearance a = sim::randomized_appearance(scene, camera, r);
  EXPECT_EQ(sim::randomized_appearance(scene, camera, r).material_colour, a.material_colour);
  RandomizeConfig other_seed = r;
  other_seed.seed = 2;
  EXPECT_NE(sim::randomized_appearance(scene, camera, other_seed).material_colour, a.material_colour);
  scene.name += "_other";
  EXPECT_NE(sim::randomized_appearance(scene, camera, r).material_colour, a.material_colour);
}

// Rendered through the env, as training sees it: the tint and the light change pixels and
// leave depth as it was; a higher camera changes depth too.
TEST(Appearance, TheEnvRendersEachRoomsLook) {
  auto config = test::small_room_config();
  config.camera.depth = true;
  config.pose_cache = false;
  const auto frame_at = [&](const sim::RandomizeConfig& r) {
    auto c = config;
    c.randomize = r;
    sim::Env env(c);
    Rng rng(1);
    env.reset(rng);
    const sim::FrameView f = env.frame();
    return std::pair{std::vector<std::uint8_t>(f.rgb, f.rgb + f.bytes()),
                     std::vector<float>(f.depth, f.depth + std::size_t(f.width) * std::size_t(f.height))};
  };
  const auto [rgb, depth] = frame_at({});
  RandomizeConfig look;
  look.colour = 0.3;
  look.light_deg = 30;
  look.light_intensity = 0.3;
  const auto [rgb_look, depth_look] = frame_at(look);
  EXPECT_NE(rgb_look, rgb);
  EXPECT_EQ(depth_look, depth);
  RandomizeConfig view;
  view.camera_height_m = 0.3;
  view.camera_pitch_deg = 15;
  const auto [rgb_view, depth_view] = frame_at(view);
  EXPECT_NE(depth_view, depth);
  EXPECT_EQ(frame_at(view).first, rgb_view) << "the same look every time";
}

}  // namespace
}  // namespace hernav
