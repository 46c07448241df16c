// Rendering: real pictures (not flat), bit-identical for the same pose, different across
// poses, the nearest surface seen, parts out of view left out without changing a picture, and
// the pose cache, frames drawn together, frames drawn on the second display and on a device
// shared by envs handing back the same pixels as live rendering one frame at a time.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstring>
#include <map>
#include <numeric>
#include <thread>

#include "hernav/core/error.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/sim/gl_context.hpp"
#include "hernav/sim/render_device.hpp"
#include "hernav/sim/render_thread.hpp"
#include "hernav/sim/renderer.hpp"
#include "sim_test_support.hpp"

namespace hernav {
namespace {

double pixel_variance(const sim::FrameView& f) {
  const std::size_t n = f.bytes();
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < n; ++i) sum += f.rgb[i], sum2 += double(f.rgb[i]) * f.rgb[i];
  const double mean = sum / double(n);
  return sum2 / double(n) - mean * mean;
}

TEST(Renderer, FrameIsNotFlat) {
  sim::Env env(test::small_room_config());
  Rng rng(1);
  test::place_at_random(env, rng);
  const auto f = env.frame();
  EXPECT_EQ(f.width, 64);
  EXPECT_EQ(f.height, 64);
  EXPECT_GT(pixel_variance(f), 100.0);
}

TEST(Renderer, SamePoseRendersBitIdentically) {
  auto config = test::small_room_config();
  config.pose_cache = false;
  sim::Env env(config);
  Rng rng(2);
  test::place_at_random(env, rng);
  const auto first = env.frame();
  const std::vector<std::uint8_t> copy(first.rgb, first.rgb + first.bytes());
  env.step(sim::Action::RotateLeft);
  env.frame();  // something else in between
  env.step(sim::Action::RotateRight);
  const auto again = env.frame();
  ASSERT_EQ(again.bytes(), copy.size());
  EXPECT_EQ(std::memcmp(copy.data(), again.rgb, copy.size()), 0);
}

TEST(Renderer, PoseCacheMatchesLiveRendering) {
  auto live_config = test::small_room_config();
  live_config.pose_cache = false;
  sim::Env live(live_config), cached(test::small_room_config());
  for (int pose : {0, 5, 17, 101, 250}) {
    live.place(0, pose);
    cached.place(0, pose);
    const auto a = live.frame();
    const std::vector<std::uint8_t> copy(a.rgb, a.rgb + a.bytes());
    const auto b = cached.frame();
    EXPECT_EQ(std::memcmp(copy.data(), b.rgb, copy.size()), 0) << pose;
    EXPECT_EQ(cached.frame().rgb, b.rgb);  // a stored view, not a new render
  }
  EXPECT_EQ(cached.frames(0).cached_poses(), 5u);
}

TEST(Renderer, PoseCacheKeepsDepthBesideColour) {
  auto live_config = test::small_room_config();
  live_config.pose_cache = false;
  live_config.camera.depth = true;
  auto cached_config = live_config;
  cached_config.pose_cache = true;
  sim::Env live(live_config), cached(cached_config), plain(test::small_room_config());
  for (int pose : {3, 40, 123}) {
    live.place(0, pose);
    cached.place(0, pose);
    plain.place(0, pose);
    const auto a = live.frame();
    ASSERT_NE(a.depth, nullptr);
    const std::vector<float> copy(a.depth, a.depth + a.width * a.height);
    const auto b = cached.frame();
    ASSERT_NE(b.depth, nullptr);
    EXPECT_EQ(std::memcmp(copy.data(), b.depth, copy.size() * sizeof(float)), 0) << pose;
    EXPECT_EQ(cached.frame().depth, b.depth);
    EXPECT_EQ(plain.frame().depth, nullptr);  // no depth unless the camera asks for it
  }
}

// Poses asked for together are all drawn before any is read, each into its own framebuffer (more
// poses than framebuffers, a pose twice): every frame must be the one the pose gives alone.
TEST(Renderer, FramesDrawnTogetherEqualFramesDrawnOneByOne) {
  for (const bool cache : {false, true}) {
    auto config = test::small_room_config();
    config.pose_cache = cache;
    config.camera.depth = true;
    auto alone_config = config;
    alone_config.pose_cache = false;
    sim::Env together(config), alone(alone_config);
    std::vector<int> poses;
    for (int k = 0; k < 40; ++k) poses.push_back((k * 37) % together.world(0).grid->pose_count());
    poses.push_back(poses[3]);
    const std::vector<sim::FrameView> views = together.frames(0).frames(poses);
    ASSERT_EQ(views.size(), poses.size());
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const sim::FrameView one = alone.frames(0).frame(poses[k]);
      ASSERT_EQ(views[k].bytes(), one.bytes());
      EXPECT_EQ(std::memcmp(views[k].rgb, one.rgb, one.bytes()), 0) << "pose " << poses[k] << (cache ? " cached" : "");
      EXPECT_EQ(std::memcmp(views[k].depth, one.depth, sizeof(float) * one.width * one.height), 0) << poses[k];
    }
    if (cache) {
      EXPECT_EQ(together.frames(0).cached_poses(), poses.size() - 1);  // the repeated pose once
      EXPECT_EQ(views.back().rgb, views[3].rgb);
    }
    // Into the caller's buffers (live: read straight there), the same pixels.
    const std::size_t pixels = static_cast<std::size_t>(views[0].width) * static_cast<std::size_t>(views[0].height);
    std::vector<std::uint8_t> rgb(poses.size() * pixels * 3);
    std::vector<float> depth(poses.size() * pixels);
    std::vector<std::uint8_t*> rgb_at;
    std::vector<float*> depth_at;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      rgb_at.push_back(rgb.data() + k * pixels * 3);
      depth_at.push_back(depth.data() + k * pixels);
    }
    sim::Env into(config);
    into.frames(0).frames_into(poses, rgb_at, depth_at);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const sim::FrameView one = alone.frames(0).frame(poses[k]);
      EXPECT_EQ(std::memcmp(rgb_at[k], one.rgb, one.bytes()), 0) << "into, pose " << poses[k] << (cache ? " cached" : "");
      EXPECT_EQ(std::memcmp(depth_at[k], one.depth, sizeof(float) * pixels), 0) << "into, pose " << poses[k];
    }
  }
}

// The later half of a batch drawn on the second llvmpipe display (sim.render_threads: 2) gives
// the pixels the first display gives, live and into the pose cache, with depth.
TEST(Renderer, FramesDrawnOnTheSecondDisplayEqualTheFirstDisplays) {
  const bool llvmpipe = sim::GlContext().llvmpipe();
  for (const bool cache : {false, true}) {
    auto config = test::small_room_config();
    config.pose_cache = cache;
    config.camera.depth = true;
    auto one_config = config;
    one_config.render_threads = 1;
    one_config.pose_cache = false;
    sim::Env two(config), one(one_config);
    EXPECT_EQ(two.frames(0).has_helper(), llvmpipe);  // this machine's CI renders with llvmpipe
    EXPECT_FALSE(one.frames(0).has_helper());
    std::vector<int> poses(static_cast<std::size_t>(two.world(0).grid->pose_count()));
    std::iota(poses.begin(), poses.end(), 0);
    const std::vector<sim::FrameView> views = two.frames(0).frames(poses);
    const std::vector<sim::FrameView> expected = one.frames(0).frames(poses);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      ASSERT_EQ(views[k].bytes(), expected[k].bytes());
      ASSERT_EQ(std::memcmp(views[k].rgb, expected[k].rgb, expected[k].bytes()), 0)
          << "pose " << poses[k] << (cache ? " cached" : "");
      ASSERT_EQ(std::memcmp(views[k].depth, expected[k].depth, sizeof(float) * expected[k].width * expected[k].height), 0)
          << "pose " << poses[k];
    }
  }
}

// Envs that draw one after another on one device (collect's walker per room) give the pixels
// envs with devices of their own give, in a second room after the first env has gone too; a
// device is given before the first frame, and only to an env with the settings it was made for.
TEST(RenderDevice, EnvsTakingTurnsOnOneDeviceDrawWhatEnvsOfTheirOwnDraw) {
  auto config = test::small_room_config();
  config.pose_cache = false;
  config.camera.depth = true;
  auto default_room = config;
  default_room.scenes = {config::Path{test::default_scene().string()}};
  const auto device = std::make_shared<sim::RenderDevice>(config);
  for (const auto* room : {&config, &default_room, &config}) {
    sim::Env shared(*room), own(*room);
    shared.use_render_device(device);
    std::vector<int> poses;
    for (int k = 0; k < 24; ++k) poses.push_back((k * 29) % shared.world(0).grid->pose_count());
    const std::vector<sim::FrameView> views = shared.frames(0).frames(poses);
    const std::vector<sim::FrameView> expected = own.frames(0).frames(poses);
    EXPECT_EQ(shared.render_device(), device);
    EXPECT_NE(own.render_device(), device);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      ASSERT_EQ(views[k].bytes(), expected[k].bytes());
      ASSERT_EQ(std::memcmp(views[k].rgb, expected[k].rgb, expected[k].bytes()), 0)
          << room->scenes[0].value << ", pose " << poses[k];
      ASSERT_EQ(std::memcmp(views[k].depth, expected[k].depth, sizeof(float) * expected[k].width * expected[k].height), 0)
          << room->scenes[0].value << ", pose " << poses[k];
    }
    EXPECT_THROW(shared.use_render_device(device), Error);  // it has drawn already
  }
  auto one_display = config;
  one_display.render_threads = 1;
  sim::Env other(one_display);
  EXPECT_THROW(other.use_render_device(device), Error);
  EXPECT_THROW(other.use_render_device(nullptr), Error);
}

TEST(RenderThread, RunsJobsOnItsOwnThreadAndHandsBackWhatTheyThrow) {
  const sim::GlContext context;
  const auto thread = sim::RenderThread::open_beside(context);
  if (!context.llvmpipe()) {
    EXPECT_EQ(thread, nullptr);  // a GPU: no second display beside it
    return;
  }
  ASSERT_NE(thread, nullptr);
  EXPECT_EQ(thread->context().renderer(), context.renderer());
  std::thread::id ran_on;
  thread->run([&] { ran_on = std::this_thread::get_id(); });
  EXPECT_NE(ran_on, std::this_thread::get_id());
  thread->start([] { fail("a job that fails"); });
  std::string message;
  try {
    thread->wait();
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_EQ(message, "a job that fails");
  int runs = 0;
  thread->run([&] { ++runs; });  // still usable after a failure
  EXPECT_EQ(runs, 1);
  thread->start([] {});
  EXPECT_THROW(thread->start([] {}), Error);  // one job at a time
  thread->wait();
}

// A vertical quad facing the camera (which looks along +z) at z = 1, from x0 to x1, y 0..2, or
// the floor from z 0 to 1 when `floor`.
sim::MeshPart quad(float x0, float x1, int material, bool floor = false) {
  sim::MeshPart p;
  if (floor) {
    p.positions = {{x0, 0, 0}, {x1, 0, 0}, {x1, 0, 1}, {x0, 0, 1}};
    p.normals.assign(4, Eigen::Vector3f(0, 1, 0));
  } else {
    p.positions = {{x0, 0, 1}, {x1, 0, 1}, {x1, 2, 1}, {x0, 2, 1}};
    p.normals.assign(4, Eigen::Vector3f(0, 0, -1));
  }
  p.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  p.indices = {0, 1, 2, 0, 2, 3};
  p.material = material;
  return p;
}

// The scene from the origin, looking along +z, size x size pixels.
sim::Frame front_view(const sim::Scene& scene, int size) {
  sim::CameraConfig camera;
  camera.width = camera.height = size;
  const sim::GlContext context;
  sim::Renderer renderer(context, scene, camera);
  return renderer.render(sim::CameraPose{{0.0, 0.0}, 0.0});
}

// Every part must show its own texture, whatever the sizes of the textures. Screen left is world +x.
TEST(Renderer, EachPartShowsItsOwnTextureWhateverTheTextureSizes) {
  sim::Scene scene;
  scene.textures = {cv::Mat(4, 4, CV_8UC3, cv::Scalar(220, 20, 20)),    // red, 4x4
                    cv::Mat(8, 8, CV_8UC3, cv::Scalar(20, 20, 220)),    // blue, 8x8
                    cv::Mat(4, 4, CV_8UC3, cv::Scalar(20, 200, 200))};  // cyan, 4x4: red's array
  scene.materials = {{{1, 1, 1}, 0}, {{0.1f, 0.9f, 0.1f}, -1}, {{1, 1, 1}, 1}, {{1, 1, 1}, 2}};
  scene.parts = {quad(0.4f, 1.5f, 0), quad(-0.4f, 0.4f, 1), quad(-1.5f, -0.4f, 2), quad(-1.5f, 1.5f, 3, true)};
  scene.light_direction = {0, 0, 1};  // straight at the walls and grazing the floor
  scene.ambient = 0.5f;
  const sim::Frame frame = front_view(scene, 64);
  const auto pixel = [&](int row, int col) {
    const std::uint8_t* p = frame.rgb.data() + 3 * (static_cast<std::size_t>(row) * 64 + static_cast<std::size_t>(col));
    return cv::Vec3i(p[0], p[1], p[2]);
  };
  const auto dominant = [](cv::Vec3i c) { return c[0] > c[1] && c[0] > c[2] ? 0 : c[1] > c[2] ? 1 : 2; };
  EXPECT_EQ(dominant(pixel(32, 5)), 0) << "left: red texture " << pixel(32, 5);
  EXPECT_EQ(dominant(pixel(32, 32)), 1) << "centre: green, untextured " << pixel(32, 32);
  EXPECT_EQ(dominant(pixel(32, 58)), 2) << "right: blue texture " << pixel(32, 58);
  const cv::Vec3i floor = pixel(63, 32);
  EXPECT_TRUE(floor[1] > 2 * floor[0] && floor[2] > 2 * floor[0]) << "bottom: cyan texture " << floor;
}

// The renderer sends its draw list backwards with GL_LEQUAL (faster: the room's shell comes
// last). That must keep the pixels of the list drawn in order with GL_LESS: the nearest surface
// is seen whatever the order, and of two at the same depth, the one listed first.
TEST(Renderer, TheNearestSurfaceIsSeenAndAtTheSameDepthTheFirstListed) {
  const auto wall = [](float z, int material) {
    sim::MeshPart p = quad(-1.5f, 1.5f, material);
    for (auto& v : p.positions) v.z() = z;
    return p;
  };
  const auto centre = [](const std::vector<sim::MeshPart>& parts) {
    sim::Scene scene;
    scene.textures = {cv::Mat(2, 2, CV_8UC3, cv::Scalar(230, 30, 30))};  // red
    // Red and green untextured, then white under the red texture.
    scene.materials = {{{0.9f, 0.1f, 0.1f}, -1}, {{0.1f, 0.9f, 0.1f}, -1}, {{1, 1, 1}, 0}};
    scene.parts = parts;
    scene.light_direction = {0, 0, 1};
    scene.ambient = 1.0f;
    const sim::Frame frame = front_view(scene, 16);
    const std::uint8_t* p = frame.rgb.data() + 3 * (8 * 16 + 8);
    return p[0] > 180 && p[1] < 80 ? "red" : p[1] > 180 && p[0] < 80 ? "green" : "neither";
  };
  EXPECT_STREQ(centre({wall(1, 0), wall(1, 1)}), "red") << "same depth: the first listed";
  EXPECT_STREQ(centre({wall(1, 1), wall(1, 0)}), "green") << "same depth: the first listed";
  EXPECT_STREQ(centre({wall(1, 0), wall(2, 1)}), "red") << "the nearer, listed first";
  EXPECT_STREQ(centre({wall(2, 1), wall(1, 0)}), "red") << "the nearer, listed last";
  // Textured parts come before untextured ones in the list, whatever the scene's order.
  EXPECT_STREQ(centre({wall(1, 1), wall(1, 2)}), "red") << "same depth: the textured";
}

// Parts wholly out of view are not sent to OpenGL (most of a room's triangles on most poses),
// and the pictures stay as they were. The reference is the same room with every part's box
// stretched over the whole room by a zero-area triangle (which covers no pixel), so that no part
// is ever out of view.
TEST(Renderer, PartsOutOfViewAreLeftOutAndThePicturesKept) {
  sim::SimConfig config;
  config.scenes = {config::Path{test::default_scene().string()}};
  config.camera.width = config.camera.height = 64;
  config.camera.depth = true;
  sim::Env env(config);
  const sim::SceneWorld& world = env.world(0);
  Eigen::AlignedBox3f room;
  for (const auto& part : world.scene.parts)
    for (const auto& p : part.positions) room.extend(p);
  sim::Scene stretched = world.scene;
  for (auto& part : stretched.parts) {
    const auto first = static_cast<std::uint32_t>(part.positions.size());
    part.positions.insert(part.positions.end(), {room.min(), room.max(), room.max()});
    part.normals.insert(part.normals.end(), 3, Eigen::Vector3f::UnitY());
    if (!part.uvs.empty()) part.uvs.insert(part.uvs.end(), 3, Eigen::Vector2f::Zero());
    part.indices.insert(part.indices.end(), {first, first + 1, first + 2});
  }
  const sim::GlContext context;
  sim::Renderer culled(context, world.scene, config.camera), reference(context, stretched, config.camera);
  const auto& grid = *world.grid;
  std::size_t drawn = 0, all = 0, differing = 0, pixels = 0;
  for (int pose = 0; pose < grid.pose_count(); pose += 3) {
    const sim::CameraPose camera =
        sim::camera_pose(grid.position(sim::NavGrid::pose_cell(pose)), sim::NavGrid::pose_heading(pose));
    const sim::Frame a = culled.render(camera), b = reference.render(camera);
    drawn += culled.triangles_drawn();
    all += culled.triangle_count();
    ASSERT_EQ(reference.triangles_drawn(), reference.triangle_count()) << "pose " << pose;
    for (std::size_t i = 0; i < a.depth.size(); ++i)
      differing += a.depth[i] != b.depth[i] || std::memcmp(&a.rgb[3 * i], &b.rgb[3 * i], 3) != 0;
    pixels += a.depth.size();
  }
  EXPECT_LT(drawn, all / 2) << "most triangles are out of view on most poses";
  // Leaving parts out changed two pixels in 15,100 frames at 256² and none at 64² of eleven rooms
  // (experiments/simulator-speed/); a part left out wrongly costs many more than the four allowed here.
  EXPECT_LE(differing, pixels / 1000000) << differing << " of " << pixels << " pixels differ";
}

// A room where many places look alike cannot be learned from pixels: the default scene, at the
// default camera size, must show a different frame for at least 99 % of all pose pairs.
TEST(Renderer, AlmostAllPosesOfTheDefaultSceneLookDifferent) {
  sim::SimConfig config;
  config.scenes = {config::Path{test::default_scene().string()}};
  config.camera.width = 64;
  config.camera.height = 64;
  sim::Env env(config);
  auto& frames = env.frames(0);
  const int poses = env.world(0).grid->pose_count();
  std::map<std::string, int> groups;
  for (int p = 0; p < poses; ++p) {
    const auto f = frames.frame(p);
    ++groups[std::string(reinterpret_cast<const char*>(f.rgb), f.bytes())];
  }
  double same_pairs = 0;
  for (const auto& [frame, count] : groups) same_pairs += 0.5 * count * (count - 1);
  const double pairs = 0.5 * poses * (poses - 1);
  EXPECT_GE(1.0 - same_pairs / pairs, 0.99);
}

TEST(Renderer, DepthIsInMetres) {
  auto config = test::small_room_config();
  config.camera.depth = true;
  sim::Env env(config);
  const auto& grid = *env.world(0).grid;
  const sim::SceneWorld& world = env.world(0);
  sim::GlContext context;
  sim::Renderer renderer(context, world.scene, config.camera);
  // At the start (-0.72, -0.72) looking along -z, the south wall's inner face is at z = -1.2.
  const auto frame = renderer.render(sim::camera_pose(grid.position(grid.start_cell()), 2));
  const float centre = frame.depth[static_cast<std::size_t>(32 * 64 + 32)];
  EXPECT_NEAR(centre, 0.48, 0.02);
}

}  // namespace
}  // namespace hernav
