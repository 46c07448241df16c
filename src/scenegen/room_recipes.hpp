// What goes into each category of room, and in which order it is placed: doors and windows
// first (so nothing blocks them), then the big pieces, then the small ones.
#pragma once
#include <string>

#include "hernav/core/rng.hpp"
#include "room_layout.hpp"
#include "room_style.hpp"

namespace hernav::scenegen {

// Furnishes `layout` (an empty room `height` metres high) as a room of `category`.
void furnish(const std::string& category, Rng& rng, RoomLayout& layout, const RoomStyle& style, double height);

}  // namespace hernav::scenegen
