#include "hernav/rl/figures.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <opencv2/imgproc.hpp>

#include "hernav/plot/plot.hpp"
#include "hernav/sim/top_down_map.hpp"

namespace hernav::rl {
namespace {

const cv::Scalar kSuccess(60, 160, 60), kCollision(50, 50, 210), kTimeout(40, 160, 230), kStopped(170, 70, 150);

cv::Scalar outcome_color(const task::EpisodeRecord& o) {
  return o.success ? kSuccess : o.collision ? kCollision : o.stopped_away ? kStopped : kTimeout;
}

constexpr std::size_t kTrajectoryScenes = 4;  // maps drawn side by side in trajectories.png

// One scene's top-down map with up to `count` of its evaluation episodes drawn (start dot, goal
// star, the path coloured by outcome), titled with the scene's index when there are several.
cv::Mat draw_trajectories(const sim::SceneWorld& world, int scene, const std::vector<task::EpisodeRecord>& outcomes,
                          double agent_height, int count, bool titled) {
  sim::TopDownMap map = sim::draw_top_down_map(world, agent_height, 60.0);
  int drawn = 0;
  for (const auto& o : outcomes) {
    if (o.episode.scene != scene || drawn >= count || o.poses.empty()) continue;
    const cv::Scalar color = outcome_color(o);
    std::vector<cv::Point> line;
    for (const int pose : o.poses) {
      const cv::Point2f p = map.projection.to_pixel(world.grid->position(sim::NavGrid::pose_cell(pose)));
      line.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
    }
    cv::polylines(map.image, line, false, color, 2, cv::LINE_AA);
    cv::circle(map.image, line.front(), 5, cv::Scalar(200, 90, 30), cv::FILLED, cv::LINE_AA);
    const cv::Point2f goal = map.projection.to_pixel(world.grid->position(o.episode.goal_cell));
    cv::drawMarker(map.image, goal, cv::Scalar(20, 20, 20), cv::MARKER_STAR, 14, 2, cv::LINE_AA);
    ++drawn;
  }
  if (!titled) return map.image;
  cv::Mat tile;
  cv::copyMakeBorder(map.image, tile, 22, 0, 0, 0, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
  cv::putText(tile, "scene " + std::to_string(scene) + " (" + std::to_string(drawn) + " episodes)", {6, 16},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  return tile;
}

// The tiles in a row (padded to the tallest) over a two-line legend, the image widened to the
// legend where one small room's map is narrower.
cv::Mat side_by_side_with_legend(const std::vector<cv::Mat>& tiles, bool stop_action) {
  int height = 0;
  for (const auto& t : tiles) height = std::max(height, t.rows);
  std::vector<cv::Mat> row;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    cv::Mat padded;
    cv::copyMakeBorder(tiles[i], padded, 0, height - tiles[i].rows, 0, i + 1 < tiles.size() ? 8 : 0,
                       cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
    row.push_back(padded);
  }
  cv::Mat image;
  cv::hconcat(row, image);
  const char* lines[] = {"start: blue dot, goal: star",
                         stop_action ? "path: green success, red collision, orange time-out, violet stopped away"
                                     : "path: green success, red collision, orange time-out"};
  constexpr double kScale = 0.42;
  int legend_width = 0;
  for (const char* line : lines) {
    int baseline = 0;
    legend_width = std::max(legend_width, cv::getTextSize(line, cv::FONT_HERSHEY_SIMPLEX, kScale, 1, &baseline).width);
  }
  const int widen = std::max(0, 6 + legend_width + 6 - image.cols);
  cv::copyMakeBorder(image, image, 0, 40, 0, widen, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
  for (int k = 0; k < 2; ++k)
    cv::putText(image, lines[k], {6, image.rows - 26 + 18 * k}, cv::FONT_HERSHEY_SIMPLEX, kScale,
                cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  return image;
}

std::vector<double> rolling_mean(const std::vector<double>& v, std::size_t window) {
  std::vector<double> out;
  double sum = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sum += v[i];
    if (i >= window) sum -= v[i - window];
    out.push_back(sum / double(std::min(i + 1, window)));
  }
  return out;
}

}  // namespace

void plot_training(const TrainingLog& log, const std::filesystem::path& folder) {
  std::vector<double> x, success, collision;
  for (std::size_t i = 0; i < log.episode.size(); ++i) {
    x.push_back(log.episode[i]);
    success.push_back(log.success[i]);
    collision.push_back(log.collision[i] && !log.success[i]);
  }
  const auto s = rolling_mean(success, 100);
  std::vector<double> failure, ratio, f1;
  const auto c = rolling_mean(collision, 100);
  for (std::size_t i = 0; i < s.size(); ++i) {
    failure.push_back(1.0 - s[i]);
    ratio.push_back(failure.back() > 0 ? s[i] / failure.back() : NAN);
    const double precision = s[i] + c[i] > 0 ? s[i] / (s[i] + c[i]) : 0;
    f1.push_back(precision + s[i] > 0 ? 2 * precision * s[i] / (precision + s[i]) : 0);
  }
  std::vector<double> ex, es;
  for (std::size_t i = 0; i < log.eval_episode.size(); ++i) ex.push_back(log.eval_episode[i]), es.push_back(log.eval_success[i]);
  plot::LinePlot rates;
  rates.title = "training episodes (rolling mean of 100) and greedy evaluations";
  rates.x_label = "episode";
  rates.y_label = "rate";
  rates.y_min = 0;
  rates.y_max = 1;
  rates.series = {{"success", x, s, plot::palette(2)},
                  {"failure", x, failure, plot::palette(3)},
                  {"F1", x, f1, plot::palette(4)},
                  {"greedy success", ex, es, plot::palette(0)}};
  rates.save(folder / "learning_curves.png");

  plot::LinePlot r;
  r.title = "success / failure ratio (rolling mean of 100 episodes)";
  r.x_label = "episode";
  r.y_label = "ratio";
  r.series = {{"success / failure", x, ratio, plot::palette(1)}};
  r.save(folder / "success_ratio.png");

  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < log.loss.size(); ++i)
    if (std::isfinite(log.loss[i])) lx.push_back(log.episode[i]), ly.push_back(log.loss[i]);
  plot::LinePlot loss;
  loss.title = "TD loss (mean over each episode's updates)";
  loss.x_label = "episode";
  loss.y_label = "loss";
  loss.log_y = true;
  loss.series = {{"loss", lx, ly, plot::palette(0)}, {"rolling mean of 100", lx, rolling_mean(ly, 100), plot::palette(1)}};
  loss.save(folder / "loss.png");
}

void plot_evaluation(const std::vector<task::EpisodeRecord>& outcomes, const task::EvalMetrics& metrics,
                     const std::vector<std::shared_ptr<const sim::SceneWorld>>& worlds, double agent_height,
                     const std::filesystem::path& folder, int stop_action, int trajectories) {
  plot::BarPlot steps;
  steps.title = "steps per evaluation episode";
  steps.x_label = "episode";
  steps.y_label = "steps";
  steps.legend = {{"success", kSuccess}, {"collision", kCollision}, {"time-out", kTimeout}};
  if (stop_action >= 0) steps.legend.push_back({"stopped away", kStopped});
  for (const auto& o : outcomes) steps.bars.push_back({"", double(o.steps), outcome_color(o)});
  steps.save(folder / "steps.png");

  static const char* names[] = {"ahead", "left", "right", "back", "step left", "step right"};
  plot::BarPlot actions;
  actions.title = "actions taken in evaluation";
  actions.y_label = "times";
  for (std::size_t a = 0; a < metrics.action_counts.size(); ++a) {
    const std::string name = int(a) == stop_action ? "stop" : a < 6 ? names[a] : std::to_string(a);
    actions.bars.push_back({name, double(metrics.action_counts[a]), plot::palette(int(a))});
  }
  actions.save(folder / "actions.png");

  // Trajectories on the maps of the first scenes the evaluation visited, side by side.
  std::vector<int> scenes;
  for (const auto& o : outcomes)
    if (std::find(scenes.begin(), scenes.end(), o.episode.scene) == scenes.end() && scenes.size() < kTrajectoryScenes &&
        o.episode.scene >= 0 && o.episode.scene < int(worlds.size()))
      scenes.push_back(o.episode.scene);
  if (scenes.empty()) return;
  const int per_scene = std::max(3, (trajectories + int(scenes.size()) - 1) / int(scenes.size()));
  std::vector<cv::Mat> tiles;
  for (const int scene : scenes) tiles.push_back(draw_trajectories(*worlds[std::size_t(scene)], scene, outcomes,
                                                                   agent_height, per_scene, scenes.size() > 1));
  plot::write_png(folder / "trajectories.png", side_by_side_with_legend(tiles, stop_action >= 0));
}

}  // namespace hernav::rl
