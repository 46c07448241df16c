#include "procedural_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hernav::scenegen {
namespace {
using V3 = std::array<double, 3>;
std::array<float, 3> to_float(const V3& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}  // namespace

Model::Batch& Model::batch(const Material& material) {
  for (auto& b : batches_)
    if (b.material.name == material.name) return b;
  batches_.push_back(Batch{material, {}, {}, {}, {}});
  return batches_.back();
}

void Model::quad(Batch& b, const std::array<V3, 4>& corners, const V3& normal,
                 const std::array<std::array<double, 2>, 4>& uvs) {
  const auto first = static_cast<std::uint32_t>(b.positions.size());
  for (int i = 0; i < 4; ++i) {
    b.positions.push_back(to_float(corners[i]));
    b.normals.push_back(to_float(normal));
    b.uvs.push_back({static_cast<float>(uvs[i][0]), static_cast<float>(uvs[i][1])});
  }
  for (const std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) b.indices.push_back(first + i);
}

void Model::box(const Material& material, const Box3& bx, Uv uv) {
  Batch& b = batch(material);
  const V3 lo{bx.x0, bx.y0, bx.z0}, hi{bx.x1, bx.y1, bx.z1};
  // Each face: its normal and two tangents t1, t2 with t1 x t2 = normal, so corners taken
  // (-,-) (+,-) (+,+) (-,+) along (t1, t2) run counter-clockwise seen from outside.
  struct Face {
    int axis;
    int sign;
    V3 t1, t2;
  };
  static const Face faces[6] = {
      {0, +1, {0, 0, -1}, {0, 1, 0}}, {0, -1, {0, 0, 1}, {0, 1, 0}}, {1, +1, {1, 0, 0}, {0, 0, -1}},
      {1, -1, {1, 0, 0}, {0, 0, 1}},  {2, +1, {1, 0, 0}, {0, 1, 0}}, {2, -1, {-1, 0, 0}, {0, 1, 0}},
  };
  for (const Face& f : faces) {
    // Nobody sees the underside of what stands on the floor: leave it out (smaller files).
    if (f.axis == 1 && f.sign < 0 && std::fabs(bx.y0) < 1e-9) continue;
    V3 normal{0, 0, 0};
    normal[f.axis] = f.sign;
    std::array<V3, 4> corners;
    std::array<std::array<double, 2>, 4> uvs;
    static const int steps[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int c = 0; c < 4; ++c) {
      V3 p{};
      p[f.axis] = f.sign > 0 ? hi[f.axis] : lo[f.axis];
      for (int t = 0; t < 2; ++t) {
        const V3& tangent = t == 0 ? f.t1 : f.t2;
        for (int a = 0; a < 3; ++a) {
          if (tangent[a] == 0) continue;
          const bool high = (steps[c][t] == 1) == (tangent[a] > 0);
          p[a] = high ? hi[a] : lo[a];
        }
      }
      corners[c] = p;
      if (uv == Uv::fit)
        uvs[c] = {static_cast<double>(steps[c][0]), static_cast<double>(steps[c][1])};
      else
        uvs[c] = {dot(p, f.t1), dot(p, f.t2)};
    }
    quad(b, corners, normal, uvs);
  }
  parts_.push_back(bx);
}

void Model::cylinder(const Material& material, double cx, double cz, double y0, double y1, double r_bottom,
                     double r_top, int segments) {
  Batch& b = batch(material);
  const double h = y1 - y0;
  const double r_mid = 0.5 * (r_bottom + r_top);
  // Angles run so that z = -r sin(a): then (k, k+1, top k+1, top k) is counter-clockwise outside.
  auto ring = [&](int k, double r, double y) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    return V3{cx + r * std::cos(a), y, cz - r * std::sin(a)};
  };
  for (int k = 0; k < segments; ++k) {
    const auto first = static_cast<std::uint32_t>(b.positions.size());
    for (const int kk : {k, k + 1}) {
      const double a = 2.0 * std::numbers::pi * kk / segments;
      V3 n{h * std::cos(a), r_bottom - r_top, -h * std::sin(a)};
      const double len = std::sqrt(dot(n, n));
      for (double& c : n) c /= len;
      for (const bool top : {false, true}) {
        b.positions.push_back(to_float(ring(kk, top ? r_top : r_bottom, top ? y1 : y0)));
        b.normals.push_back(to_float(n));
        b.uvs.push_back({static_cast<float>(a * r_mid), static_cast<float>(top ? y1 : y0)});
      }
    }
    // first: k bottom, +1: k top, +2: k+1 bottom, +3: k+1 top. A cone's point makes one of the
    // two triangles empty: leave it out.
    if (r_bottom > 0) b.indices.insert(b.indices.end(), {first, first + 2, first + 3});
    if (r_top > 0) b.indices.insert(b.indices.end(), {first, first + 3, first + 1});
  }
  auto cap = [&](double r, double y, bool up) {
    if (r <= 0) return;
    const auto centre = static_cast<std::uint32_t>(b.positions.size());
    const std::array<float, 3> n{0.0f, up ? 1.0f : -1.0f, 0.0f};
    b.positions.push_back(to_float(V3{cx, y, cz}));
    b.normals.push_back(n);
    b.uvs.push_back({static_cast<float>(cx), static_cast<float>(-cz)});
    for (int k = 0; k <= segments; ++k) {
      const V3 p = ring(k, r, y);
      b.positions.push_back(to_float(p));
      b.normals.push_back(n);
      b.uvs.push_back({static_cast<float>(p[0]), static_cast<float>(-p[2])});
    }
    for (int k = 0; k < segments; ++k) {
      const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(k), c = a + 1;
      if (up) {
        b.indices.insert(b.indices.end(), {centre, a, c});
      } else {
        b.indices.insert(b.indices.end(), {centre, c, a});
      }
    }
  };
  cap(r_top, y1, true);
  cap(r_bottom, y0, false);
  const double r = std::max(r_bottom, r_top);
  parts_.push_back(Box3{cx - r, y0, cz - r, cx + r, y1, cz + r});
}

Box3 Model::bounds() const {
  Box3 out;
  bounds_below(1e30, out);
  return out;
}

bool Model::bounds_below(double height, Box3& out) const {
  bool any = false;
  for (const Box3& p : parts_) {
    if (p.y0 >= height) continue;
    if (!any) {
      out = p;
      any = true;
      continue;
    }
    out.x0 = std::min(out.x0, p.x0), out.y0 = std::min(out.y0, p.y0), out.z0 = std::min(out.z0, p.z0);
    out.x1 = std::max(out.x1, p.x1), out.y1 = std::max(out.y1, p.y1), out.z1 = std::max(out.z1, p.z1);
  }
  return any;
}

void Model::recentre_xz() {
  const Box3 b = bounds();
  const double cx = 0.5 * (b.x0 + b.x1), cz = 0.5 * (b.z0 + b.z1);
  for (auto& batch : batches_)
    for (auto& p : batch.positions) {
      p[0] = static_cast<float>(p[0] - cx);
      p[2] = static_cast<float>(p[2] - cz);
    }
  for (Box3& p : parts_) p.x0 -= cx, p.x1 -= cx, p.z0 -= cz, p.z1 -= cz;
}

std::size_t Model::triangle_count() const {
  std::size_t n = 0;
  for (const auto& b : batches_) n += b.indices.size() / 3;
  return n;
}

}  // namespace hernav::scenegen
