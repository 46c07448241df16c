// Procedural textures for generated rooms, made with OpenCV. Every texture repeats seamlessly
// (the renderer samples with GL_REPEAT) and covers one metre, since meshes carry UVs in metres;
// paintings, screens and window views are drawn once for UVs that fit the face.
#pragma once
#include <opencv2/core.hpp>

#include <string>

#include "hernav/core/rng.hpp"
#include "procedural_model.hpp"

namespace hernav::scenegen {

Colour hsv(double hue_deg, double saturation, double value);
// A colour drawn uniformly from hue, saturation and value ranges, in that order. (Draws are
// made one statement at a time throughout: the order of a call's arguments is unspecified.)
Colour random_hsv(Rng& rng, double h_lo, double h_hi, double s_lo, double s_hi, double v_lo, double v_hi);
Colour mix(const Colour& a, const Colour& b, double t);
Colour scaled(const Colour& c, double factor);

// Images are RGB floats in 0..1, `size` x `size` pixels for one metre.
cv::Mat3f paint_texture(Rng& rng, int size, const Colour& base, double variation);
cv::Mat3f stripes_texture(Rng& rng, int size, const Colour& a, const Colour& b, int stripes);
cv::Mat3f wallpaper_texture(Rng& rng, int size, const Colour& ground, const Colour& figure, int repeats);
cv::Mat3f planks_texture(Rng& rng, int size, const Colour& base, int planks);
cv::Mat3f tiles_texture(Rng& rng, int size, const Colour& a, const Colour& b, const Colour& grout, int tiles);
cv::Mat3f grain_texture(Rng& rng, int size, const Colour& base);
cv::Mat3f fabric_texture(Rng& rng, int size, const Colour& base);
cv::Mat3f rug_texture(Rng& rng, int size, const Colour& a, const Colour& b, const Colour& c);
cv::Mat3f stone_texture(Rng& rng, int size, const Colour& base);
// Book spines side by side (vertical stripes of random widths and colours).
cv::Mat3f books_texture(Rng& rng, int size);
// Drawn once over a face (Uv::fit): an abstract picture, and the view out of a window.
cv::Mat3f painting_texture(Rng& rng, int size);
cv::Mat3f window_view_texture(Rng& rng, int size);

// PNG bytes (zlib level 6: level 9 took three times as long for 9 % smaller files; the same
// image always gives the same bytes).
std::string encode_png(const cv::Mat3f& rgb);

}  // namespace hernav::scenegen
