#include "hernav/rl/figures.hpp"

#include <cmath>
#include <deque>
#include <opencv2/imgproc.hpp>

#include "hernav/report/plot.hpp"
#include "hernav/sim/top_down_map.hpp"

namespace hernav::rl {
namespace {

const cv::Scalar kSuccess(60, 160, 60), kCollision(50, 50, 210), kTimeout(40, 160, 230);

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
  report::LinePlot rates;
  rates.title = "training episodes (rolling mean of 100) and greedy evaluations";
  rates.x_label = "episode";
  rates.y_label = "rate";
  rates.y_min = 0;
  rates.y_max = 1;
  rates.series = {{"success", x, s, report::palette(2)},
                  {"failure", x, failure, report::palette(3)},
                  {"F1", x, f1, report::palette(4)},
                  {"greedy success", ex, es, report::palette(0)}};
  rates.save(folder / "learning_curves.png");

  report::LinePlot r;
  r.title = "success / failure ratio (rolling mean of 100 episodes)";
  r.x_label = "episode";
  r.y_label = "ratio";
  r.series = {{"success / failure", x, ratio, report::palette(1)}};
  r.save(folder / "success_ratio.png");

  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < log.loss.size(); ++i)
    if (std::isfinite(log.loss[i])) lx.push_back(log.episode[i]), ly.push_back(log.loss[i]);
  report::LinePlot loss;
  loss.title = "TD loss (mean over each episode's updates)";
  loss.x_label = "episode";
  loss.y_label = "loss";
  loss.log_y = true;
  loss.series = {{"loss", lx, ly, report::palette(0)}, {"rolling mean of 100", lx, rolling_mean(ly, 100), report::palette(1)}};
  loss.save(folder / "loss.png");
}

void plot_evaluation(const std::vector<EpisodeOutcome>& outcomes, const EvalMetrics& metrics,
                     const std::vector<std::shared_ptr<const sim::SceneWorld>>& worlds, double agent_height,
                     const std::filesystem::path& folder, int trajectories) {
  report::BarPlot steps;
  steps.title = "steps per evaluation episode";
  steps.x_label = "episode";
  steps.y_label = "steps";
  steps.legend = {{"success", kSuccess}, {"collision", kCollision}, {"time-out", kTimeout}};
  for (const auto& o : outcomes)
    steps.bars.push_back({"", double(o.steps), o.success ? kSuccess : o.collision ? kCollision : kTimeout});
  steps.save(folder / "steps.png");

  static const char* names[] = {"ahead", "left", "right", "back", "step left", "step right"};
  report::BarPlot actions;
  actions.title = "actions taken in evaluation";
  actions.y_label = "times";
  for (std::size_t a = 0; a < metrics.action_counts.size(); ++a)
    actions.bars.push_back({a < 6 ? names[a] : std::to_string(a), double(metrics.action_counts[a]), report::palette(int(a))});
  actions.save(folder / "actions.png");

  // Trajectories of the first episodes in the first scene, on its map.
  if (worlds.empty() || outcomes.empty()) return;
  const sim::SceneWorld& world = *worlds[0];
  sim::TopDownMap map = sim::draw_top_down_map(world, agent_height, 60.0);
  int drawn = 0;
  for (const auto& o : outcomes) {
    if (o.scene != 0 || drawn >= trajectories) continue;
    const cv::Scalar color = o.success ? kSuccess : o.collision ? kCollision : kTimeout;
    std::vector<cv::Point> line;
    for (const int pose : o.poses) {
      const cv::Point2f p = map.projection.to_pixel(world.grid->position(sim::NavGrid::pose_cell(pose)));
      line.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
    }
    cv::polylines(map.image, line, false, color, 2, cv::LINE_AA);
    cv::circle(map.image, line.front(), 5, cv::Scalar(200, 90, 30), cv::FILLED, cv::LINE_AA);
    const cv::Point2f goal = map.projection.to_pixel(world.grid->position(o.goal_cell));
    cv::drawMarker(map.image, goal, cv::Scalar(20, 20, 20), cv::MARKER_STAR, 14, 2, cv::LINE_AA);
    ++drawn;
  }
  cv::putText(map.image, "start: blue dot, goal: star; green success, red collision, orange time-out",
              {8, map.image.rows - 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  report::write_png(folder / "trajectories.png", map.image);
}

}  // namespace hernav::rl
