// One episode as data, in the spirit of Habitat's PointNav episodes: the room, the start pose,
// the goal and how far it is. NavTask draws them (or is handed one), so that every agent can be
// measured on the same episodes; the record says what an agent made of one.
#pragma once
#include <Eigen/Core>

#include <vector>

namespace hernav::task {

struct EpisodeSpec {
  int scene = 0;       // index into the task's scene list
  int start_pose = 0;  // grid pose: cell * 4 + heading
  int goal_cell = 0;
  Eigen::Vector2d goal{0, 0};  // the goal cell's (x, z)
  double shortest_path_m = 0;  // the shortest collision-free way to within the success distance
  double geodesic_m = 0;       // the shortest collision-free way to the goal cell itself (Habitat's)
  double euclidean_m = 0;      // the straight line from the start to the goal
  int previous_action = 0;     // what the agent's first input says it did (thesis algorithm 5: random)
};

// What one episode did: its poses and actions, how it ended and the measures taken on the way.
struct EpisodeRecord {
  EpisodeSpec episode;
  std::vector<int> poses;    // every pose visited, the start first
  std::vector<int> actions;  // the action taken at each step
  bool success = false;
  bool collision = false;  // the episode ended in (or, when collisions do not end it, saw) a collision
  bool timeout = false;
  bool stopped_away = false;  // ended by STOP outside the success distance (task.stop_action)
  int steps = 0;
  int first_collision_step = 0;  // 1-based step of the first blocked move; 0: none
  double episode_return = 0;     // sum of rewards under the episode's own goal
  double path_m = 0;             // metres actually moved
};

}  // namespace hernav::task
