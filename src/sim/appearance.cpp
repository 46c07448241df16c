#include "hernav/sim/appearance.hpp"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hernav/core/files.hpp"
#include "hernav/core/rng.hpp"

namespace hernav::sim {
namespace {

// One stream per option, so turning one option on does not change the draws of another.
enum Stream : std::uint64_t { kColour, kLight, kIntensity, kHeight, kPitch, kTexture };

// A texture's new look: mirrored (left-right, up-down, both or neither), its hue turned and its
// saturation scaled in OpenCV's full-range HSV (hue 0-255 for the whole circle).
cv::Mat changed_texture(const cv::Mat& rgb, double amount, Rng& rng) {
  const int mirror = std::min(3, static_cast<int>(rng.uniform() * 4));  // 0 none, 1 left-right, 2 up-down, 3 both
  cv::Mat mirrored;  // its own buffer when flipped; the scene's image, only read, when not
  if (mirror == 0)
    mirrored = rgb;
  else
    cv::flip(rgb, mirrored, mirror == 1 ? 1 : mirror == 2 ? 0 : -1);
  const int hue_turn = static_cast<int>(std::lround(rng.uniform(-amount, amount) * 128));
  const double saturation = 1.0 + rng.uniform(-amount, amount);
  cv::Mat hsv, out;
  cv::cvtColor(mirrored, hsv, cv::COLOR_RGB2HSV_FULL);
  hsv.forEach<cv::Vec3b>([&](cv::Vec3b& p, const int*) {
    p[0] = static_cast<std::uint8_t>((p[0] + hue_turn + 256) % 256);
    p[1] = cv::saturate_cast<std::uint8_t>(p[1] * saturation);
  });
  cv::cvtColor(hsv, out, cv::COLOR_HSV2RGB_FULL);
  return out;
}

}  // namespace

Appearance scene_appearance(const Scene& scene, const CameraConfig& camera) {
  Appearance a;
  a.light_direction = scene.light_direction;
  a.ambient = scene.ambient;
  for (const auto& m : scene.materials) a.material_colour.push_back(m.color);
  a.camera_height_m = static_cast<float>(camera.height_m);
  a.camera_pitch_rad = static_cast<float>(camera.pitch_deg * std::numbers::pi / 180.0);
  return a;
}

Appearance randomized_appearance(const Scene& scene, const CameraConfig& camera, const RandomizeConfig& r) {
  Appearance a = scene_appearance(scene, camera);
  if (!r.any()) return a;
  const std::uint64_t room = Rng::stream_seed(static_cast<std::uint64_t>(r.seed), crc32_of(scene.name.data(), scene.name.size()));
  const auto stream = [&](Stream s) { return Rng(Rng::stream_seed(room, s)); };
  if (r.colour > 0) {
    Rng rng = stream(kColour);
    for (auto& c : a.material_colour)
      for (int k = 0; k < 3; ++k) c[k] *= static_cast<float>(1.0 + rng.uniform(-r.colour, r.colour));
  }
  if (r.light_deg > 0) {
    Rng rng = stream(kLight);
    // A turn of up to light_deg about a random axis (uniform on the sphere).
    const double z = rng.uniform(-1.0, 1.0), phi = 2 * std::numbers::pi * rng.uniform(), s = std::sqrt(std::max(0.0, 1 - z * z));
    const Eigen::Vector3f axis(static_cast<float>(s * std::cos(phi)), static_cast<float>(s * std::sin(phi)), static_cast<float>(z));
    const float angle = static_cast<float>(rng.uniform() * r.light_deg * std::numbers::pi / 180.0);
    a.light_direction = Eigen::AngleAxisf(angle, axis) * a.light_direction;
  }
  if (r.light_intensity > 0) {
    Rng rng = stream(kIntensity);
    const float gain = static_cast<float>(1.0 + rng.uniform(-r.light_intensity, r.light_intensity));
    for (auto& c : a.material_colour) c *= gain;
  }
  if (r.camera_height_m > 0) {
    Rng rng = stream(kHeight);
    const double height = camera.height_m + rng.uniform(-r.camera_height_m, r.camera_height_m);
    a.camera_height_m = static_cast<float>(std::max(0.05, height));
  }
  if (r.camera_pitch_deg > 0) {
    Rng rng = stream(kPitch);
    const double pitch_deg = camera.pitch_deg + rng.uniform(-r.camera_pitch_deg, r.camera_pitch_deg);
    a.camera_pitch_rad = static_cast<float>(pitch_deg * std::numbers::pi / 180.0);
  }
  if (r.texture > 0) {
    Rng rng = stream(kTexture);
    for (const auto& t : scene.textures) a.textures.push_back(changed_texture(t, r.texture, rng));
  }
  return a;
}

}  // namespace hernav::sim
