#include "hernav/sim/renderer.hpp"

#include <Eigen/Geometry>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "hernav/core/error.hpp"

namespace hernav::sim {
namespace {

// Lighting and the material colour are computed per vertex: the meshes are flat-shaded
// (assimp's flat normals), so the result is the same on the whole face, and llvmpipe's
// fragment work bounds the frame rate. Untextured materials sample a 1x1 white texture, so all
// geometry with the same texture is one draw call. Two-sided: room meshes are often
// single-sided and seen from both sides.
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec3 color;
uniform mat4 view_projection;
uniform vec3 light_direction;
uniform float ambient;
out vec3 v_color;
out vec2 v_uv;
void main() {
  v_color = color * (ambient + (1.0 - ambient) * abs(dot(normalize(normal), -light_direction)));
  v_uv = uv;
  gl_Position = view_projection * vec4(position, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 v_color;
in vec2 v_uv;
uniform sampler2D diffuse_map;
out vec4 out_color;
void main() {
  out_color = vec4(v_color * texture(diffuse_map, v_uv).rgb, 1.0);
}
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    fail("OpenGL shader does not compile: ", log);
  }
  return shader;
}

// True when the box lies wholly beyond one of the view's six clip planes, so that none of it can
// reach a pixel. The margin (far above float rounding) keeps a box that only touches a plane.
bool outside_view(const Eigen::AlignedBox3f& box, const Eigen::Matrix4f& view_projection) {
  int beyond[6] = {0, 0, 0, 0, 0, 0};  // corners beyond -x, +x, -y, +y, -z, +z
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector4f c = view_projection * box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)).homogeneous();
    for (int axis = 0; axis < 3; ++axis) {
      const float margin = 1e-4f * (std::abs(c[axis]) + std::abs(c.w()));
      beyond[2 * axis] += c[axis] + c.w() < -margin;
      beyond[2 * axis + 1] += c[axis] - c.w() > margin;
    }
  }
  for (const int n : beyond)
    if (n == 8) return true;
  return false;
}

}  // namespace

// One off-screen framebuffer: colour and depth renderbuffers of the camera's size.
struct RenderTarget {
  GLuint fbo = 0, color_rb = 0, depth_rb = 0;
};

struct Renderer::Gl {
  // One part's triangles in the index buffer, and the box around them, for culling.
  struct PartRange {
    GLsizei count;
    std::size_t offset;  // bytes into the index buffer
    Eigen::AlignedBox3f box;
  };
  // One draw call per texture: the indices of every part using it, contiguous; each frame sends
  // the ranges of the parts in view.
  struct DrawRange {
    std::size_t texture;  // into textures; the last one is plain white
    std::vector<PartRange> parts;
  };

  GLuint program = 0, vao = 0, vbo = 0, ibo = 0;
  std::vector<RenderTarget> targets;  // by slot; slot 0 made with the renderer, the others on first use
  GLint u_view_projection = -1, u_light = -1, u_ambient = -1, u_map = -1;
  std::vector<GLuint> textures;
  std::vector<DrawRange> draws;
  std::vector<GLsizei> counts;     // per frame: the index ranges drawn of one texture
  std::vector<const void*> starts;
  std::size_t triangles = 0, triangles_drawn = 0;  // in the scene; in the last frame drawn
  Eigen::Vector3f light_direction;
  float ambient = 0.35f;
  float floor_height = 0.0f;
  bool cull = false;
  std::vector<std::uint8_t> rgba;
};

CameraPose camera_pose(const Eigen::Vector2d& position, int heading) {
  return {position, (heading & 3) * std::numbers::pi / 2};
}

Renderer::Renderer(const GlContext& context, const Scene& scene, const CameraConfig& camera)
    : Renderer(context, scene, camera, scene_appearance(scene, camera)) {}

Renderer::Renderer(const GlContext& context, const Scene& scene, const CameraConfig& camera, const Appearance& appearance)
    : gl_(std::make_unique<Gl>()),
      context_(context),
      width_(camera.width),
      height_(camera.height),
      want_depth_(camera.depth),
      eye_height_(appearance.camera_height_m),
      pitch_rad_(appearance.camera_pitch_rad),
      fov_rad_(static_cast<float>(camera.fov_deg * std::numbers::pi / 180.0)) {
  if (appearance.material_colour.size() != scene.materials.size())
    fail("renderer: the appearance has ", appearance.material_colour.size(), " material colours, the scene ",
         scene.materials.size(), " materials");
  context_.make_current();
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width_ > max_size || height_ > max_size)
    fail("sim.camera: ", width_, "x", height_, " is larger than this OpenGL's limit of ", max_size);

  Gl& g = *gl_;
  g.light_direction = appearance.light_direction;
  g.ambient = appearance.ambient;
  g.floor_height = scene.floor_height;
  g.cull = scene.cull_back_faces;
  g.rgba.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4);

  g.program = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  glAttachShader(g.program, vs);
  glAttachShader(g.program, fs);
  glLinkProgram(g.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(g.program, GL_LINK_STATUS, &linked);
  if (!linked) fail("OpenGL shader program does not link");
  g.u_view_projection = glGetUniformLocation(g.program, "view_projection");
  g.u_light = glGetUniformLocation(g.program, "light_direction");
  g.u_ambient = glGetUniformLocation(g.program, "ambient");
  g.u_map = glGetUniformLocation(g.program, "diffuse_map");

  // All rendered parts in one interleaved vertex buffer (position, normal, uv, colour), their
  // indices grouped by texture.
  constexpr int kFloats = 11;
  const std::size_t white = scene.textures.size();
  std::vector<float> vertices;
  struct Placed {  // a part with triangles, where its vertices start, and its box
    const MeshPart* part;
    std::uint32_t base;
    Eigen::AlignedBox3f box;
  };
  std::vector<std::vector<Placed>> parts_by_texture(white + 1);
  for (const auto& part : scene.parts) {
    if (!part.render) continue;
    const Material& material = scene.materials[static_cast<std::size_t>(part.material)];
    const Eigen::Vector3f& c = appearance.material_colour[static_cast<std::size_t>(part.material)];
    const std::size_t texture = material.texture >= 0 ? static_cast<std::size_t>(material.texture) : white;
    const auto base = static_cast<std::uint32_t>(vertices.size() / kFloats);
    for (std::size_t v = 0; v < part.positions.size(); ++v) {
      const auto& p = part.positions[v];
      const auto& n = part.normals[v];
      const Eigen::Vector2f uv = part.uvs.empty() ? Eigen::Vector2f::Zero() : part.uvs[v];
      vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), uv.x(), uv.y(), c.x(), c.y(), c.z()});
    }
    if (part.indices.size() < 3) continue;
    Eigen::AlignedBox3f box;
    for (const auto i : part.indices) box.extend(part.positions[i]);
    parts_by_texture[texture].push_back({&part, base, box});
  }
  // The draw list is textures in order (plain white last), each texture's triangles in scene
  // order; it is sent backwards, last triangle first (each keeps its winding), and drawn with
  // GL_LEQUAL (Renderer::draw).
  std::vector<std::uint32_t> indices;
  for (std::size_t t = parts_by_texture.size(); t-- > 0;) {
    if (parts_by_texture[t].empty()) continue;
    Gl::DrawRange draw{t, {}};
    for (auto placed = parts_by_texture[t].rbegin(); placed != parts_by_texture[t].rend(); ++placed) {
      const std::vector<std::uint32_t>& own = placed->part->indices;
      const std::size_t whole = own.size() / 3 * 3;  // whole triangles
      draw.parts.push_back({static_cast<GLsizei>(whole), indices.size() * sizeof(std::uint32_t), placed->box});
      g.triangles += whole / 3;
      for (std::size_t last = whole; last >= 3; last -= 3)
        for (std::size_t k = last - 3; k < last; ++k) indices.push_back(placed->base + own[k]);
    }
    g.draws.push_back(std::move(draw));
  }
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &g.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  const GLsizei stride = kFloats * sizeof(float);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(8 * sizeof(float)));
  for (GLuint a = 0; a < 4; ++a) glEnableVertexAttribArray(a);

  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (!appearance.textures.empty() && appearance.textures.size() != scene.textures.size())
    fail("renderer: the appearance has ", appearance.textures.size(), " textures, the scene ", scene.textures.size());
  std::vector<cv::Mat> images = appearance.textures.empty() ? scene.textures : appearance.textures;
  images.push_back(cv::Mat(1, 1, CV_8UC3, cv::Scalar(255, 255, 255)));
  for (const auto& image : images) {
    // assimp gives texture coordinates with v = 0 at the image's bottom (OpenGL's convention),
    // while the first row OpenGL takes is v = 0: upload the rows bottom first (into a new buffer:
    // the scene's images are shared).
    cv::Mat rows;
    cv::flip(image, rows, 0);
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, rows.cols, rows.rows, 0, GL_RGB, GL_UNSIGNED_BYTE, rows.ptr());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    g.textures.push_back(texture);
  }

  target(0);
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    fail("OpenGL error ", error, " while uploading the scene ", scene.file.string());
}

Renderer::~Renderer() {
  context_.make_current();
  Gl& g = *gl_;
  for (const RenderTarget& t : g.targets) {
    glDeleteFramebuffers(1, &t.fbo);
    glDeleteRenderbuffers(1, &t.color_rb);
    glDeleteRenderbuffers(1, &t.depth_rb);
  }
  if (!g.textures.empty()) glDeleteTextures(static_cast<GLsizei>(g.textures.size()), g.textures.data());
  glDeleteBuffers(1, &g.vbo);
  glDeleteBuffers(1, &g.ibo);
  glDeleteVertexArrays(1, &g.vao);
  glDeleteProgram(g.program);
}

unsigned Renderer::target(int slot) {
  Gl& g = *gl_;
  if (slot < 0) fail("renderer: slot ", slot, " is negative");
  while (static_cast<int>(g.targets.size()) <= slot) {
    RenderTarget t;
    glGenFramebuffers(1, &t.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glGenRenderbuffers(1, &t.color_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, t.color_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color_rb);
    glGenRenderbuffers(1, &t.depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, t.depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth_rb);
    g.targets.push_back(t);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      fail("OpenGL cannot make a ", width_, "x", height_, " framebuffer");
  }
  return g.targets[static_cast<std::size_t>(slot)].fbo;
}

void Renderer::render(const CameraPose& pose, std::uint8_t* rgb, float* depth) {
  draw(pose, 0);
  read(0, rgb, depth);
}

void Renderer::draw(const CameraPose& pose, int slot) {
  Gl& g = *gl_;
  context_.make_current();
  const unsigned fbo = target(slot);
  // View: the camera looks along `forward`; right = forward x up in a right-handed world.
  const Eigen::Vector3f eye(static_cast<float>(pose.position.x()), g.floor_height + eye_height_,
                            static_cast<float>(pose.position.y()));
  // Pitch tilts `forward` towards the world's up; `up` stays perpendicular to it.
  const float level = std::cos(pitch_rad_);
  const Eigen::Vector3f forward(static_cast<float>(-std::sin(pose.yaw_rad)) * level, std::sin(pitch_rad_),
                                static_cast<float>(std::cos(pose.yaw_rad)) * level);
  const Eigen::Vector3f right = forward.cross(Eigen::Vector3f::UnitY()).normalized();
  const Eigen::Vector3f up = right.cross(forward);
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.row(0) << right.transpose(), -right.dot(eye);
  view.row(1) << up.transpose(), -up.dot(eye);
  view.row(2) << -forward.transpose(), forward.dot(eye);
  const float f = 1.0f / std::tan(fov_rad_ / 2);
  const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
  Eigen::Matrix4f projection = Eigen::Matrix4f::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = -f;  // flipped so that framebuffer row 0 is the top of the image
  projection(2, 2) = (kFarPlane + kNearPlane) / (kNearPlane - kFarPlane);
  projection(2, 3) = 2 * kFarPlane * kNearPlane / (kNearPlane - kFarPlane);
  projection(3, 2) = -1;
  const Eigen::Matrix4f view_projection = projection * view;

  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, width_, height_);
  glEnable(GL_DEPTH_TEST);
  // The draw list backwards with LEQUAL gives the pixels of the list in order with LESS: the
  // nearest surface, and where surfaces lie at the same depth the one earlier in the list (it
  // now comes later, and LEQUAL lets it through). But a room's floor, walls and ceiling, first in
  // the list of the rooms hernav writes, are drawn last, so where furniture hides them their
  // fragments fail the depth test before they are shaded: a fifth fewer shaded on the living
  // room at 256². The one difference: a surface within the depth buffer's last step before the
  // far plane (about a centimetre at 100 m) is drawn over the clear colour.
  glDepthFunc(GL_LEQUAL);
  if (g.cull) {
    // The projection flips y, which turns counter-clockwise front faces clockwise on screen.
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CW);
    glCullFace(GL_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
  glClearColor(0.55f, 0.6f, 0.65f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(g.program);
  glUniformMatrix4fv(g.u_view_projection, 1, GL_FALSE, view_projection.data());
  glUniform3f(g.u_light, g.light_direction.x(), g.light_direction.y(), g.light_direction.z());
  glUniform1f(g.u_ambient, g.ambient);
  glUniform1i(g.u_map, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(g.vao);
  // Parts wholly out of view are left out: seven in ten of the living room's triangles on random
  // poses, whose vertices llvmpipe would shade and bin on this thread. Parts next to each other
  // in the buffer go as one range.
  g.triangles_drawn = 0;
  for (const auto& draw : g.draws) {
    g.counts.clear();
    g.starts.clear();
    std::size_t next = 0;  // where the last range ends
    for (const Gl::PartRange& part : draw.parts) {
      if (outside_view(part.box, view_projection)) continue;
      if (!g.counts.empty() && part.offset == next) {
        g.counts.back() += part.count;
      } else {
        g.counts.push_back(part.count);
        g.starts.push_back(reinterpret_cast<const void*>(part.offset));
      }
      next = part.offset + static_cast<std::size_t>(part.count) * sizeof(std::uint32_t);
      g.triangles_drawn += static_cast<std::size_t>(part.count) / 3;
    }
    if (g.counts.empty()) continue;
    glBindTexture(GL_TEXTURE_2D, g.textures[draw.texture]);
    glMultiDrawElements(GL_TRIANGLES, g.counts.data(), GL_UNSIGNED_INT, g.starts.data(),
                        static_cast<GLsizei>(g.counts.size()));
  }
}

std::size_t Renderer::triangle_count() const { return gl_->triangles; }
std::size_t Renderer::triangles_drawn() const { return gl_->triangles_drawn; }

void Renderer::read(int slot, std::uint8_t* rgb, float* depth) {
  Gl& g = *gl_;
  context_.make_current();
  if (slot < 0 || slot >= static_cast<int>(g.targets.size())) fail("renderer: slot ", slot, " was never drawn");
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.targets[static_cast<std::size_t>(slot)].fbo);
  // RGBA is the framebuffer's own layout, so the read is a plain copy; dropping alpha here is
  // cheaper than the driver's RGB conversion.
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, g.rgba.data());
  // OpenCV's conversion is vectorised (a byte-by-byte loop cost ~5 % of a 256² frame).
  cv::cvtColor(cv::Mat(height_, width_, CV_8UC4, g.rgba.data()), cv::Mat(height_, width_, CV_8UC3, rgb),
               cv::COLOR_RGBA2RGB);
  if (depth) {
    glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    // Window depth in [0, 1] back to metres along the view axis.
    const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    for (std::size_t i = 0; i < n; ++i) {
      const float z = 2.0f * depth[i] - 1.0f;
      depth[i] = 2.0f * kNearPlane * kFarPlane / (kFarPlane + kNearPlane - z * (kFarPlane - kNearPlane));
    }
  }
}

Frame Renderer::render(const CameraPose& pose) {
  Frame frame;
  frame.width = width_;
  frame.height = height_;
  frame.rgb.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3);
  if (want_depth_) frame.depth.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  render(pose, frame.rgb.data(), want_depth_ ? frame.depth.data() : nullptr);
  return frame;
}

}  // namespace hernav::sim
