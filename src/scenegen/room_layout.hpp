// Placing furniture in a rectangular room without overlaps, keeping the free floor connected for
// an agent of a given radius, and picking a start cell with room around it.
//
// The room's inner floor is x in [-W/2, W/2], z in [-D/2, D/2]. Walls are numbered 0: z = -D/2,
// 1: x = +W/2, 2: z = +D/2, 3: x = -W/2. A model turned by q quarter turns maps its local +z
// (its front) to (sin 90q, cos 90q), the scene file's rotation_deg [0, 90q, 0].
#pragma once
#include <memory>
#include <vector>

#include "hernav/core/rng.hpp"
#include "procedural_model.hpp"

namespace hernav::scenegen {

struct Rect {
  double x0 = 0, z0 = 0, x1 = 0, z1 = 0;
};

// A model in the room: origin at (x, floor, z), turned about y.
struct Placement {
  std::shared_ptr<const Model> model;
  double x = 0, y = 0, z = 0;
  int quarter_turns = 0;
  bool collide = true;
  bool floor_cover = false;  // rugs and mats: they overlap furniture, never each other
  Box3 box;                  // world bounds
  Box3 keepout;              // world bounds plus the clearance the object needs around it
};

// One model of a group, posed in the group's frame. For a group against a wall the frame's
// origin is on the wall's inner face, +z points into the room and +x runs along the wall.
struct Member {
  std::shared_ptr<const Model> model;
  double x = 0, z = 0;
  double y = 0;  // raised onto something (a plant on a sideboard)
  int quarter_turns = 0;
  bool collide = true;
  bool floor_cover = false;
  double front = 0, back = 0, side = 0;  // clearance in the model's own frame (+z is its front)
};
using Group = std::vector<Member>;

// The member against the group's back (z = 0), its middle at x along the wall.
Member against_back(std::shared_ptr<const Model> model, double x = 0.0, double gap = 0.01);

class RoomLayout {
 public:
  RoomLayout(double width, double depth, double height, double agent_radius, double passage);

  double width() const { return width_; }
  double depth() const { return depth_; }
  double wall_length(int wall) const { return wall % 2 == 0 ? width_ : depth_; }

  // The group with its back on wall `wall`, its frame's origin `s` along the wall from the
  // wall's middle. False (and nothing placed) when it overlaps, leaves the room, or cuts the floor.
  bool place_on_wall(const Group& group, int wall, double s);
  // Free-standing: the frame's origin at (x, z), turned by quarter_turns.
  bool place_at(const Group& group, double x, double z, int quarter_turns);

  // Random tries of the above. `corner`: push the group into either end of the wall. The spot
  // used is returned through `wall_out` and `s_out` when given.
  bool place_on_some_wall(Rng& rng, const Group& group, const std::vector<int>& walls, int tries, bool corner = false,
                          int* wall_out = nullptr, double* s_out = nullptr);
  bool place_somewhere(Rng& rng, const Group& group, int tries, double wall_margin);
  // Places without any check (ceiling lamps and the like).
  void place_unchecked(const Group& group, double x, double z, int quarter_turns);

  // Where a group frame's point lands: wall frame -> world.
  void wall_frame(int wall, double s, double& ox, double& oz, int& quarter_turns) const;
  // The extent of a group along its frame's x axis.
  static void group_span(const Group& group, double& x0, double& x1);

  const std::vector<Placement>& placements() const { return placements_; }

  // Footprints of everything the agent can bump into (colliding parts below its height).
  std::vector<Rect> obstacles() const;
  // The free spot farthest from walls and obstacles (clearance returned), in the main free area.
  bool choose_start(double& x, double& z, double& clearance) const;
  // Cells of a grid laid out from (sx, sz) that the agent reaches from there in 4-connected
  // moves; an estimate of the simulator's flood fill from footprints.
  int estimate_reachable(double grid, double sx, double sz) const;

 private:
  std::vector<Placement> realise(const Group& group, double ox, double oz, int quarter_turns) const;
  bool fits(const std::vector<Placement>& candidate) const;
  bool floor_stays_connected(const std::vector<Placement>& candidate) const;
  double clearance_at(double x, double z, const std::vector<Rect>& rects) const;

  double width_, depth_, height_, agent_radius_, passage_;
  std::vector<Placement> placements_;
};

}  // namespace hernav::scenegen
