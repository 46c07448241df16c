#include "procedural_textures.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "hernav/core/error.hpp"

namespace hernav::scenegen {
namespace {

constexpr double kTau = 2.0 * std::numbers::pi;

double smooth(double t) { return t * t * (3.0 - 2.0 * t); }

// Value noise in 0..1 repeating every `size` pixels: random values on a cells_x x cells_y
// lattice (wrapping around), smoothly interpolated. Drawn from our Rng, so a seed fixes it.
cv::Mat1f periodic_noise(Rng& rng, int size, int cells_x, int cells_y) {
  std::vector<float> lattice(static_cast<std::size_t>(cells_x * cells_y));
  for (auto& v : lattice) v = static_cast<float>(rng.uniform());
  auto at = [&](int x, int y) { return lattice[static_cast<std::size_t>((y % cells_y) * cells_x + (x % cells_x))]; };
  cv::Mat1f out(size, size);
  for (int y = 0; y < size; ++y) {
    const double fy = static_cast<double>(y) * cells_y / size;
    const int iy = static_cast<int>(fy);
    const double ty = smooth(fy - iy);
    for (int x = 0; x < size; ++x) {
      const double fx = static_cast<double>(x) * cells_x / size;
      const int ix = static_cast<int>(fx);
      const double tx = smooth(fx - ix);
      const double top = at(ix, iy) * (1 - tx) + at(ix + 1, iy) * tx;
      const double bottom = at(ix, iy + 1) * (1 - tx) + at(ix + 1, iy + 1) * tx;
      out(y, x) = static_cast<float>(top * (1 - ty) + bottom * ty);
    }
  }
  return out;
}

// Octaves of periodic noise, each twice as fine and half as strong, normalised to 0..1.
cv::Mat1f fractal_noise(Rng& rng, int size, int cells_x, int cells_y, int octaves) {
  cv::Mat1f sum = cv::Mat1f::zeros(size, size);
  double amplitude = 1.0, total = 0.0;
  for (int o = 0; o < octaves; ++o) {
    sum += periodic_noise(rng, size, cells_x << o, cells_y << o) * amplitude;
    total += amplitude;
    amplitude *= 0.5;
  }
  return sum / total;
}

cv::Vec3f pixel(const Colour& c) {
  return {static_cast<float>(std::clamp(c[0], 0.0, 1.0)), static_cast<float>(std::clamp(c[1], 0.0, 1.0)),
          static_cast<float>(std::clamp(c[2], 0.0, 1.0))};
}

}  // namespace

Colour hsv(double hue_deg, double saturation, double value) {
  const double h = std::fmod(std::fmod(hue_deg, 360.0) + 360.0, 360.0) / 60.0;
  const double c = value * saturation;
  const double x = c * (1.0 - std::fabs(std::fmod(h, 2.0) - 1.0));
  const double m = value - c;
  Colour rgb{0, 0, 0};
  switch (static_cast<int>(h)) {
    case 0: rgb = {c, x, 0}; break;
    case 1: rgb = {x, c, 0}; break;
    case 2: rgb = {0, c, x}; break;
    case 3: rgb = {0, x, c}; break;
    case 4: rgb = {x, 0, c}; break;
    default: rgb = {c, 0, x}; break;
  }
  return {rgb[0] + m, rgb[1] + m, rgb[2] + m};
}

Colour random_hsv(Rng& rng, double h_lo, double h_hi, double s_lo, double s_hi, double v_lo, double v_hi) {
  const double h = rng.uniform(h_lo, h_hi);
  const double s = rng.uniform(s_lo, s_hi);
  const double v = rng.uniform(v_lo, v_hi);
  return hsv(h, s, v);
}

Colour mix(const Colour& a, const Colour& b, double t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

Colour scaled(const Colour& c, double f) { return {c[0] * f, c[1] * f, c[2] * f}; }

cv::Mat3f paint_texture(Rng& rng, int size, const Colour& base, double variation) {
  const cv::Mat1f noise = fractal_noise(rng, size, 3, 3, 3);
  cv::Mat3f out(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) out(y, x) = pixel(scaled(base, 1.0 + variation * (2.0 * noise(y, x) - 1.0)));
  return out;
}

cv::Mat3f stripes_texture(Rng& rng, int size, const Colour& a, const Colour& b, int stripes) {
  cv::Mat3f out = paint_texture(rng, size, {1, 1, 1}, 0.03);
  const bool pinstripe = rng.chance(0.5);  // thin lines of b on a, else wide bands of both
  const double period = static_cast<double>(size) / stripes;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double f = std::fmod(x, period) / period;
      const bool figure = pinstripe ? (f < 0.18) : (f < 0.5);
      const Colour c = figure ? b : a;
      cv::Vec3f& p = out(y, x);
      p = pixel({c[0] * p[0], c[1] * p[1], c[2] * p[2]});
    }
  return out;
}

cv::Mat3f wallpaper_texture(Rng& rng, int size, const Colour& ground, const Colour& figure, int repeats) {
  cv::Mat3f out = paint_texture(rng, size, {1, 1, 1}, 0.03);
  const int motif = static_cast<int>(rng.below(3));  // dots, diamonds, checks
  const double cell = static_cast<double>(size) / repeats;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const int row = static_cast<int>(y / cell);
      // Half-drop every other row (repeats is even, so the pattern still wraps).
      const double shift = (motif != 2 && row % 2 == 1) ? 0.5 : 0.0;
      double fx = std::fmod(x / cell + shift, 1.0) - 0.5;
      const double fy = std::fmod(y / cell, 1.0) - 0.5;
      bool on = false;
      if (motif == 0) on = fx * fx + fy * fy < 0.04;
      if (motif == 1) on = std::fabs(fx) + std::fabs(fy) < 0.28;
      if (motif == 2) on = (std::fabs(fx) < 0.12) != (std::fabs(fy) < 0.12);
      const Colour c = on ? figure : ground;
      cv::Vec3f& p = out(y, x);
      p = pixel({c[0] * p[0], c[1] * p[1], c[2] * p[2]});
    }
  return out;
}

cv::Mat3f planks_texture(Rng& rng, int size, const Colour& base, int planks) {
  // Grain streaks run along the planks (x): few noise cells along x, many across.
  const cv::Mat1f grain = periodic_noise(rng, size, 4, size / 4);
  const cv::Mat1f blotch = fractal_noise(rng, size, 2, 2, 2);
  std::vector<double> offset(static_cast<std::size_t>(planks));
  std::vector<int> joints(static_cast<std::size_t>(planks));
  std::vector<double> tone(static_cast<std::size_t>(planks * 2));
  for (int r = 0; r < planks; ++r) {
    offset[r] = rng.uniform(0.0, size);
    joints[r] = 1 + static_cast<int>(rng.below(2));  // boards of 1 m or 0.5 m
    for (int s = 0; s < 2; ++s) tone[static_cast<std::size_t>(2 * r + s)] = rng.uniform(0.82, 1.12);
  }
  cv::Mat3f out(size, size);
  for (int y = 0; y < size; ++y) {
    const int row = std::min(planks - 1, y * planks / size);
    const bool seam = (y * planks) % size < planks;  // first pixel row of a plank
    for (int x = 0; x < size; ++x) {
      const double length = static_cast<double>(size) / joints[row];
      const double along = std::fmod(x + offset[row], static_cast<double>(size));
      const int board = static_cast<int>(along / length);
      const bool joint = std::fmod(along, length) < 1.0;
      double f = tone[static_cast<std::size_t>(2 * row + board % 2)] * (0.86 + 0.22 * grain(y, x)) *
                 (0.95 + 0.1 * blotch(y, x));
      if (seam || joint) f *= 0.62;
      out(y, x) = pixel(scaled(base, f));
    }
  }
  return out;
}

cv::Mat3f tiles_texture(Rng& rng, int size, const Colour& a, const Colour& b, const Colour& grout, int tiles) {
  const cv::Mat1f noise = fractal_noise(rng, size, 4, 4, 2);
  std::vector<double> tone(static_cast<std::size_t>(tiles * tiles));
  for (auto& t : tone) t = rng.uniform(0.95, 1.05);
  const int line = std::max(1, size / 128);
  cv::Mat3f out(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const int tx = x * tiles / size, ty = y * tiles / size;
      const bool in_grout = (x - tx * size / tiles) < line || (y - ty * size / tiles) < line;
      if (in_grout) {
        out(y, x) = pixel(grout);
        continue;
      }
      const Colour& c = ((tx + ty) % 2 == 1) ? b : a;
      out(y, x) = pixel(scaled(c, tone[static_cast<std::size_t>(ty * tiles + tx)] * (0.96 + 0.08 * noise(y, x))));
    }
  return out;
}

cv::Mat3f grain_texture(Rng& rng, int size, const Colour& base) {
  const cv::Mat1f warp = periodic_noise(rng, size, 3, 3);
  const cv::Mat1f streaks = periodic_noise(rng, size, 2, size / 8);
  const int rings = 5 + static_cast<int>(rng.below(5));
  cv::Mat3f out(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double phase = kTau * (rings * static_cast<double>(y) / size + 0.8 * warp(y, x));
      const double f = 0.9 + 0.07 * std::sin(phase) + 0.1 * (streaks(y, x) - 0.5);
      out(y, x) = pixel(scaled(base, f));
    }
  return out;
}

cv::Mat3f fabric_texture(Rng& rng, int size, const Colour& base) {
  const cv::Mat1f noise = fractal_noise(rng, size, 4, 4, 2);
  const int weave = 2 + static_cast<int>(rng.below(2));
  cv::Mat3f out(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool thread = ((x / weave) + (y / weave)) % 2 == 0;
      out(y, x) = pixel(scaled(base, (thread ? 1.03 : 0.95) * (0.94 + 0.12 * noise(y, x))));
    }
  return out;
}

cv::Mat3f rug_texture(Rng& rng, int size, const Colour& a, const Colour& b, const Colour& c) {
  // Bands across the rug in three colours, with a zig-zag in the widest one.
  const Colour colours[3] = {a, b, c};
  std::vector<int> band_colour;
  std::vector<int> band_end;
  int y = 0;
  while (y < size) {
    const int width = std::min(size - y, static_cast<int>(size * rng.uniform(0.06, 0.25)));
    y += std::max(2, width);
    band_end.push_back(std::min(y, size));
    band_colour.push_back(static_cast<int>(rng.below(3)));
  }
  const cv::Mat1f noise = fractal_noise(rng, size, 8, 8, 2);
  const int teeth = 4 + 2 * static_cast<int>(rng.below(3));
  cv::Mat3f out(size, size);
  std::size_t band = 0;
  for (int yy = 0; yy < size; ++yy) {
    while (yy >= band_end[band]) ++band;
    const int band_start = band == 0 ? 0 : band_end[band - 1];
    const double inside = static_cast<double>(yy - band_start) / std::max(1, band_end[band] - band_start);
    for (int x = 0; x < size; ++x) {
      const double zig = std::fabs(std::fmod(static_cast<double>(x) * teeth / size, 1.0) - 0.5) * 2.0;
      int k = band_colour[band];
      if (std::fabs(inside - 0.5) < 0.25 * zig) k = (k + 1) % 3;
      out(yy, x) = pixel(scaled(colours[k], 0.9 + 0.2 * noise(yy, x)));
    }
  }
  return out;
}

cv::Mat3f stone_texture(Rng& rng, int size, const Colour& base) {
  const cv::Mat1f noise = fractal_noise(rng, size, 4, 4, 3);
  const cv::Mat1f fleck = periodic_noise(rng, size, size / 4, size / 4);
  cv::Mat3f out(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      double f = 0.88 + 0.2 * noise(y, x);
      if (fleck(y, x) > 0.8) f *= 0.7;
      if (fleck(y, x) < 0.12) f *= 1.12;
      out(y, x) = pixel(scaled(base, f));
    }
  return out;
}

cv::Mat3f books_texture(Rng& rng, int size) {
  std::vector<int> ends;
  std::vector<Colour> colours;
  for (int x = 0; x < size;) {
    x = std::min(size, x + 2 + static_cast<int>(rng.below(6)));
    ends.push_back(x);
    colours.push_back(random_hsv(rng, 0, 360, 0.3, 0.8, 0.25, 0.85));
  }
  const cv::Mat1f noise = fractal_noise(rng, size, 4, 4, 2);
  cv::Mat3f out(size, size);
  std::size_t k = 0;
  for (int x = 0; x < size; ++x) {
    while (x >= ends[k]) ++k;
    const bool edge = x == ends[k] - 1;
    for (int y = 0; y < size; ++y) {
      // A lighter label band on some spines.
      const bool label = k % 3 == 0 && (y % (size / 4)) > size / 10 && (y % (size / 4)) < size / 7;
      const double f = (edge ? 0.6 : 1.0) * (label ? 1.35 : 1.0) * (0.92 + 0.16 * noise(y, x));
      out(y, x) = pixel(scaled(colours[k], f));
    }
  }
  return out;
}

cv::Mat3f painting_texture(Rng& rng, int size) {
  const double hue = rng.uniform(0, 360);
  auto colour = [&] {
    const double h = hue + rng.uniform(-60, 60);
    const double opposite = rng.chance(0.3) ? 180 : 0;
    const double sat = rng.uniform(0.3, 0.9);
    return hsv(h + opposite, sat, rng.uniform(0.25, 0.95));
  };
  cv::Mat3b canvas(size, size, cv::Vec3b(0, 0, 0));
  auto scalar = [](const Colour& c) { return cv::Scalar(255 * c[0], 255 * c[1], 255 * c[2]); };
  canvas.setTo(scalar(colour()));
  const int shapes = 3 + static_cast<int>(rng.below(6));
  for (int i = 0; i < shapes; ++i) {
    const int cx = static_cast<int>(rng.below(size));
    const cv::Point centre(cx, static_cast<int>(rng.below(size)));
    const int r = static_cast<int>(size * rng.uniform(0.08, 0.35));
    if (rng.chance(0.5))
      cv::circle(canvas, centre, r, scalar(colour()), cv::FILLED, cv::LINE_8);
    else {
      const cv::Rect box(centre.x - r, centre.y - r / 2, 2 * r, r + static_cast<int>(rng.below(r + 1)));
      cv::rectangle(canvas, box, scalar(colour()), cv::FILLED, cv::LINE_8);
    }
  }
  cv::Mat3f out;
  canvas.convertTo(out, CV_32FC3, 1.0 / 255.0);
  return out;
}

cv::Mat3f window_view_texture(Rng& rng, int size) {
  // Sky fading to the horizon, a few soft clouds, and a skyline or hills below.
  const Colour zenith = random_hsv(rng, 195, 225, 0.35, 0.7, 0.75, 0.95);
  const Colour horizon = mix(zenith, {0.95, 0.95, 0.97}, 0.6);
  const double ground_line = rng.uniform(0.62, 0.8);
  const Colour ground = rng.chance(0.5) ? random_hsv(rng, 80, 140, 0.3, 0.6, 0.35, 0.6)
                                        : random_hsv(rng, 20, 40, 0.12, 0.12, 0.4, 0.6);
  struct Cloud { double x, y, rx, ry; };
  std::vector<Cloud> clouds(2 + rng.below(4));
  for (auto& c : clouds) c = {rng.uniform(), rng.uniform(0.08, 0.45), rng.uniform(0.08, 0.2), rng.uniform(0.03, 0.07)};
  std::vector<double> skyline(16);
  for (auto& h : skyline) h = rng.uniform(0.0, 0.25);
  cv::Mat3f out(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size, v = (y + 0.5) / size;  // v grows downwards in the image
      Colour c = mix(zenith, horizon, std::min(1.0, v / ground_line));
      for (const Cloud& cl : clouds) {
        const double dx = (u - cl.x) / cl.rx, dy = (v - cl.y) / cl.ry;
        const double d = dx * dx + dy * dy;
        if (d < 1.0) c = mix(c, {1, 1, 1}, 0.85 * (1.0 - d));
      }
      const double top = ground_line - skyline[static_cast<std::size_t>(u * 16) % 16];
      if (v > top) c = scaled(ground, v > ground_line ? 1.0 : 0.8);
      out(y, x) = pixel(c);
    }
  return out;
}

std::string encode_png(const cv::Mat3f& rgb) {
  cv::Mat3b bytes, bgr;
  rgb.convertTo(bytes, CV_8UC3, 255.0);
  cv::cvtColor(bytes, bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> buffer;
  if (!cv::imencode(".png", bgr, buffer, {cv::IMWRITE_PNG_COMPRESSION, 6}))
    fail("cannot encode a texture as PNG");
  return std::string(buffer.begin(), buffer.end());
}

}  // namespace hernav::scenegen
