#include "hernav/task/episode_table.hpp"

#include <algorithm>
#include <cmath>

#include "hernav/core/error.hpp"
#include "hernav/core/json_writer.hpp"
#include "hernav/sim/nav_grid.hpp"

namespace hernav::task {
namespace {

// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

long cells(double metres, double grid_size) { return std::lround(metres / grid_size); }

// The episode's share of SPL (measures.cpp's rule): l / max(l, p) when it succeeded, else 0.
double spl_of(const EpisodeRecord& r) {
  const double l = r.episode.shortest_path_m;
  if (!r.success || !std::isfinite(l)) return 0;
  return l <= 0 ? 1.0 : l / std::max(l, r.path_m);
}

}  // namespace

const char* outcome_name(const EpisodeRecord& r) {
  return r.success ? "success" : r.collision ? "collision" : r.stopped_away ? "stopped" : "timeout";
}

std::string episode_table_csv(const std::vector<EpisodeRecord>& thesis, const std::vector<EpisodeRecord>& collisions_not_fatal,
                              const std::vector<std::filesystem::path>& rooms, double grid_size) {
  if (thesis.size() != collisions_not_fatal.size())
    fail("episodes.csv: ", thesis.size(), " episodes under the thesis's rule and ", collisions_not_fatal.size(),
         " with collisions not fatal");
  std::string out =
      "episode,scene,room,start_cell,start_heading,goal_cell,goal_x,goal_z,previous_action,geodesic_m,euclidean_m,"
      "shortest_path_m,outcome,steps,cells_moved,first_collision_step,outcome_collisions_not_fatal,"
      "steps_collisions_not_fatal,cells_moved_collisions_not_fatal,spl,spl_collisions_not_fatal\n";
  for (std::size_t i = 0; i < thesis.size(); ++i) {
    const EpisodeRecord &t = thesis[i], &n = collisions_not_fatal[i];
    const EpisodeSpec& e = t.episode;
    out += cat(i, ",", e.scene, ",", csv_field(rooms.at(static_cast<std::size_t>(e.scene)).generic_string()), ",",
               sim::NavGrid::pose_cell(e.start_pose), ",", sim::NavGrid::pose_heading(e.start_pose), ",", e.goal_cell,
               ",", json_number(e.goal.x()), ",", json_number(e.goal.y()), ",", e.previous_action, ",",
               json_number(e.geodesic_m), ",", json_number(e.euclidean_m), ",", json_number(e.shortest_path_m), ",",
               outcome_name(t), ",", t.steps, ",", cells(t.path_m, grid_size), ",", n.first_collision_step, ",",
               outcome_name(n), ",", n.steps, ",", cells(n.path_m, grid_size), ",", json_number(spl_of(t)), ",",
               json_number(spl_of(n)), "\n");
  }
  return out;
}

}  // namespace hernav::task
