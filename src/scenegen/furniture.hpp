// Builders for the furniture, fittings and room shell of generated scenes, each made of boxes
// and cylinders. A piece's footprint is centred on its origin, its front faces +z and its feet
// stand on y = 0; wall fittings (paintings, cabinets) carry their height above the floor.
#pragma once
#include <vector>

#include "hernav/core/rng.hpp"
#include "procedural_model.hpp"

namespace hernav::scenegen {

// The materials one room's furniture is made of.
struct Palette {
  Material wood, wood_dark, fabric, fabric_alt, linen, metal, cabinet, carcass, counter_top, appliance, dark,
      screen, ceramic, glass, mirror, leaf, leaf_alt, pot, soil, shade, rug, towel, frame, door, spines;
  std::vector<Material> books;
};

// Rounds to 5 mm: dimensions read well in the mesh files.
double mm5(double v);
double draw(Rng& rng, double lo, double hi);

// Room shell (world coordinates): floor and ceiling over the inner rectangle, wall w on side w
// (0: z = -D/2, 1: x = +W/2, 2: z = +D/2, 3: x = -W/2) with a skirting board.
Model floor_slab(double width, double depth, const Material& m);
Model ceiling_slab(double width, double depth, double height, const Material& m);
Model wall_slab(int wall, double width, double depth, double height, const Material& m, const Material& skirting);

// Living room.
Model sofa(Rng& rng, const Palette& p, double width);
Model armchair(Rng& rng, const Palette& p);
Model table(Rng& rng, const Palette& p, const char* kind, double width, double depth, double height);
Model tv_stand(Rng& rng, const Palette& p, double width);
Model tv(Rng& rng, const Palette& p, double width, double base_y);
Model bookshelf(Rng& rng, const Palette& p, double width);
Model sideboard(Rng& rng, const Palette& p, double width);
Model floor_lamp(Rng& rng, const Palette& p);
Model table_lamp(Rng& rng, const Palette& p, double base_y);
Model plant(Rng& rng, const Palette& p, double scale);
Model rug(const char* kind, const Material& m, double width, double depth);
// Wall fittings (thin, at a height).
Model painting(Rng& rng, const Palette& p, const Material& canvas, double width, double height, double bottom);
Model window(Rng& rng, const Palette& p, const Material& view, double width, double height, double sill);
Model door(Rng& rng, const Palette& p);
Model mirror(const Palette& p, double width, double height, double bottom);
// A shelf on brackets with jars on it, and rows of books when `books`.
Model wall_shelf(Rng& rng, const Palette& p, double width, double height, bool books);
Model ceiling_lamp(Rng& rng, const Palette& p, double ceiling);

// Kitchen. Base units are 0.62 m deep and 0.91 m high.
Model counter(Rng& rng, const Palette& p, double width);
Model sink_unit(Rng& rng, const Palette& p, double width);
Model dishwasher(const Palette& p, double width);
Model stove(Rng& rng, const Palette& p, double width);
Model fridge(Rng& rng, const Palette& p, double width);
Model upper_cabinet(Rng& rng, const Palette& p, double width, double bottom);
Model range_hood(const Palette& p, double width);
Model island(Rng& rng, const Palette& p, double width, double depth);
Model stool(Rng& rng, const Palette& p);
Model chair(Rng& rng, const Palette& p);
Model trash_bin(Rng& rng, const Palette& p);
Model pantry(Rng& rng, const Palette& p, double width);

// Bedroom.
Model bed(Rng& rng, const Palette& p, double width, double length);
Model nightstand(Rng& rng, const Palette& p);
Model wardrobe(Rng& rng, const Palette& p, double width);
Model desk(Rng& rng, const Palette& p, double width, double depth);
Model dresser(Rng& rng, const Palette& p, double width);
Model laundry_basket(Rng& rng, const Palette& p);

// Bathroom.
Model bathtub(Rng& rng, const Palette& p, double length, double width);
Model shower(const Palette& p, double size);
Model toilet(Rng& rng, const Palette& p);
Model vanity(Rng& rng, const Palette& p, double width);
Model towel_rack(const Palette& p, double width, double height);
Model wall_cabinet(const Palette& p, double width, double bottom);
Model shelf_unit(Rng& rng, const Palette& p);
Model radiator(Rng& rng, const Palette& p, double width);

}  // namespace hernav::scenegen
