// A room's look: the materials of its shell and furniture and the textures they name. Every
// room draws its own colours, patterns and textures from its seed.
#pragma once
#include <opencv2/core.hpp>

#include <map>
#include <string>
#include <vector>

#include "hernav/core/rng.hpp"
#include "furniture.hpp"

namespace hernav::scenegen {

struct RoomStyle {
  Material floor, ceiling, skirting;
  Material walls[4];            // each wall its own colour or pattern, so headings look different
  Palette palette;
  std::vector<Material> canvases;  // one per painting
  std::vector<Material> views;     // one per window
  Material mat;                    // bath mats
  std::map<std::string, cv::Mat3f> textures;  // by file stem
};

// Texture size in pixels for one metre (and for fitted pictures).
inline constexpr int kTextureSize = 128;

RoomStyle make_style(const std::string& category, Rng& rng);

}  // namespace hernav::scenegen
