// Domain randomisation (sim.randomize): each room's look is drawn from its name and the seed,
// each option moves only what it names and no more than it says, and the rendered frame follows:
// colour and light change the pixels but not the geometry, camera height and pitch change both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/core.hpp>

#include "hernav/sim/appearance.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/sim/renderer.hpp"
#include "sim_test_support.hpp"

namespace hernav {
namespace {

using sim::Appearance;
using sim::RandomizeConfig;


sim::Scene small_room_scene() { return sim::load_scene(test::small_room()); }

double angle_deg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::acos(std::clamp(double(a.normalized().dot(b.normalized())), -1.0, 1.0)) * 180.0 / std::numbers::pi;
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
  EXPECT_LE(std::abs(moved.camera_pitch_rad), float(10 * std::numbers::pi / 180) + 1e-6f);
  // Turning another option on leaves these draws as they were (a stream per option).
  view.colour = 0.3;
  EXPECT_EQ(sim::randomized_appearance(scene, camera, view).camera_height_m, moved.camera_height_m);
}

// The hue (0-360 degrees) and saturation (0-1) of one RGB8 pixel.
std::pair<double, double> hue_and_saturation(const cv::Vec3b& rgb) {
  const double r = rgb[0] / 255.0, g = rgb[1] / 255.0, b = rgb[2] / 255.0;
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b}), range = hi - lo;
  double hue = 0;
  if (range > 0) hue = hi == r ? 60 * std::fmod((g - b) / range + 6, 6.0) : hi == g ? 60 * ((b - r) / range + 2) : 60 * ((r - g) / range + 4);
  return {hue, hi > 0 ? range / hi : 0};
}

// sim.randomize.texture: a grey pattern is only mirrored (grey has no hue), a plain colour only
// recoloured, each within its bound; nothing else of the look moves.
TEST(Appearance, TheTextureOptionMirrorsAndRecoloursEachTextureWithinItsBound) {
  sim::Scene scene = small_room_scene();
  cv::Mat grey(6, 8, CV_8UC3);
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) grey.at<cv::Vec3b>(y, x) = cv::Vec3b::all(static_cast<std::uint8_t>(10 * x + 90 * y / 5));
  const cv::Mat red(4, 4, CV_8UC3, cv::Scalar(200, 80, 60));
  scene.textures = {grey, red};
  const sim::CameraConfig camera;
  const Appearance base = sim::scene_appearance(scene, camera);
  EXPECT_TRUE(base.textures.empty()) << "the scene's own textures";

  RandomizeConfig r;
  r.texture = 0.25;
  const auto [h0, s0] = hue_and_saturation(red.at<cv::Vec3b>(0, 0));
  bool recoloured = false;
  for (int seed = 1; seed <= 8; ++seed) {
    r.seed = seed;
    const Appearance a = sim::randomized_appearance(scene, camera, r);
    EXPECT_EQ(a.material_colour, base.material_colour);
    EXPECT_EQ(a.light_direction, base.light_direction);
    EXPECT_EQ(a.camera_height_m, base.camera_height_m);
    ASSERT_EQ(a.textures.size(), 2u);
    ASSERT_EQ(a.textures[0].size(), grey.size());
    bool is_a_mirror = false;
    for (const int code : {2, 1, 0, -1}) {  // 2: not mirrored
      cv::Mat m;
      if (code == 2)
        m = grey;
      else
        cv::flip(grey, m, code);
      is_a_mirror |= cv::norm(m, a.textures[0], cv::NORM_INF) == 0;
    }
    EXPECT_TRUE(is_a_mirror) << "seed " << seed << ": a grey pattern is only mirrored";
    const auto [h, sat] = hue_and_saturation(a.textures[1].at<cv::Vec3b>(0, 0));
    const double turn = std::abs(std::remainder(h - h0, 360.0));
    EXPECT_LE(turn, 0.25 * 180 + 3) << "seed " << seed;  // + OpenCV's 8-bit hue steps
    EXPECT_GE(sat, s0 * 0.75 - 0.02) << "seed " << seed;
    EXPECT_LE(sat, std::min(1.0, s0 * 1.25) + 0.02) << "seed " << seed;
    recoloured |= turn > 3;
  }
  EXPECT_TRUE(recoloured) << "some of 8 looks turn the colour";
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
    env.place(0, sim::NavGrid::pose_index(env.world(0).grid->start_cell(), 0));  // into the room, over the floor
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
  RandomizeConfig texture;
  texture.texture = 0.5;
  const auto [rgb_texture, depth_texture] = frame_at(texture);
  EXPECT_NE(rgb_texture, rgb) << "the room's checker texture, changed";
  EXPECT_EQ(depth_texture, depth);
  RandomizeConfig view;
  view.camera_height_m = 0.3;
  view.camera_pitch_deg = 15;
  const auto [rgb_view, depth_view] = frame_at(view);
  EXPECT_NE(depth_view, depth);
  EXPECT_EQ(frame_at(view).first, rgb_view) << "the same look every time";
}

}  // namespace
}  // namespace hernav
