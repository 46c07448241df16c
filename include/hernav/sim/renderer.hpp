// Draws what the agent's camera sees: the scene's meshes with diffuse textures and a
// directional light plus ambient, into an off-screen framebuffer, read back as RGB8 (and
// optionally depth in metres). The same pose always gives the same pixels.
#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

#include "hernav/sim/appearance.hpp"
#include "hernav/sim/gl_context.hpp"
#include "hernav/sim/scene.hpp"
#include "hernav/sim/sim_config.hpp"

namespace hernav::sim {

// The camera's clipping planes in metres: depth lies in [kNearPlane, kFarPlane], and a pixel that
// sees nothing reads kFarPlane.
constexpr float kNearPlane = 0.05f;
constexpr float kFarPlane = 100.0f;

struct CameraPose {
  Eigen::Vector2d position;  // (x, z)
  double yaw_rad = 0.0;      // 0 looks along +z; positive turns right (towards -x)
};
CameraPose camera_pose(const Eigen::Vector2d& position, int heading);

// An RGB8 image, rows top to bottom; depth (metres along the view axis) when asked for.
struct Frame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth;
};

class Renderer {
 public:
  // Uploads the scene to the context's GPU (or llvmpipe); the context must stay alive. The look
  // is the scene file's, or `appearance` (sim.randomize).
  Renderer(const GlContext& context, const Scene& scene, const CameraConfig& camera);
  Renderer(const GlContext& context, const Scene& scene, const CameraConfig& camera, const Appearance& appearance);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Renders into `rgb` (width*height*3 bytes) and, if given, `depth` (width*height floats).
  void render(const CameraPose& pose, std::uint8_t* rgb, float* depth = nullptr);
  Frame render(const CameraPose& pose);

  // The same in two halves, for drawing several frames before reading any: llvmpipe rasterises
  // one framebuffer on its threads while this thread draws the next, instead of each frame
  // waiting for its read. Each slot is a framebuffer of its own at the same size, so a pose
  // gives the same pixels in every slot. render() uses slot 0.
  void draw(const CameraPose& pose, int slot);
  void read(int slot, std::uint8_t* rgb, float* depth = nullptr);

  // The scene's triangles, and those sent for the last frame drawn: parts wholly out of view
  // are left out.
  std::size_t triangle_count() const;
  std::size_t triangles_drawn() const;

 private:
  struct Gl;
  unsigned target(int slot);  // the slot's framebuffer, made on first use
  std::unique_ptr<Gl> gl_;
  const GlContext& context_;
  int width_;
  int height_;
  bool want_depth_;
  float eye_height_;
  float pitch_rad_;
  float fov_rad_;
};

}  // namespace hernav::sim
