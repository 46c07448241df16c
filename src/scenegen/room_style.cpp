#include "room_style.hpp"

#include <cmath>

#include "procedural_textures.hpp"

namespace hernav::scenegen {
namespace {

Material plain(const std::string& name, const Colour& c) { return Material{name, c, ""}; }

Material textured(RoomStyle& style, const std::string& name, cv::Mat3f image) {
  style.textures[name] = std::move(image);
  return Material{name, {1.0, 1.0, 1.0}, name};
}

Colour wood_colour(Rng& rng) { return random_hsv(rng, 20, 38, 0.35, 0.65, 0.4, 0.82); }

Colour cabinet_colour(Rng& rng) {
  switch (rng.below(6)) {
    case 0: return hsv(0, 0, rng.uniform(0.85, 0.95));                                   // white
    case 1: return random_hsv(rng, 35, 50, 0.1, 0.25, 0.8, 0.92);  // cream
    case 2: return random_hsv(rng, 90, 140, 0.15, 0.35, 0.5, 0.7);  // sage
    case 3: return random_hsv(rng, 205, 230, 0.35, 0.6, 0.3, 0.5);  // navy
    case 4: return hsv(0, 0, rng.uniform(0.35, 0.6));                                     // grey
    default: return wood_colour(rng);
  }
}

// A wall texture of the given hue: paint, stripes or a small-figure wallpaper, or tiles.
cv::Mat3f wall_texture(Rng& rng, const std::string& category, double hue, int pattern) {
  const double sat = rng.uniform(0.12, 0.42), val = rng.uniform(0.62, 0.92);
  const Colour base = hsv(hue, sat, val);
  const double figure_hue = hue + rng.uniform(-30, 30);
  const Colour figure = hsv(figure_hue, std::min(1.0, sat + 0.2), val * rng.uniform(0.6, 0.8));
  const int size = kTextureSize;
  switch (pattern) {
    case 1: {
      const int stripes = 4 + static_cast<int>(rng.below(6));
      return stripes_texture(rng, size, base, figure, stripes);
    }
    case 2: {
      const int repeats = rng.chance(0.5) ? 4 : 8;
      return wallpaper_texture(rng, size, base, figure, repeats);
    }
    case 3: {
      const Colour light = hsv(hue, sat * 0.6, std::min(0.97, val + 0.08));
      const int tiles = category == "bathroom" ? 4 + static_cast<int>(rng.below(3)) * 2 : 8;
      const Colour second = rng.chance(0.3) ? figure : light;
      return tiles_texture(rng, size, light, second, hsv(0, 0, 0.82), tiles);
    }
    default: {
      const double variation = rng.uniform(0.03, 0.06);
      return paint_texture(rng, size, base, variation);
    }
  }
}

}  // namespace

RoomStyle make_style(const std::string& category, Rng& rng) {
  RoomStyle s;
  const int size = kTextureSize;
  Palette& p = s.palette;

  // Floor: planks in living rooms and bedrooms (sometimes in kitchens), tiles in wet rooms.
  const bool wet = category == "bathroom" || (category == "kitchen" && rng.chance(0.6));
  if (wet) {
    const Colour a = random_hsv(rng, 0, 360, 0.0, 0.25, 0.45, 0.9);
    const Colour b = rng.chance(0.4) ? random_hsv(rng, 0, 360, 0.0, 0.3, 0.15, 0.5) : a;
    const Colour grout = hsv(0, 0, rng.uniform(0.3, 0.8));
    const int tiles = 2 + static_cast<int>(rng.below(4));
    s.floor = textured(s, "floor", tiles_texture(rng, size, a, b, grout, tiles));
  } else {
    const Colour wood = wood_colour(rng);
    const int planks = 5 + static_cast<int>(rng.below(4));
    s.floor = textured(s, "floor", planks_texture(rng, size, wood, planks));
  }
  s.ceiling = textured(s, "ceiling", paint_texture(rng, size, random_hsv(rng, 30, 60, 0, 0.06, 0.93, 0.93), 0.02));
  s.skirting = plain("skirting", rng.chance(0.6) ? hsv(0, 0, 0.92) : wood_colour(rng));

  // Walls: hues a quarter turn apart; one or two walls patterned (tiled in bathrooms).
  const double hue0 = rng.uniform(0, 360);
  const int accent = static_cast<int>(rng.below(4));
  const int second = rng.chance(0.5) ? (accent + 2) % 4 : -1;
  for (int w = 0; w < 4; ++w) {
    int pattern = 0;
    if (w == accent || w == second) {
      if (category == "bathroom")
        pattern = 3;
      else if (category == "kitchen")
        pattern = rng.chance(0.5) ? 3 : 1 + static_cast<int>(rng.below(2));
      else
        pattern = 1 + static_cast<int>(rng.below(2));
    }
    const double hue = hue0 + 90.0 * w + rng.uniform(-20, 20);
    s.walls[w] = textured(s, "wall_" + std::to_string(w), wall_texture(rng, category, hue, pattern));
  }

  const Colour wood = wood_colour(rng);
  p.wood = textured(s, "wood", grain_texture(rng, size, wood));
  p.wood_dark = plain("wood_dark", scaled(wood_colour(rng), 0.55));
  p.fabric = textured(s, "fabric", fabric_texture(rng, size, random_hsv(rng, 0, 360, 0.15, 0.6, 0.3, 0.75)));
  p.fabric_alt = plain("fabric_alt", random_hsv(rng, 0, 360, 0.1, 0.5, 0.45, 0.85));
  p.linen = plain("linen", random_hsv(rng, 0, 360, 0.0, 0.12, 0.88, 0.97));
  p.metal = plain("metal", hsv(0, 0, rng.uniform(0.55, 0.72)));
  p.cabinet = plain("cabinet", cabinet_colour(rng));
  p.carcass = plain("carcass", rng.chance(0.5) ? scaled(p.cabinet.color, 0.92) : hsv(0, 0, 0.88));
  p.counter_top = category == "kitchen" || category == "bathroom"
                      ? textured(s, "stone", stone_texture(rng, size, random_hsv(rng, 0, 60, 0, 0.15, 0.3, 0.9)))
                      : plain("stone", hsv(0, 0, 0.7));
  p.appliance = plain("appliance", rng.chance(0.5) ? hsv(0, 0, 0.93) : hsv(210, 0.03, 0.7));
  p.dark = plain("dark", hsv(0, 0, 0.08));
  p.screen = plain("screen", hsv(215, 0.3, 0.12));
  p.ceramic = plain("ceramic", hsv(50, 0.02, 0.95));
  p.glass = plain("glass", hsv(185, 0.1, 0.94));
  p.mirror = plain("mirror", hsv(205, 0.08, 0.82));
  p.leaf = plain("leaf", random_hsv(rng, 85, 135, 0.5, 0.8, 0.3, 0.55));
  p.leaf_alt = plain("leaf_alt", scaled(p.leaf.color, 1.25));
  p.pot = plain("pot", rng.chance(0.5) ? hsv(18, 0.6, 0.65) : hsv(0, 0, rng.uniform(0.2, 0.9)));
  p.soil = plain("soil", hsv(25, 0.5, 0.22));
  p.shade = plain("shade", random_hsv(rng, 30, 50, 0.1, 0.3, 0.92, 0.92));
  const double rug_hue = rng.uniform(0, 360);
  p.rug = textured(s, "rug", rug_texture(rng, size, hsv(rug_hue, 0.5, 0.6), hsv(rug_hue + 40, 0.3, 0.85),
                                         hsv(rug_hue + 180, 0.4, 0.35)));
  p.towel = plain("towel", random_hsv(rng, 0, 360, 0.2, 0.6, 0.6, 0.9));
  p.frame = plain("frame", rng.chance(0.5) ? hsv(0, 0, rng.chance(0.5) ? 0.1 : 0.92) : hsv(40, 0.6, 0.7));
  p.door = rng.chance(0.5) ? p.wood : plain("door", hsv(0, 0, rng.uniform(0.85, 0.95)));
  p.spines = textured(s, "books", books_texture(rng, size));
  for (int b = 0; b < 6; ++b)
    p.books.push_back(plain("book_" + std::to_string(b), random_hsv(rng, 0, 360, 0.3, 0.8, 0.3, 0.85)));
  s.mat = plain("bath_mat", random_hsv(rng, 0, 360, 0.2, 0.5, 0.5, 0.8));
  for (int k = 1; k <= 5; ++k) s.canvases.push_back(textured(s, "painting_" + std::to_string(k), painting_texture(rng, size)));
  for (int k = 1; k <= 2; ++k) s.views.push_back(textured(s, "view_" + std::to_string(k), window_view_texture(rng, size)));
  return s;
}

}  // namespace hernav::scenegen
