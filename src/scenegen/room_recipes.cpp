#include "room_recipes.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "hernav/core/error.hpp"

namespace hernav::scenegen {
namespace {

using Ptr = std::shared_ptr<const Model>;
const std::vector<int> kAllWalls{0, 1, 2, 3};
// How far from the corner a run along the next wall starts: past the first run's depth.
constexpr double kBaseDepthFit = 0.64;

Ptr share(Model m) {
  m.recentre_xz();
  return std::make_shared<const Model>(std::move(m));
}

double depth_of(const Ptr& m) { return m->bounds().z1 - m->bounds().z0; }
double width_of(const Ptr& m) { return m->bounds().x1 - m->bounds().x0; }
double top_of(const Ptr& m) { return m->bounds().y1; }

// A member with its back to the wall and the clearance it needs in front and at its sides.
Member backed(Ptr m, double front, double side = 0.0, double gap = 0.01) {
  Member out = against_back(std::move(m), 0.0, gap);
  out.front = front;
  out.side = side;
  return out;
}

Member at(Ptr m, double x, double z, int quarter_turns = 0) {
  Member out;
  out.model = std::move(m);
  out.x = x, out.z = z, out.quarter_turns = quarter_turns;
  return out;
}

Member fitting(Ptr m) {  // thin things on a wall that the agent does not bump into
  Member out = against_back(std::move(m), 0.0, 0.0);
  out.collide = false;
  return out;
}

Member cover(Ptr m, double x, double z) {  // rugs and mats
  Member out = at(std::move(m), x, z);
  out.collide = false;
  out.floor_cover = true;
  return out;
}

std::vector<int> adjacent(int wall) { return {(wall + 1) % 4, (wall + 3) % 4}; }

void add_door(Rng& rng, RoomLayout& room, const RoomStyle& style) {
  Member m = fitting(share(door(rng, style.palette)));
  m.front = 0.8;  // keep the doorway free
  m.side = 0.05;
  room.place_on_some_wall(rng, {m}, kAllWalls, 40);
}

void add_windows(Rng& rng, RoomLayout& room, const RoomStyle& style, int count, double sill_lo, double sill_hi,
                 double w_lo, double w_hi, double h_lo, double h_hi, double ceiling) {
  for (int k = 0; k < count; ++k) {
    const double w = draw(rng, w_lo, w_hi), sill = draw(rng, sill_lo, sill_hi);
    const double h = std::min(draw(rng, h_lo, h_hi), mm5(ceiling - 0.2 - sill));
    const Material& view = style.views[static_cast<std::size_t>(k) % style.views.size()];
    room.place_on_some_wall(rng, {fitting(share(window(rng, style.palette, view, w, h, sill)))}, kAllWalls, 30);
  }
}

Ptr make_painting(Rng& rng, const RoomStyle& style, int k, double max_w, double bottom_lo) {
  const double w = draw(rng, 0.4, std::max(0.45, max_w)), h = draw(rng, 0.35, 0.8);
  const double bottom = std::max(bottom_lo, draw(rng, 1.15, 1.4));
  const Material& canvas = style.canvases[static_cast<std::size_t>(k) % style.canvases.size()];
  return share(painting(rng, style.palette, canvas, w, h, bottom));
}

// A painting centred over a placed piece (at `s` on `wall`), else anywhere.
void add_painting(Rng& rng, RoomLayout& room, const RoomStyle& style, int k, int wall, double s, double max_w,
                  double bottom_lo) {
  const Member m = fitting(make_painting(rng, style, k, max_w, bottom_lo));
  if (wall >= 0 && room.place_on_wall({m}, wall, s)) return;
  room.place_on_some_wall(rng, {m}, kAllWalls, 20);
}

// Something on every wall where it fits (a painting or a shelf), so that no heading shows a
// bare wall that looks the same from everywhere.
void decorate_walls(Rng& rng, RoomLayout& room, const RoomStyle& style, int first_canvas, double shelf_chance,
                    bool books) {
  int canvas = first_canvas;
  for (const int wall : kAllWalls) {
    const double half = room.wall_length(wall) / 2;
    Member m;
    if (rng.chance(shelf_chance)) {
      const double w = draw(rng, 0.6, 1.2), y = draw(rng, 1.35, 1.6);
      m = against_back(share(wall_shelf(rng, style.palette, w, y, books)), 0, 0.0);
    } else {
      m = fitting(make_painting(rng, style, canvas++, 1.1, 1.1));
    }
    for (int t = 0; t < 10; ++t)
      if (room.place_on_wall({m}, wall, rng.uniform(-half + 0.5, half - 0.5))) break;
  }
}

void add_ceiling_lamp(Rng& rng, RoomLayout& room, const RoomStyle& style, double ceiling) {
  Member m = at(share(ceiling_lamp(rng, style.palette, ceiling)), 0, 0);
  m.collide = false;
  room.place_unchecked({m}, 0.0, 0.0, 0);
}

void add_plant(Rng& rng, RoomLayout& room, const RoomStyle& style, double scale) {
  const Group g{backed(share(plant(rng, style.palette, scale)), 0.2, 0.0, 0.05)};
  if (!room.place_on_some_wall(rng, g, kAllWalls, 12, true)) room.place_on_some_wall(rng, g, kAllWalls, 12);
}

// ---- Living room --------------------------------------------------------------------------------

void living_room(Rng& rng, RoomLayout& room, const RoomStyle& style, double ceiling) {
  const Palette& p = style.palette;
  add_door(rng, room, style);
  add_windows(rng, room, style, 1 + static_cast<int>(rng.below(2)), 0.75, 1.0, 0.9, 1.6, 1.1, 1.5, ceiling);

  // Sofa, coffee table and rug (and side tables with a lamp) against a wall.
  int sofa_wall = -1;
  double sofa_s = 0, sofa_w = 0;
  const double longest = std::max(room.width(), room.depth());
  for (int attempt = 0; attempt < 4 && sofa_wall < 0; ++attempt) {
    sofa_w = std::max(1.4, draw(rng, 1.6, std::min(2.4, longest - 1.6)) - 0.2 * attempt);
    const Ptr couch = share(sofa(rng, p, sofa_w));
    const double ct_w = draw(rng, 0.8, std::min(1.3, sofa_w - 0.4)), ct_d = draw(rng, 0.5, 0.65);
    const Ptr coffee = share(table(rng, p, "coffee_table", ct_w, ct_d, draw(rng, 0.38, 0.46)));
    Group g{backed(couch, 0.0, 0.0, 0.02)};
    const double ct_z = 0.02 + depth_of(couch) + draw(rng, 0.4, 0.5) + ct_d / 2;
    Member c = at(coffee, 0, ct_z);
    c.front = 0.45;
    g.push_back(c);
    if (rng.chance(0.8)) {
      const double rw = sofa_w + draw(rng, 0.2, 0.6);
      g.push_back(cover(share(rug("rug", p.rug, rw, draw(rng, 1.4, 2.0))), 0, ct_z - 0.1));
    }
    if (attempt < 2 && rng.chance(0.7)) {
      const double st_h = draw(rng, 0.5, 0.6);
      const Ptr side = share(table(rng, p, "side_table", 0.45, 0.45, st_h));
      const Ptr lamp = share(table_lamp(rng, p, st_h));
      const double sx = sofa_w / 2 + 0.04 + 0.225;
      const bool both = rng.chance(0.5), lamp_left = rng.chance(0.5);
      for (const double sign : {-1.0, 1.0}) {
        if (!both && (sign < 0) != lamp_left) continue;
        Member t = against_back(side, sign * sx, 0.04);
        t.front = 0.2;
        g.push_back(t);
        if ((sign < 0) == lamp_left) g.push_back(against_back(lamp, sign * sx, 0.04 + 0.225 - width_of(lamp) / 2));
      }
    }
    room.place_on_some_wall(rng, g, kAllWalls, 40, false, &sofa_wall, &sofa_s);
  }

  // The TV faces the sofa from the opposite wall where it can.
  const double stand_w = draw(rng, 1.0, 1.6);
  const Ptr stand = share(tv_stand(rng, p, stand_w));
  const Ptr screen = share(tv(rng, p, std::min(stand_w - 0.1, draw(rng, 0.9, 1.4)), top_of(stand)));
  const Group tv_group{backed(stand, 0.5, 0.0, 0.02), against_back(screen, 0.0, 0.02 + 0.2 - depth_of(screen) / 2)};
  bool placed = false;
  for (int t = 0; t < 12 && sofa_wall >= 0 && !placed; ++t)
    placed = room.place_on_wall(tv_group, (sofa_wall + 2) % 4, -sofa_s + rng.uniform(-0.5, 0.5));
  if (!placed) room.place_on_some_wall(rng, tv_group, kAllWalls, 30);

  const int chairs = 1 + static_cast<int>(rng.chance(0.4));
  for (int k = 0; k < chairs; ++k) {
    const Group g{backed(share(armchair(rng, p)), 0.45, 0.05, 0.05)};
    if (sofa_wall < 0 || !room.place_on_some_wall(rng, g, adjacent(sofa_wall), 20)) room.place_on_some_wall(rng, g, kAllWalls, 20);
  }
  room.place_on_some_wall(rng, {backed(share(bookshelf(rng, p, draw(rng, 0.7, 1.2))), 0.5)}, kAllWalls, 30);
  if (rng.chance(0.6)) {
    const Ptr board = share(sideboard(rng, p, draw(rng, 1.0, 1.6)));
    Group g{backed(board, 0.5)};
    if (rng.chance(0.6)) {
      const Ptr green = share(plant(rng, p, 0.55));
      Member pot = at(green, draw(rng, -0.3, 0.3), 0.01 + depth_of(board) / 2);
      pot.y = top_of(board);
      g.push_back(pot);
    }
    room.place_on_some_wall(rng, g, kAllWalls, 25);
  }
  room.place_on_some_wall(rng, {backed(share(floor_lamp(rng, p)), 0.1, 0.0, 0.05)}, kAllWalls, 20, true);
  const int plants = 1 + static_cast<int>(rng.below(2));
  for (int k = 0; k < plants; ++k) add_plant(rng, room, style, 1.0);
  add_painting(rng, room, style, 0, sofa_wall, sofa_s, sofa_w - 0.3, 1.15);
  decorate_walls(rng, room, style, 1, 0.3, true);
  add_ceiling_lamp(rng, room, style, ceiling);
}

// ---- Kitchen ------------------------------------------------------------------------------------

void kitchen(Rng& rng, RoomLayout& room, const RoomStyle& style, double ceiling) {
  const Palette& p = style.palette;
  add_door(rng, room, style);

  // A run of base units along one wall, the fridge at its end, pushed into a corner.
  std::vector<int> walls = kAllWalls;
  std::shuffle(walls.begin(), walls.end(), rng.engine());
  std::stable_sort(walls.begin(), walls.end(), [&](int a, int b) { return room.wall_length(a) > room.wall_length(b); });
  int run_wall = -1;
  double run_s = 0;
  struct Module {
    Ptr model;
    std::string kind;
    double x;
  };
  std::vector<Module> modules;
  for (const int w : walls) {
    const double avail = room.wall_length(w) - 0.1;
    const double fridge_w = draw(rng, 0.6, 0.75), sink_w = draw(rng, 0.6, 0.9), stove_w = 0.6;
    const double minimal = fridge_w + sink_w + stove_w + 3 * 0.3;
    if (minimal > avail) continue;
    const double run = rng.uniform(std::max(minimal, 0.6 * avail), avail);
    double spare = run - minimal;
    double counters[3];
    for (double& c : counters) {
      const double extra = mm5(spare * rng.uniform(0.2, 0.6));
      c = 0.3 + extra;
      spare -= extra;
    }
    std::vector<std::pair<std::string, double>> order{{"fridge", fridge_w}, {"counter", counters[0]}, {"sink_unit", sink_w},
                                                      {"counter", counters[1]}, {"stove", stove_w}, {"counter", counters[2]}};
    if (rng.chance(0.5)) std::swap(order[2], order[4]);
    if (rng.chance(0.5)) std::reverse(order.begin(), order.end());
    double total = 0;
    for (const auto& o : order) total += o.second;
    modules.clear();
    Group g;
    double x = -total / 2;
    for (const auto& [kind, mw] : order) {
      Ptr m = kind == "fridge"      ? share(fridge(rng, p, mw))
              : kind == "sink_unit" ? share(sink_unit(rng, p, mw))
              : kind == "stove"     ? share(stove(rng, p, mw))
                                    : share(counter(rng, p, mw));
      Member member = against_back(m, x + mw / 2, 0.01);
      member.front = 0.9;
      g.push_back(member);
      modules.push_back({m, kind, x + mw / 2});
      x += mw;
    }
    if (room.place_on_some_wall(rng, g, {w}, 6, true, &run_wall, &run_s)) break;
  }
  if (run_wall >= 0) {
    const double bottom = draw(rng, 1.42, 1.5);
    for (const Module& m : modules) {
      const double w = width_of(m.model);
      if (m.kind == "fridge") continue;
      const Ptr above = m.kind == "stove" ? share(range_hood(p, w)) : share(upper_cabinet(rng, p, w, bottom));
      room.place_on_wall({against_back(above, 0, 0.01)}, run_wall, run_s + m.x);
    }
  }
  // A second, shorter run on a wall beside the first, next to it where it fits (an L).
  if (run_wall >= 0 && rng.chance(0.75)) {
    const int units = 2 + static_cast<int>(rng.below(2));
    const int washer = rng.chance(0.6) ? static_cast<int>(rng.below(units)) : -1;
    std::vector<std::pair<Ptr, double>> parts;
    double total = 0;
    for (int k = 0; k < units; ++k) {
      const double mw = k == washer ? 0.6 : draw(rng, 0.4, 0.9);
      parts.emplace_back(k == washer ? share(dishwasher(p, mw)) : share(counter(rng, p, mw)), mw);
      total += mw;
    }
    Group g;
    double x = -total / 2;
    for (const auto& [m, mw] : parts) {
      Member member = against_back(m, x + mw / 2, 0.01);
      member.front = 0.9;
      g.push_back(member);
      x += mw;
    }
    std::vector<int> sides = adjacent(run_wall);
    if (rng.chance(0.5)) std::swap(sides[0], sides[1]);
    bool placed = false;
    double rx, rz;
    int rq;
    room.wall_frame(run_wall, run_s, rx, rz, rq);
    for (const int w : sides) {
      const double half = room.wall_length(w) / 2, lo = -half + total / 2 + 0.01, hi = half - total / 2 - 0.01;
      std::vector<double> spots{lo + kBaseDepthFit, hi - kBaseDepthFit};
      auto distance = [&](double s) {
        double ox, oz;
        int q;
        room.wall_frame(w, s, ox, oz, q);
        return std::hypot(ox - rx, oz - rz);
      };
      if (distance(spots[1]) < distance(spots[0])) std::swap(spots[0], spots[1]);
      for (const double s : spots)
        if (!placed && s >= lo && s <= hi && room.place_on_wall(g, w, s)) {
          placed = true;
          // Upper cabinets over the counters.
          double cx = -total / 2;
          const double bottom = draw(rng, 1.42, 1.5);
          for (const auto& [m, mw] : parts) {
            if (m->kind() == "counter" && rng.chance(0.7))
              room.place_on_wall({against_back(share(upper_cabinet(rng, p, mw, bottom)), 0, 0.01)}, w, s + cx + mw / 2);
            cx += mw;
          }
        }
    }
    if (!placed) room.place_on_some_wall(rng, g, sides, 10);
  }
  add_windows(rng, room, style, 1 + static_cast<int>(rng.below(2)), 1.0, 1.1, 0.8, 1.4, 0.9, 1.2, ceiling);

  if (std::min(room.width(), room.depth()) >= 5.0 && rng.chance(0.65)) {
    const double iw = draw(rng, 1.2, 1.8), id = draw(rng, 0.85, 1.0);
    Member top = at(share(island(rng, p, iw, id)), 0, 0);
    top.front = top.back = 0.9;
    top.side = 0.6;
    Group g{top};
    const Ptr seat = share(stool(rng, p));
    const int stools = iw > 1.5 ? 3 : 2;
    for (int k = 0; k < stools; ++k) g.push_back(at(seat, -iw / 2 + (k + 0.5) * iw / stools, id / 2 - 0.08));
    room.place_somewhere(rng, g, 30, 0.9);
  }

  // Dining table with chairs around it, in the open floor.
  for (int attempt = 0; attempt < 3; ++attempt) {
    const double tw = draw(rng, 1.1, 1.6) - 0.1 * attempt, td = draw(rng, 0.75, 0.9);
    const Ptr top = share(table(rng, p, "dining_table", tw, td, draw(rng, 0.73, 0.76)));
    const Ptr seat = share(chair(rng, p));
    const double cz = td / 2 + depth_of(seat) / 2 - 0.1;
    Group g{at(top, 0, 0)};
    const int per_side = (tw >= 1.35 && attempt == 0) ? 2 : 1;
    for (int k = 0; k < per_side; ++k) {
      const double cx = per_side == 1 ? 0.0 : (k == 0 ? -tw / 4 : tw / 4);
      for (const int side : {0, 2}) {
        Member c = at(seat, cx, side == 0 ? -cz : cz, side);
        c.back = 0.3;
        g.push_back(c);
      }
    }
    if (attempt == 0 && rng.chance(0.35)) {
      Member c = at(seat, tw / 2 + depth_of(seat) / 2 - 0.1, 0, 3);
      c.back = 0.3;
      g.push_back(c);
    }
    if (room.place_somewhere(rng, g, 40, 0.3)) break;
  }

  {
    const Group bin{backed(share(trash_bin(rng, p)), 0.2, 0.0, 0.03)};
    room.place_on_some_wall(rng, bin, kAllWalls, 20, rng.chance(0.5));
  }
  if (rng.chance(0.5)) room.place_on_some_wall(rng, {backed(share(pantry(rng, p, draw(rng, 0.5, 0.8))), 0.6)}, kAllWalls, 20);
  if (rng.chance(0.6)) add_plant(rng, room, style, 0.9);
  decorate_walls(rng, room, style, 0, 0.5, false);
  add_ceiling_lamp(rng, room, style, ceiling);
}

// ---- Bedroom ------------------------------------------------------------------------------------

void bedroom(Rng& rng, RoomLayout& room, const RoomStyle& style, double ceiling) {
  const Palette& p = style.palette;
  add_door(rng, room, style);
  add_windows(rng, room, style, 1 + static_cast<int>(rng.below(2)), 0.8, 1.0, 0.9, 1.5, 1.1, 1.5, ceiling);

  int bed_wall = -1;
  double bed_s = 0, bed_w = 0, head_h = 1.2;
  for (int attempt = 0; attempt < 3 && bed_wall < 0; ++attempt) {
    const bool wide = rng.chance(0.7) && attempt < 2;
    bed_w = wide ? draw(rng, 1.4, 1.8) : draw(rng, 0.9, 1.1);
    const double bed_l = draw(rng, 2.0, 2.15);
    const Ptr frame = share(bed(rng, p, bed_w, bed_l));
    head_h = top_of(frame);
    Group g{backed(frame, 0.55, 0.0, 0.01)};
    if (attempt < 2) {
      const Ptr stand = share(nightstand(rng, p));
      const Ptr lamp = share(table_lamp(rng, p, top_of(stand)));
      const double sx = bed_w / 2 + 0.03 + 0.03 + width_of(stand) / 2;
      const bool both = wide || rng.chance(0.3), left = rng.chance(0.5);
      for (const double sign : {-1.0, 1.0}) {
        if (!both && (sign < 0) != left) continue;
        Member n = against_back(stand, sign * sx, 0.02);
        n.front = 0.3;
        g.push_back(n);
        g.push_back(against_back(lamp, sign * sx, 0.02 + depth_of(stand) / 2 - depth_of(lamp) / 2));
      }
    }
    if (rng.chance(0.7)) {
      const double rw = bed_w + draw(rng, 0.6, 1.0);
      g.push_back(cover(share(rug("rug", p.rug, rw, draw(rng, 1.2, 1.7))), 0, 0.01 + bed_l * 0.65));
    }
    room.place_on_some_wall(rng, g, kAllWalls, 40, false, &bed_wall, &bed_s);
  }
  add_painting(rng, room, style, 0, bed_wall, bed_s, bed_w, head_h + 0.15);

  const Group robe{backed(share(wardrobe(rng, p, draw(rng, 1.0, 2.0))), 0.65)};
  if (!room.place_on_some_wall(rng, robe, kAllWalls, 15, true)) room.place_on_some_wall(rng, robe, kAllWalls, 25);

  {
    const double dw = draw(rng, 1.0, 1.4), dd = draw(rng, 0.55, 0.7);
    const Ptr table_top = share(desk(rng, p, dw, dd));
    const Ptr seat = share(chair(rng, p));
    Member c = at(seat, draw(rng, -0.2, 0.2), 0.01 + dd - 0.12 + depth_of(seat) / 2, 2);
    c.back = 0.35;
    room.place_on_some_wall(rng, {backed(table_top, 0.0), c}, kAllWalls, 30);
  }
  {
    const Ptr chest = share(dresser(rng, p, draw(rng, 0.8, 1.3)));
    const double mw = draw(rng, 0.5, 0.8), mh = draw(rng, 0.6, 0.9), mb = top_of(chest) + draw(rng, 0.2, 0.35);
    const Ptr glass = share(mirror(p, mw, mh, mb));
    room.place_on_some_wall(rng, {backed(chest, 0.5), fitting(glass)}, kAllWalls, 25);
  }
  if (rng.chance(0.5)) room.place_on_some_wall(rng, {backed(share(floor_lamp(rng, p)), 0.1, 0.0, 0.05)}, kAllWalls, 20, true);
  if (rng.chance(0.6)) add_plant(rng, room, style, 1.0);
  if (rng.chance(0.5)) room.place_on_some_wall(rng, {backed(share(laundry_basket(rng, p)), 0.2, 0.0, 0.05)}, kAllWalls, 20, true);
  if (rng.chance(0.4)) room.place_on_some_wall(rng, {backed(share(bookshelf(rng, p, draw(rng, 0.6, 1.0))), 0.5)}, kAllWalls, 20);
  decorate_walls(rng, room, style, 1, 0.25, true);
  add_ceiling_lamp(rng, room, style, ceiling);
}

// ---- Bathroom -----------------------------------------------------------------------------------

void bathroom(Rng& rng, RoomLayout& room, const RoomStyle& style, double ceiling) {
  const Palette& p = style.palette;
  add_door(rng, room, style);
  if (rng.chance(0.6)) add_windows(rng, room, style, 1, 1.3, 1.5, 0.5, 0.9, 0.5, 0.7, ceiling);

  bool tub = false;
  if (rng.chance(0.75)) {
    const double tl = draw(rng, 1.5, 1.7), tw = draw(rng, 0.7, 0.8);
    std::vector<int> long_walls;
    for (const int w : kAllWalls)
      if (room.wall_length(w) >= tl + 0.05) long_walls.push_back(w);
    if (!long_walls.empty()) {
      const Ptr bath = share(bathtub(rng, p, tl, tw));
      const Group g{backed(bath, 0.5), cover(share(rug("bath_mat", style.mat, 0.8, 0.5)), draw(rng, -0.3, 0.3), 0.01 + tw + 0.3)};
      tub = room.place_on_some_wall(rng, g, long_walls, 20, true);
    }
  }
  if (!tub || (rng.chance(0.4) && std::min(room.width(), room.depth()) >= 3.5))
    room.place_on_some_wall(rng, {backed(share(shower(p, draw(rng, 0.8, 0.95))), 0.6)}, kAllWalls, 20, true);
  room.place_on_some_wall(rng, {backed(share(toilet(rng, p)), 0.6, 0.2)}, kAllWalls, 30);
  {
    const double vw = draw(rng, 0.6, 1.0);
    const Ptr unit = share(vanity(rng, p, vw));
    const double mw = std::max(0.4, vw - draw(rng, 0.0, 0.2)), mh = draw(rng, 0.6, 0.8), mb = draw(rng, 1.15, 1.25);
    const Ptr glass = share(mirror(p, mw, mh, mb));
    room.place_on_some_wall(rng, {backed(unit, 0.6), fitting(glass)}, kAllWalls, 30);
  }
  {
    const double rw = draw(rng, 0.5, 0.7), ry = draw(rng, 1.05, 1.2);
    room.place_on_some_wall(rng, {backed(share(towel_rack(p, rw, ry)), 0.1)}, kAllWalls, 20);
    const double cw = draw(rng, 0.45, 0.7), cy = draw(rng, 1.45, 1.55);
    room.place_on_some_wall(rng, {backed(share(wall_cabinet(p, cw, cy)), 0.0)}, kAllWalls, 20);
  }
  if (rng.chance(0.7)) room.place_on_some_wall(rng, {backed(share(radiator(rng, p, draw(rng, 0.5, 0.8))), 0.1)}, kAllWalls, 20);
  room.place_on_some_wall(rng, {backed(share(laundry_basket(rng, p)), 0.2, 0.0, 0.03)}, kAllWalls, 20, true);
  if (rng.chance(0.7)) room.place_on_some_wall(rng, {backed(share(shelf_unit(rng, p)), 0.4)}, kAllWalls, 20);
  if (rng.chance(0.6)) room.place_on_some_wall(rng, {backed(share(trash_bin(rng, p)), 0.2, 0.0, 0.03)}, kAllWalls, 20, true);
  if (rng.chance(0.3)) add_plant(rng, room, style, 0.6);
  decorate_walls(rng, room, style, 0, 0.5, false);
  add_ceiling_lamp(rng, room, style, ceiling);
}

}  // namespace

void furnish(const std::string& category, Rng& rng, RoomLayout& layout, const RoomStyle& style, double height) {
  if (category == "living_room") return living_room(rng, layout, style, height);
  if (category == "kitchen") return kitchen(rng, layout, style, height);
  if (category == "bedroom") return bedroom(rng, layout, style, height);
  if (category == "bathroom") return bathroom(rng, layout, style, height);
  fail("no furniture recipe for room category '", category, "'");
}

}  // namespace hernav::scenegen
