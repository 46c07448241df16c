#include "furniture.hpp"

#include <algorithm>
#include <cmath>

namespace hernav::scenegen {
namespace {

Box3 B(double x0, double y0, double z0, double x1, double y1, double z1) { return {x0, y0, z0, x1, y1, z1}; }
// A box centred on the y axis.
Box3 C(double w, double d, double y0, double y1) { return {-w / 2, y0, -d / 2, w / 2, y1, d / 2}; }

const Material& pick(Rng& rng, const Material& a, const Material& b) { return rng.chance(0.5) ? a : b; }

// Four square legs under a w x d top, set in by `inset`.
void legs(Model& m, const Material& mat, double w, double d, double height, double thick, double inset) {
  for (const double sx : {-1.0, 1.0})
    for (const double sz : {-1.0, 1.0}) {
      const double cx = sx * (w / 2 - inset - thick / 2), cz = sz * (d / 2 - inset - thick / 2);
      m.box(mat, B(cx - thick / 2, 0, cz - thick / 2, cx + thick / 2, height, cz + thick / 2));
    }
}

// Door or drawer fronts across the front face (z = front) of a cabinet, with handles.
void fronts(Model& m, const Palette& p, double x0, double x1, double y0, double y1, double front, int columns,
            bool knobs) {
  const double gap = 0.006, w = (x1 - x0) / columns;
  for (int c = 0; c < columns; ++c) {
    const double a = x0 + c * w + gap, b = x0 + (c + 1) * w - gap;
    m.box(p.cabinet, B(a, y0 + gap, front, b, y1 - gap, front + 0.018));
    const bool left_side = columns > 1 && c % 2 == 0;
    if (knobs) {
      const double cx = 0.5 * (a + b), cy = y1 - std::min(0.06, 0.3 * (y1 - y0));
      m.box(p.metal, B(cx - 0.05, cy - 0.008, front + 0.018, cx + 0.05, cy + 0.008, front + 0.04));
    } else {
      const double hx = left_side ? b - 0.04 : a + 0.04, hy = y1 - 0.08;
      m.box(p.metal, B(hx - 0.008, std::max(y0 + 0.02, hy - 0.12), front + 0.018, hx + 0.008, hy, front + 0.04));
    }
  }
}

}  // namespace

double mm5(double v) { return std::round(v / 0.005) * 0.005; }
double draw(Rng& rng, double lo, double hi) { return mm5(rng.uniform(lo, hi)); }

// ---- Shell -------------------------------------------------------------------------------------

Model floor_slab(double width, double depth, const Material& m) {
  Model out("floor");
  out.box(m, B(-width / 2, -0.05, -depth / 2, width / 2, 0.0, depth / 2));
  return out;
}

Model ceiling_slab(double width, double depth, double height, const Material& m) {
  Model out("ceiling");
  out.box(m, B(-width / 2, height, -depth / 2, width / 2, height + 0.05, depth / 2));
  return out;
}

Model wall_slab(int wall, double width, double depth, double height, const Material& m, const Material& skirting) {
  Model out("wall_" + std::to_string(wall));
  const double t = 0.12, hw = width / 2, hd = depth / 2, sk = 0.08, sd = 0.015;
  switch (wall) {
    case 0:
      out.box(m, B(-hw - t, 0, -hd - t, hw + t, height, -hd));
      out.box(skirting, B(-hw, 0, -hd, hw, sk, -hd + sd));
      break;
    case 1:
      out.box(m, B(hw, 0, -hd, hw + t, height, hd));
      out.box(skirting, B(hw - sd, 0, -hd, hw, sk, hd));
      break;
    case 2:
      out.box(m, B(-hw - t, 0, hd, hw + t, height, hd + t));
      out.box(skirting, B(-hw, 0, hd - sd, hw, sk, hd));
      break;
    default:
      out.box(m, B(-hw - t, 0, -hd, -hw, height, hd));
      out.box(skirting, B(-hw, 0, -hd, -hw + sd, sk, hd));
      break;
  }
  return out;
}

// ---- Living room --------------------------------------------------------------------------------

namespace {
Model seating(Rng& rng, const Palette& p, const char* kind, double w, int cushions) {
  Model m(kind);
  const double d = draw(rng, 0.82, 0.95), seat = draw(rng, 0.4, 0.46), back = draw(rng, 0.78, 0.92);
  const double arm_w = draw(rng, 0.12, 0.2), arm_h = draw(rng, 0.55, 0.66), leg = 0.08, back_d = 0.18;
  legs(m, p.wood_dark, w, d, leg, 0.05, 0.03);
  m.box(p.fabric, B(-w / 2 + arm_w, leg, -d / 2, w / 2 - arm_w, seat - 0.1, d / 2));
  m.box(p.fabric, B(-w / 2 + arm_w, leg, -d / 2, w / 2 - arm_w, back, -d / 2 + back_d));
  for (const double s : {-1.0, 1.0}) {
    const double a = s < 0 ? -w / 2 : w / 2 - arm_w;
    m.box(p.fabric, B(a, leg, -d / 2, a + arm_w, arm_h, d / 2));
  }
  const double inner = w - 2 * arm_w, cw = inner / cushions;
  for (int i = 0; i < cushions; ++i) {
    const double a = -inner / 2 + i * cw + 0.005, b = a + cw - 0.01;
    m.box(p.fabric_alt, B(a, seat - 0.1, -d / 2 + back_d, b, seat, d / 2 - 0.01));
    m.box(p.fabric_alt, B(a, seat, -d / 2 + back_d, b, back - 0.06, -d / 2 + back_d + 0.14));
  }
  return m;
}
}  // namespace

Model sofa(Rng& rng, const Palette& p, double width) { return seating(rng, p, "sofa", width, width > 1.9 ? 3 : 2); }

Model armchair(Rng& rng, const Palette& p) { return seating(rng, p, "armchair", draw(rng, 0.78, 0.95), 1); }

Model table(Rng& rng, const Palette& p, const char* kind, double w, double d, double h) {
  Model m(kind);
  const double top = 0.035;
  const bool metal_legs = rng.chance(0.3);
  m.box(p.wood, C(w, d, h - top, h));
  legs(m, metal_legs ? p.metal : p.wood_dark, w, d, h - top, metal_legs ? 0.03 : 0.05, 0.04);
  // An apron under the top, or a low shelf for small tables.
  if (h < 0.5 && rng.chance(0.5))
    m.box(p.wood, C(w - 0.1, d - 0.1, 0.1, 0.12));
  else
    m.box(p.wood_dark, C(w - 0.1, d - 0.1, h - top - 0.07, h - top));
  return m;
}

Model tv_stand(Rng& rng, const Palette& p, double w) {
  Model m("tv_stand");
  const double d = 0.4, h = draw(rng, 0.42, 0.55), leg = 0.06;
  legs(m, p.wood_dark, w, d, leg, 0.04, 0.02);
  m.box(p.carcass, B(-w / 2, leg, -d / 2, w / 2, h - 0.03, d / 2 - 0.02));
  m.box(p.wood, B(-w / 2, h - 0.03, -d / 2, w / 2, h, d / 2));
  fronts(m, p, -w / 2, w / 2, leg, h - 0.03, d / 2 - 0.02, w > 1.3 ? 3 : 2, rng.chance(0.5));
  return m;
}

Model tv(Rng& rng, const Palette& p, double w, double base_y) {
  Model m("tv");
  const double h = mm5(w * 0.5625 + 0.03), lift = draw(rng, 0.06, 0.12);
  m.box(p.dark, C(0.3, 0.2, base_y, base_y + 0.02));
  m.box(p.dark, C(0.06, 0.04, base_y + 0.02, base_y + lift));
  m.box(p.dark, B(-w / 2, base_y + lift, -0.03, w / 2, base_y + lift + h, 0.03));
  m.box(p.screen, B(-w / 2 + 0.015, base_y + lift + 0.015, 0.03, w / 2 - 0.015, base_y + lift + h - 0.015, 0.034));
  return m;
}

Model bookshelf(Rng& rng, const Palette& p, double w) {
  Model m("bookshelf");
  const double d = draw(rng, 0.28, 0.35), h = draw(rng, 1.6, 2.0), t = 0.02, plinth = 0.06;
  const int shelves = 4 + static_cast<int>(rng.below(2));
  const Material& body = pick(rng, p.wood, p.carcass);
  m.box(body, B(-w / 2, 0, -d / 2, -w / 2 + t, h, d / 2));
  m.box(body, B(w / 2 - t, 0, -d / 2, w / 2, h, d / 2));
  m.box(body, B(-w / 2 + t, h - t, -d / 2, w / 2 - t, h, d / 2));
  m.box(body, B(-w / 2 + t, 0, -d / 2, w / 2 - t, plinth, d / 2));
  m.box(p.carcass, B(-w / 2 + t, plinth, -d / 2, w / 2 - t, h - t, -d / 2 + 0.01));
  const double gap = (h - t - plinth) / shelves;
  for (int s = 0; s < shelves; ++s) {
    const double y = plinth + s * gap;
    if (s > 0) m.box(body, B(-w / 2 + t, y - t / 2, -d / 2 + 0.01, w / 2 - t, y + t / 2, d / 2));
    // Rows of books (one box each, the spines drawn by the texture), a few odd books and gaps.
    double x = -w / 2 + t + 0.01;
    const double base = y + (s > 0 ? t / 2 : 0), end = w / 2 - t - 0.01;
    while (x < end - 0.03) {
      const double r = rng.uniform();
      if (r < 0.2) {
        x += draw(rng, 0.05, 0.2);
        continue;
      }
      const bool single = r < 0.4;
      const double bw = std::min(end - x, single ? draw(rng, 0.03, 0.06) : draw(rng, 0.15, 0.5));
      const double bh = std::min(gap - t - 0.02, draw(rng, 0.16, 0.3));
      const double bd = draw(rng, 0.14, std::min(0.24, d - 0.04));
      const Material& cover = single ? p.books[rng.below(p.books.size())] : p.spines;
      m.box(cover, B(x, base, -d / 2 + 0.02, x + bw, base + bh, -d / 2 + 0.02 + bd));
      x += bw + 0.003;
    }
  }
  return m;
}

Model sideboard(Rng& rng, const Palette& p, double w) {
  Model m("sideboard");
  const double d = draw(rng, 0.42, 0.48), h = draw(rng, 0.75, 0.86), leg = 0.1;
  legs(m, p.wood_dark, w, d, leg, 0.04, 0.03);
  m.box(p.carcass, B(-w / 2, leg, -d / 2, w / 2, h - 0.03, d / 2 - 0.02));
  m.box(p.wood, B(-w / 2, h - 0.03, -d / 2, w / 2, h, d / 2));
  const int columns = w > 1.3 ? 3 : 2;
  fronts(m, p, -w / 2, w / 2, h - 0.2, h - 0.03, d / 2 - 0.02, columns, true);
  fronts(m, p, -w / 2, w / 2, leg, h - 0.2, d / 2 - 0.02, columns, false);
  return m;
}

Model floor_lamp(Rng& rng, const Palette& p) {
  Model m("floor_lamp");
  const double h = draw(rng, 1.4, 1.7), r = draw(rng, 0.18, 0.25);
  m.cylinder(p.metal, 0, 0, 0, 0.03, 0.14, 0.14, 12);
  m.cylinder(p.metal, 0, 0, 0.03, h - 0.28, 0.012, 0.012, 6);
  m.cylinder(p.shade, 0, 0, h - 0.3, h, r, r * 0.7, 14);
  return m;
}

Model table_lamp(Rng& rng, const Palette& p, double y) {
  Model m("table_lamp");
  const double body = draw(rng, 0.18, 0.3), r = draw(rng, 0.11, 0.16);
  m.cylinder(p.metal, 0, 0, y, y + 0.025, 0.07, 0.07, 10);
  m.cylinder(pick(rng, p.ceramic, p.dark), 0, 0, y + 0.025, y + body, 0.055, 0.03, 10);
  m.cylinder(p.shade, 0, 0, y + body, y + body + 0.18, r, r * 0.7, 12);
  return m;
}

Model plant(Rng& rng, const Palette& p, double scale) {
  Model m("plant");
  const double r = draw(rng, 0.13, 0.19) * scale, h = draw(rng, 0.28, 0.42) * scale;
  m.cylinder(p.pot, 0, 0, 0, h, r, r * 1.2, 12);
  m.cylinder(p.soil, 0, 0, h, h + 0.01, r * 1.1, r * 1.1, 12);
  if (rng.chance(0.5)) {
    // A small tree: stacked cones.
    const double tall = draw(rng, 0.7, 1.3) * scale;
    m.cylinder(p.wood_dark, 0, 0, h, h + 0.25 * tall, 0.02, 0.015, 6);
    const int cones = 2 + static_cast<int>(rng.below(2));
    for (int c = 0; c < cones; ++c) {
      const double y0 = h + tall * (0.2 + 0.25 * c), y1 = y0 + tall * 0.45, cr = r * (2.0 - 0.4 * c);
      m.cylinder(c % 2 ? p.leaf_alt : p.leaf, 0, 0, y0, y1, cr, 0.0, 10);
    }
  } else {
    // A bush: a few leafy blocks.
    const int blobs = 3 + static_cast<int>(rng.below(3));
    for (int b = 0; b < blobs; ++b) {
      const double s = draw(rng, 0.2, 0.35) * scale, cx = rng.uniform(-r, r) * 0.5, cz = rng.uniform(-r, r) * 0.5;
      const double y0 = h + rng.uniform(0.0, 0.35) * scale;
      m.box(b % 2 ? p.leaf_alt : p.leaf, B(cx - s / 2, y0, cz - s / 2, cx + s / 2, y0 + s, cz + s / 2));
    }
  }
  return m;
}

Model rug(const char* kind, const Material& mat, double w, double d) {
  Model m(kind);
  m.box(mat, C(w, d, 0.0, 0.012));
  return m;
}

Model painting(Rng& rng, const Palette& p, const Material& canvas, double w, double h, double bottom) {
  Model m("painting");
  const double f = draw(rng, 0.02, 0.05);
  m.box(p.frame, B(-w / 2, bottom, -0.015, w / 2, bottom + h, 0.015));
  m.box(canvas, B(-w / 2 + f, bottom + f, 0.015, w / 2 - f, bottom + h - f, 0.02), Uv::fit);
  return m;
}

Model window(Rng& rng, const Palette& p, const Material& view, double w, double h, double sill) {
  Model m("window");
  const double f = 0.06;
  const Material& frame = pick(rng, p.ceramic, p.wood);
  m.box(view, B(-w / 2 + f, sill + f, -0.02, w / 2 - f, sill + h - f, -0.01), Uv::fit);
  m.box(frame, B(-w / 2, sill, -0.02, -w / 2 + f, sill + h, 0.03));
  m.box(frame, B(w / 2 - f, sill, -0.02, w / 2, sill + h, 0.03));
  m.box(frame, B(-w / 2 + f, sill, -0.02, w / 2 - f, sill + f, 0.03));
  m.box(frame, B(-w / 2 + f, sill + h - f, -0.02, w / 2 - f, sill + h, 0.03));
  if (w > 1.0) m.box(frame, B(-0.02, sill + f, -0.02, 0.02, sill + h - f, 0.02));  // mullion
  if (rng.chance(0.5)) m.box(frame, B(-w / 2 + f, sill + 0.62 * h - 0.02, -0.02, w / 2 - f, sill + 0.62 * h + 0.02, 0.02));
  m.box(frame, B(-w / 2 - 0.05, sill - 0.04, -0.02, w / 2 + 0.05, sill, 0.1));  // sill board
  return m;
}

Model door(Rng& rng, const Palette& p) {
  Model m("door");
  const double w = draw(rng, 0.8, 0.95), h = 2.05, c = 0.07;
  m.box(p.ceramic, B(-w / 2 - c, 0, -0.02, -w / 2, h + c, 0.03));
  m.box(p.ceramic, B(w / 2, 0, -0.02, w / 2 + c, h + c, 0.03));
  m.box(p.ceramic, B(-w / 2, h, -0.02, w / 2, h + c, 0.03));
  m.box(p.door, B(-w / 2, 0, -0.02, w / 2, h, 0.015));
  const double hx = rng.chance(0.5) ? w / 2 - 0.08 : -w / 2 + 0.08;
  m.box(p.metal, B(hx - 0.06, 1.0, 0.015, hx + 0.06, 1.025, 0.065));
  // Two panels drawn on the leaf.
  m.box(p.door, B(-w / 2 + 0.1, 1.15, 0.015, w / 2 - 0.1, h - 0.12, 0.025));
  m.box(p.door, B(-w / 2 + 0.1, 0.15, 0.015, w / 2 - 0.1, 0.9, 0.025));
  return m;
}

Model mirror(const Palette& p, double w, double h, double bottom) {
  Model m("mirror");
  m.box(p.frame, B(-w / 2, bottom, -0.01, w / 2, bottom + h, 0.015));
  m.box(p.mirror, B(-w / 2 + 0.025, bottom + 0.025, 0.015, w / 2 - 0.025, bottom + h - 0.025, 0.02));
  return m;
}

Model wall_shelf(Rng& rng, const Palette& p, double w, double y, bool books) {
  Model m("shelf");
  const double d = 0.22;
  m.box(p.wood, B(-w / 2, y - 0.025, -d / 2, w / 2, y, d / 2));
  for (const double s : {-1.0, 1.0}) m.box(p.metal, B(s * (w / 2 - 0.1) - 0.01, y - 0.15, -d / 2, s * (w / 2 - 0.1) + 0.01, y - 0.025, -d / 2 + 0.02));
  double x = -w / 2 + 0.05;
  while (x < w / 2 - 0.12) {
    if (!books || rng.chance(0.5)) {
      const double r = draw(rng, 0.03, 0.06), h = draw(rng, 0.08, 0.25);
      const Material& jar = p.books[rng.below(p.books.size())];
      m.cylinder(jar, x + r, 0.0, y, y + h, r, r * 0.85, 10);
      x += 2 * r + draw(rng, 0.03, 0.12);
    } else {
      const double bw = std::min(w / 2 - 0.05 - x, draw(rng, 0.12, 0.35)), bh = draw(rng, 0.16, 0.26);
      m.box(p.spines, B(x, y, -d / 2 + 0.02, x + bw, y + bh, d / 2 - 0.03));
      x += bw + draw(rng, 0.03, 0.12);
    }
  }
  return m;
}

Model ceiling_lamp(Rng& rng, const Palette& p, double ceiling) {
  Model m("ceiling_lamp");
  const double drop = draw(rng, 0.25, 0.6), r = draw(rng, 0.15, 0.3);
  m.cylinder(p.metal, 0, 0, ceiling - 0.02, ceiling, 0.06, 0.06, 8);
  m.cylinder(p.dark, 0, 0, ceiling - drop, ceiling - 0.02, 0.006, 0.006, 4);
  m.cylinder(p.shade, 0, 0, ceiling - drop - 0.2, ceiling - drop, r, r * 0.45, 14);
  return m;
}

// ---- Kitchen ------------------------------------------------------------------------------------

namespace {
constexpr double kBaseTop = 0.91, kBaseDepth = 0.62;
// A base cabinet 0.6 m deep with a worktop: shared by counters, sinks and islands.
void base_unit(Model& m, const Palette& p, double w, bool drawer, int doors, bool knobs) {
  const double d = kBaseDepth, back = -d / 2, face = d / 2 - 0.04;
  m.box(p.dark, B(-w / 2 + 0.01, 0, back, w / 2 - 0.01, 0.1, face - 0.05));  // recessed plinth
  m.box(p.carcass, B(-w / 2, 0.1, back, w / 2, kBaseTop - 0.04, face));
  const double split = drawer ? kBaseTop - 0.2 : kBaseTop - 0.04;
  if (drawer) fronts(m, p, -w / 2, w / 2, split, kBaseTop - 0.04, face, 1, true);
  if (doors > 0) fronts(m, p, -w / 2, w / 2, 0.1, split, face, doors, knobs);
  m.box(p.counter_top, B(-w / 2, kBaseTop - 0.04, back, w / 2, kBaseTop, d / 2));
}
}  // namespace

Model counter(Rng& rng, const Palette& p, double w) {
  Model m("counter");
  const bool drawer = rng.chance(0.6);
  base_unit(m, p, w, drawer, w > 0.55 ? 2 : 1, rng.chance(0.3));
  if (rng.chance(0.35)) {
    // Something on the worktop: a canister or a chopping board.
    const double x = rng.uniform(-w / 2 + 0.12, w / 2 - 0.12);
    if (rng.chance(0.5)) {
      const Material& jar = pick(rng, p.metal, p.ceramic);
      m.cylinder(jar, x, -0.12, kBaseTop, kBaseTop + draw(rng, 0.12, 0.25), 0.06, 0.06, 10);
    } else {
      m.box(p.wood, B(x - 0.1, kBaseTop, -0.28, x + 0.1, kBaseTop + 0.3, -0.26));
    }
  }
  return m;
}

Model sink_unit(Rng& rng, const Palette& p, double w) {
  Model m("sink_unit");
  base_unit(m, p, w, false, 2, rng.chance(0.3));
  m.box(p.metal, B(-w / 2 + 0.08, kBaseTop, -0.2, w / 2 - 0.08, kBaseTop + 0.006, 0.2));
  m.box(p.dark, B(-w / 2 + 0.12, kBaseTop + 0.006, -0.16, w / 2 - 0.12, kBaseTop + 0.008, 0.16));
  m.cylinder(p.metal, 0, -0.25, kBaseTop, kBaseTop + 0.3, 0.022, 0.018, 8);
  m.box(p.metal, B(-0.015, kBaseTop + 0.27, -0.25, 0.015, kBaseTop + 0.3, -0.08));
  return m;
}

Model dishwasher(const Palette& p, double w) {
  Model m("dishwasher");
  const double d = kBaseDepth, face = d / 2 - 0.04;
  m.box(p.dark, B(-w / 2 + 0.01, 0, -d / 2, w / 2 - 0.01, 0.1, face - 0.05));
  m.box(p.appliance, B(-w / 2, 0.1, -d / 2, w / 2, kBaseTop - 0.04, face + 0.02));
  m.box(p.dark, B(-w / 2 + 0.01, kBaseTop - 0.13, face + 0.02, w / 2 - 0.01, kBaseTop - 0.05, face + 0.025));
  m.box(p.metal, B(-w / 2 + 0.08, kBaseTop - 0.17, face + 0.02, w / 2 - 0.08, kBaseTop - 0.15, face + 0.05));
  m.box(p.counter_top, B(-w / 2, kBaseTop - 0.04, -d / 2, w / 2, kBaseTop, d / 2));
  return m;
}

Model stove(Rng& rng, const Palette& p, double w) {
  Model m("stove");
  const double d = kBaseDepth, face = d / 2 - 0.04;
  m.box(p.appliance, B(-w / 2, 0, -d / 2, w / 2, kBaseTop - 0.02, face));
  m.box(p.dark, B(-w / 2 + 0.04, 0.14, face, w / 2 - 0.04, 0.66, face + 0.02));  // oven door
  m.box(p.screen, B(-w / 2 + 0.12, 0.3, face + 0.02, w / 2 - 0.12, 0.56, face + 0.022));
  m.box(p.metal, B(-w / 2 + 0.08, 0.68, face + 0.02, w / 2 - 0.08, 0.7, face + 0.05));
  m.box(p.dark, B(-w / 2 + 0.02, 0.76, face, w / 2 - 0.02, 0.86, face + 0.015));
  for (int k = 0; k < 4; ++k) {
    const double x = -w / 2 + (k + 0.5) * w / 4;
    m.box(p.metal, B(x - 0.02, 0.79, face + 0.015, x + 0.02, 0.83, face + 0.04));
  }
  m.box(p.dark, B(-w / 2, kBaseTop - 0.02, -d / 2, w / 2, kBaseTop, d / 2));
  const bool gas = rng.chance(0.5);
  for (const double sx : {-1.0, 1.0})
    for (const double sz : {-1.0, 1.0})
      m.cylinder(gas ? p.metal : p.screen, sx * w / 4.5, sz * 0.14, kBaseTop, kBaseTop + (gas ? 0.02 : 0.003),
                 draw(rng, 0.06, 0.09), 0.06, 12);
  return m;
}

Model fridge(Rng& rng, const Palette& p, double w) {
  Model m("fridge");
  const double h = draw(rng, 1.75, 1.95), d = 0.66, split = draw(rng, 0.55, 0.75);
  m.box(p.appliance, B(-w / 2, 0, -d / 2, w / 2, h, d / 2 - 0.04));
  m.box(p.appliance, B(-w / 2 + 0.005, 0.02, d / 2 - 0.04, w / 2 - 0.005, split - 0.005, d / 2));
  m.box(p.appliance, B(-w / 2 + 0.005, split + 0.005, d / 2 - 0.04, w / 2 - 0.005, h - 0.01, d / 2));
  m.box(p.dark, B(-w / 2 + 0.005, split - 0.005, d / 2 - 0.04, w / 2 - 0.005, split + 0.005, d / 2 - 0.01));
  const double hx = w / 2 - 0.06;
  m.box(p.metal, B(hx - 0.012, split - 0.35, d / 2, hx + 0.012, split - 0.05, d / 2 + 0.04));
  m.box(p.metal, B(hx - 0.012, split + 0.08, d / 2, hx + 0.012, split + 0.5, d / 2 + 0.04));
  return m;
}

Model upper_cabinet(Rng& rng, const Palette& p, double w, double bottom) {
  Model m("upper_cabinet");
  const double d = 0.34, h = draw(rng, 0.6, 0.72);
  m.box(p.carcass, B(-w / 2, bottom, -d / 2, w / 2, bottom + h, d / 2 - 0.02));
  fronts(m, p, -w / 2, w / 2, bottom, bottom + h, d / 2 - 0.02, w > 0.55 ? 2 : 1, false);
  return m;
}

Model range_hood(const Palette& p, double w) {
  Model m("range_hood");
  m.box(p.metal, B(-w / 2, 1.55, -0.25, w / 2, 1.65, 0.25));
  m.box(p.metal, B(-0.15, 1.65, -0.25, 0.15, 2.2, 0.0));
  return m;
}

Model island(Rng& rng, const Palette& p, double w, double d) {
  Model m("island");
  const double overhang = 0.25;
  m.box(p.dark, B(-w / 2 + 0.05, 0, -d / 2 + 0.05, w / 2 - 0.05, 0.1, d / 2 - overhang - 0.02));
  m.box(p.carcass, B(-w / 2 + 0.02, 0.1, -d / 2 + 0.02, w / 2 - 0.02, kBaseTop - 0.04, d / 2 - overhang));
  // Doors face -z (the worker's side); the stools sit under the overhang on +z.
  const int doors = static_cast<int>(std::max(1.0, std::floor(w / 0.5)));
  const double gap = 0.006, dw = (w - 0.04) / doors;
  for (int k = 0; k < doors; ++k) {
    const double a = -w / 2 + 0.02 + k * dw + gap, b = a + dw - 2 * gap;
    m.box(p.cabinet, B(a, 0.11, -d / 2 + 0.002, b, kBaseTop - 0.05, -d / 2 + 0.02));
    m.box(p.metal, B(0.5 * (a + b) - 0.05, kBaseTop - 0.12, -d / 2 - 0.02, 0.5 * (a + b) + 0.05, kBaseTop - 0.1, -d / 2 + 0.002));
  }
  m.box(p.counter_top, C(w, d, kBaseTop - 0.04, kBaseTop));
  if (rng.chance(0.5)) m.cylinder(p.ceramic, rng.uniform(-w / 3, w / 3), 0, kBaseTop, kBaseTop + 0.08, 0.14, 0.16, 12);
  return m;
}

Model stool(Rng& rng, const Palette& p) {
  Model m("stool");
  const double h = draw(rng, 0.6, 0.7), r = draw(rng, 0.15, 0.19);
  m.cylinder(p.metal, 0, 0, 0, 0.02, r, r, 12);
  m.cylinder(p.metal, 0, 0, 0.02, h - 0.04, 0.025, 0.025, 6);
  m.cylinder(pick(rng, p.wood, p.fabric), 0, 0, h - 0.04, h, r, r, 12);
  return m;
}

Model chair(Rng& rng, const Palette& p) {
  Model m("chair");
  const double w = draw(rng, 0.42, 0.48), d = draw(rng, 0.42, 0.48), seat = draw(rng, 0.43, 0.47),
               back = draw(rng, 0.82, 0.95), t = 0.035;
  const bool metal = rng.chance(0.3);
  const Material& frame = metal ? p.metal : p.wood_dark;
  legs(m, frame, w, d, seat - 0.04, t, 0.0);
  m.box(rng.chance(0.4) ? p.fabric : p.wood, C(w, d, seat - 0.04, seat));
  for (const double sx : {-1.0, 1.0})
    m.box(frame, B(sx * (w / 2 - t / 2) - t / 2, seat, -d / 2, sx * (w / 2 - t / 2) + t / 2, back, -d / 2 + t));
  m.box(p.wood, B(-w / 2 + t, back - 0.2, -d / 2, w / 2 - t, back - 0.02, -d / 2 + 0.025));
  return m;
}

Model trash_bin(Rng& rng, const Palette& p) {
  Model m("trash_bin");
  const double r = draw(rng, 0.13, 0.17), h = draw(rng, 0.42, 0.62);
  const Material& body = pick(rng, p.metal, p.appliance);
  m.cylinder(body, 0, 0, 0, h, r * 0.92, r, 14);
  m.cylinder(p.dark, 0, 0, h, h + 0.03, r, r * 0.9, 14);
  return m;
}

Model pantry(Rng& rng, const Palette& p, double w) {
  Model m("pantry");
  const double d = 0.6, h = draw(rng, 1.95, 2.15);
  m.box(p.dark, B(-w / 2 + 0.01, 0, -d / 2, w / 2 - 0.01, 0.1, d / 2 - 0.08));
  m.box(p.carcass, B(-w / 2, 0.1, -d / 2, w / 2, h, d / 2 - 0.02));
  fronts(m, p, -w / 2, w / 2, 0.1, h, d / 2 - 0.02, w > 0.55 ? 2 : 1, false);
  return m;
}

// ---- Bedroom ------------------------------------------------------------------------------------

Model bed(Rng& rng, const Palette& p, double w, double l) {
  Model m("bed");
  const double frame_top = draw(rng, 0.28, 0.34), mattress = frame_top + draw(rng, 0.18, 0.24);
  const double head_h = draw(rng, 0.9, 1.2), head_d = 0.07;
  const Material& head = pick(rng, p.wood, p.fabric);
  m.box(head, B(-w / 2 - 0.03, 0, -l / 2, w / 2 + 0.03, head_h, -l / 2 + head_d));
  legs(m, p.wood_dark, w, l - head_d, 0.1, 0.06, 0.02);
  m.box(p.wood, B(-w / 2, 0.1, -l / 2 + head_d, w / 2, frame_top, l / 2));
  m.box(p.linen, B(-w / 2 + 0.02, frame_top, -l / 2 + head_d + 0.01, w / 2 - 0.02, mattress, l / 2 - 0.02));
  // The blanket covers the lower two thirds and hangs over the sides.
  m.box(p.fabric_alt, B(-w / 2 - 0.01, frame_top + 0.03, -l / 2 + 0.6, w / 2 + 0.01, mattress + 0.03, l / 2 + 0.01));
  const int pillows = w > 1.2 ? 2 : 1;
  const double pw = (w - 0.1) / pillows;
  for (int k = 0; k < pillows; ++k) {
    const double a = -w / 2 + 0.05 + k * pw + 0.02;
    m.box(p.linen, B(a, mattress, -l / 2 + head_d + 0.05, a + pw - 0.04, mattress + 0.12, -l / 2 + head_d + 0.42));
  }
  return m;
}

Model nightstand(Rng& rng, const Palette& p) {
  Model m("nightstand");
  const double w = draw(rng, 0.4, 0.5), d = draw(rng, 0.35, 0.42), h = draw(rng, 0.5, 0.6);
  legs(m, p.wood_dark, w, d, 0.08, 0.04, 0.01);
  m.box(p.wood, B(-w / 2, 0.08, -d / 2, w / 2, h, d / 2 - 0.02));
  const int drawers = 1 + static_cast<int>(rng.below(2));
  const double dh = (h - 0.1) / drawers;
  for (int k = 0; k < drawers; ++k) fronts(m, p, -w / 2, w / 2, 0.09 + k * dh, 0.09 + (k + 1) * dh, d / 2 - 0.02, 1, true);
  return m;
}

Model wardrobe(Rng& rng, const Palette& p, double w) {
  Model m("wardrobe");
  const double d = draw(rng, 0.56, 0.62), h = draw(rng, 1.95, 2.2);
  m.box(p.dark, B(-w / 2 + 0.01, 0, -d / 2, w / 2 - 0.01, 0.08, d / 2 - 0.06));
  const Material& body = pick(rng, p.wood, p.carcass);
  m.box(body, B(-w / 2, 0.08, -d / 2, w / 2, h, d / 2 - 0.02));
  const int doors = std::max(2, static_cast<int>(std::round(w / 0.5)));
  fronts(m, p, -w / 2, w / 2, 0.08, h - 0.02, d / 2 - 0.02, doors, false);
  return m;
}

Model desk(Rng& rng, const Palette& p, double w, double d) {
  Model m("desk");
  const double h = draw(rng, 0.72, 0.76), top = 0.03, ped = draw(rng, 0.38, 0.45);
  m.box(p.wood, C(w, d, h - top, h));
  const bool left = rng.chance(0.5);
  // A drawer pedestal on one side, two legs on the other.
  const double px0 = left ? -w / 2 : w / 2 - ped, px1 = px0 + ped;
  m.box(p.carcass, B(px0, 0, -d / 2, px1, h - top, d / 2 - 0.02));
  for (int k = 0; k < 3; ++k) {
    const double y0 = 0.02 + k * (h - top - 0.02) / 3;
    fronts(m, p, px0, px1, y0, y0 + (h - top - 0.02) / 3, d / 2 - 0.02, 1, true);
  }
  const double lx = left ? w / 2 - 0.05 : -w / 2 + 0.05;
  for (const double z : {-d / 2 + 0.05, d / 2 - 0.05})
    m.box(p.wood_dark, B(lx - 0.025, 0, z - 0.025, lx + 0.025, h - top, z + 0.025));
  m.box(p.wood, B(-w / 2 + 0.02, h - 0.35, -d / 2 + 0.01, w / 2 - 0.02, h - top, -d / 2 + 0.03));
  // A monitor or a laptop, and a few books.
  if (rng.chance(0.6)) {
    const double sw = draw(rng, 0.45, 0.6);
    m.box(p.dark, B(-0.1, h, -d / 2 + 0.08, 0.1, h + 0.015, -d / 2 + 0.22));
    m.box(p.dark, B(-0.025, h, -d / 2 + 0.1, 0.025, h + 0.12, -d / 2 + 0.13));
    m.box(p.dark, B(-sw / 2, h + 0.1, -d / 2 + 0.1, sw / 2, h + 0.1 + sw * 0.6, -d / 2 + 0.13));
    m.box(p.screen, B(-sw / 2 + 0.01, h + 0.11, -d / 2 + 0.13, sw / 2 - 0.01, h + 0.09 + sw * 0.6, -d / 2 + 0.132));
  } else {
    m.box(p.metal, B(-0.17, h, -0.05, 0.17, h + 0.02, 0.19));
  }
  double y = h;
  const double bx = left ? w / 2 - 0.3 : -w / 2 + 0.1;
  const int stack = 1 + static_cast<int>(rng.below(3));
  for (int k = 0; k < stack; ++k) {
    const double bh = draw(rng, 0.02, 0.05);
    m.box(p.books[rng.below(p.books.size())], B(bx, y, -d / 2 + 0.05, bx + 0.2, y + bh, -d / 2 + 0.3));
    y += bh;
  }
  return m;
}

Model dresser(Rng& rng, const Palette& p, double w) {
  Model m("dresser");
  const double d = draw(rng, 0.44, 0.5), h = draw(rng, 0.78, 0.95);
  legs(m, p.wood_dark, w, d, 0.08, 0.05, 0.02);
  m.box(p.wood, B(-w / 2, 0.08, -d / 2, w / 2, h, d / 2 - 0.02));
  const int rows = 3 + static_cast<int>(rng.below(2)), columns = w > 1.0 ? 2 : 1;
  const double rh = (h - 0.12) / rows;
  for (int r = 0; r < rows; ++r)
    fronts(m, p, -w / 2 + 0.02, w / 2 - 0.02, 0.09 + r * rh, 0.09 + (r + 1) * rh, d / 2 - 0.02, r == rows - 1 ? columns : 1, true);
  return m;
}

Model laundry_basket(Rng& rng, const Palette& p) {
  Model m("laundry_basket");
  const double r = draw(rng, 0.17, 0.22), h = draw(rng, 0.45, 0.6);
  m.cylinder(p.wood, 0, 0, 0, h, r * 0.9, r, 14);
  m.cylinder(p.towel, 0, 0, h, h + 0.03, r, r * 0.8, 14);
  return m;
}

// ---- Bathroom -----------------------------------------------------------------------------------

Model bathtub(Rng& rng, const Palette& p, double l, double w) {
  Model m("bathtub");
  const double h = draw(rng, 0.52, 0.6), rim = 0.07;
  m.box(p.ceramic, C(l, w, 0.0, h));
  m.box(p.glass, B(-l / 2 + rim, h, -w / 2 + rim, l / 2 - rim, h + 0.003, w / 2 - rim));  // the basin seen from above
  m.box(p.ceramic, B(-l / 2 + 0.03, 0.05, w / 2, l / 2 - 0.03, h - 0.05, w / 2 + 0.01));
  const double tx = rng.chance(0.5) ? l / 2 - 0.12 : -l / 2 + 0.12;
  m.cylinder(p.metal, tx, -w / 2 + 0.04, h, h + 0.18, 0.02, 0.02, 8);
  m.box(p.metal, B(tx - 0.015, h + 0.15, -w / 2 + 0.04, tx + 0.015, h + 0.18, -w / 2 + 0.16));
  return m;
}

Model shower(const Palette& p, double s) {
  Model m("shower");
  const double tray = 0.06, glass_h = 1.95, g = 0.01;
  m.box(p.ceramic, C(s, s, 0, tray));
  m.box(p.metal, C(0.08, 0.08, tray, tray + 0.003));
  // Glass on the open sides, with metal edges so it reads as a screen and not as a wall.
  m.box(p.glass, B(-s / 2, tray, s / 2 - g, s / 2, glass_h, s / 2));
  m.box(p.glass, B(-s / 2, tray, -s / 2, -s / 2 + g, glass_h, s / 2 - g));
  m.box(p.glass, B(s / 2 - g, tray, -s / 2, s / 2, glass_h, s / 2 - g));
  m.box(p.metal, B(-s / 2 - 0.005, glass_h - 0.03, s / 2 - 0.015, s / 2 + 0.005, glass_h, s / 2 + 0.005));
  for (const double sx : {-1.0, 1.0}) {
    m.box(p.metal, B(sx * s / 2 - 0.015, tray, s / 2 - 0.015, sx * s / 2 + 0.015, glass_h, s / 2 + 0.005));
    m.box(p.metal, B(sx * s / 2 - 0.015, glass_h - 0.03, -s / 2, sx * s / 2 + 0.015, glass_h, s / 2));
  }
  m.box(p.metal, B(-0.012, 0.9, s / 2 + 0.005, 0.012, 1.3, s / 2 + 0.03));  // door handle
  m.box(p.metal, B(-0.015, 0.9, -s / 2, 0.015, 2.0, -s / 2 + 0.03));
  m.cylinder(p.metal, 0, -s / 2 + 0.12, 1.95, 1.97, 0.09, 0.09, 12);
  return m;
}

Model toilet(Rng& rng, const Palette& p) {
  Model m("toilet");
  const double seat = draw(rng, 0.4, 0.44);
  m.box(p.ceramic, B(-0.16, 0, -0.2, 0.16, seat - 0.12, 0.2));
  m.cylinder(p.ceramic, 0, 0.1, seat - 0.14, seat - 0.03, 0.17, 0.2, 14);
  m.cylinder(pick(rng, p.ceramic, p.wood), 0, 0.1, seat - 0.03, seat, 0.2, 0.2, 14);
  m.box(p.ceramic, B(-0.2, seat - 0.1, -0.37, 0.2, seat + 0.38, -0.17));
  m.box(p.metal, B(-0.04, seat + 0.38, -0.3, 0.04, seat + 0.39, -0.24));
  return m;
}

Model vanity(Rng& rng, const Palette& p, double w) {
  Model m("vanity");
  const double d = draw(rng, 0.45, 0.52), h = draw(rng, 0.8, 0.86);
  m.box(p.carcass, B(-w / 2, 0.12, -d / 2, w / 2, h - 0.03, d / 2 - 0.02));
  m.box(p.dark, B(-w / 2 + 0.02, 0, -d / 2, w / 2 - 0.02, 0.12, d / 2 - 0.06));
  fronts(m, p, -w / 2, w / 2, 0.12, h - 0.03, d / 2 - 0.02, w > 0.7 ? 2 : 1, rng.chance(0.5));
  m.box(p.counter_top, B(-w / 2, h - 0.03, -d / 2, w / 2, h, d / 2));
  if (rng.chance(0.5)) {
    m.cylinder(p.ceramic, 0, 0.02, h, h + 0.13, 0.15, 0.2, 16);  // a bowl basin
    m.cylinder(p.glass, 0, 0.02, h + 0.13, h + 0.132, 0.18, 0.18, 16);
  } else {
    m.box(p.ceramic, B(-0.22, h, -0.15, 0.22, h + 0.01, 0.17));
    m.box(p.glass, B(-0.18, h + 0.01, -0.11, 0.18, h + 0.012, 0.13));
  }
  m.cylinder(p.metal, 0, -d / 2 + 0.06, h, h + 0.25, 0.018, 0.015, 8);
  m.box(p.metal, B(-0.012, h + 0.22, -d / 2 + 0.06, 0.012, h + 0.245, -d / 2 + 0.18));
  return m;
}

Model towel_rack(const Palette& p, double w, double y) {
  Model m("towel_rack");
  for (const double s : {-1.0, 1.0}) m.box(p.metal, B(s * w / 2 - 0.015, y - 0.03, -0.05, s * w / 2 + 0.015, y + 0.03, 0.03));
  m.box(p.metal, B(-w / 2, y - 0.01, 0.0, w / 2, y + 0.01, 0.02));
  m.box(p.towel, B(-w / 2 + 0.06, y - 0.5, -0.01, w / 2 - 0.06, y + 0.015, 0.04));
  return m;
}

Model wall_cabinet(const Palette& p, double w, double bottom) {
  Model m("wall_cabinet");
  const double h = 0.65, d = 0.18;
  m.box(p.carcass, B(-w / 2, bottom, -d / 2, w / 2, bottom + h, d / 2 - 0.02));
  m.box(p.mirror, B(-w / 2 + 0.01, bottom + 0.01, d / 2 - 0.02, w / 2 - 0.01, bottom + h - 0.01, d / 2));
  return m;
}

Model shelf_unit(Rng& rng, const Palette& p) {
  Model m("shelf_unit");
  const double w = draw(rng, 0.4, 0.6), d = draw(rng, 0.28, 0.34), h = draw(rng, 1.2, 1.6), t = 0.02;
  const int shelves = 3 + static_cast<int>(rng.below(2));
  for (const double s : {-1.0, 1.0}) m.box(p.wood, B(s * w / 2 - t / 2, 0, -d / 2, s * w / 2 + t / 2, h, d / 2));
  for (int k = 0; k <= shelves; ++k) {
    const double y = 0.08 + k * (h - 0.1) / shelves;
    m.box(p.wood, B(-w / 2 + t / 2, y - t / 2, -d / 2, w / 2 - t / 2, y + t / 2, d / 2));
    if (k == shelves) break;
    // Folded towels or bottles on each shelf.
    if (rng.chance(0.6)) {
      const int folded = 2 + static_cast<int>(rng.below(2));
      for (int s = 0; s < folded; ++s)
        m.box(p.towel, B(-w / 2 + 0.03, y + t / 2 + s * 0.06, -d / 2 + 0.03, w / 2 - 0.03, y + t / 2 + s * 0.06 + 0.055, d / 2 - 0.03));
    } else {
      for (int b = 0; b < 3; ++b) {
        const Material& bottle = p.books[rng.below(p.books.size())];
        m.cylinder(bottle, -w / 2 + (b + 0.5) * w / 3, 0, y + t / 2, y + t / 2 + draw(rng, 0.1, 0.22), 0.035, 0.03, 8);
      }
    }
  }
  return m;
}

Model radiator(Rng& rng, const Palette& p, double w) {
  Model m("radiator");
  const double y0 = 0.15, y1 = draw(rng, 0.6, 0.8);
  const int fins = static_cast<int>(w / 0.07);
  for (int k = 0; k < fins; ++k) {
    const double x = -w / 2 + (k + 0.5) * w / fins;
    m.box(p.appliance, B(x - 0.025, y0, -0.04, x + 0.025, y1, 0.04));
  }
  m.box(p.appliance, B(-w / 2, y0 + 0.03, -0.03, w / 2, y0 + 0.06, 0.03));
  m.box(p.appliance, B(-w / 2, y1 - 0.06, -0.03, w / 2, y1 - 0.03, 0.03));
  m.cylinder(p.metal, w / 2 - 0.03, 0, 0, y0, 0.012, 0.012, 6);
  return m;
}

}  // namespace hernav::scenegen
