#include "hernav/rl/training_log.hpp"

#include <cmath>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/run_files.hpp"

namespace hernav::rl {
namespace {

template <class T>
void put(nn::Checkpoint& c, const std::string& name, const std::vector<T>& v) {
  c.put_array<T>(name, v, {static_cast<std::int64_t>(v.size())});
}

template <class T>
void get(const nn::Checkpoint& c, const std::string& name, std::vector<T>& v) {
  v.resize(static_cast<std::size_t>(c.get(name).shape.at(0)));
  c.read_array<T>(name, v);
}

std::string number(double v) { return std::isfinite(v) ? cat(v) : std::string(); }

}  // namespace

void TrainingLog::add_episode(int number_, const task::EpisodeRecord& o, double eps, double mean_loss) {
  episode.push_back(number_);
  steps.push_back(o.steps);
  success.push_back(o.success);
  collision.push_back(o.collision);
  episode_return.push_back(o.episode_return);
  epsilon.push_back(eps);
  loss.push_back(mean_loss);
}

void TrainingLog::add_eval(int number_, const task::EvalMetrics& m) {
  eval_episode.push_back(number_);
  eval_success.push_back(m.success_rate);
  eval_collision.push_back(m.collision_rate);
  eval_timeout.push_back(m.timeout_rate);
  eval_spl.push_back(m.spl);
  eval_f1.push_back(m.f1);
  eval_steps.push_back(m.mean_steps_success);
}

void TrainingLog::write_csv(const std::filesystem::path& run_dir) const {
  std::string train = "episode,return,steps,success,collision,epsilon,loss\n";
  for (std::size_t i = 0; i < episode.size(); ++i)
    train += cat(episode[i], ",", episode_return[i], ",", steps[i], ",", success[i], ",", collision[i], ",", epsilon[i],
                 ",", number(loss[i]), "\n");
  write_file_atomic(RunFiles(run_dir).train_log(), train);
  std::string eval = "episode,success_rate,collision_rate,timeout_rate,spl,f1,mean_steps_success\n";
  for (std::size_t i = 0; i < eval_episode.size(); ++i)
    eval += cat(eval_episode[i], ",", eval_success[i], ",", eval_collision[i], ",", eval_timeout[i], ",", eval_spl[i],
                ",", eval_f1[i], ",", number(eval_steps[i]), "\n");
  write_file_atomic(RunFiles(run_dir).eval_log(), eval);
}

void TrainingLog::save(nn::Checkpoint& c) const {
  put(c, "log.episode", episode);
  put(c, "log.steps", steps);
  put(c, "log.success", success);
  put(c, "log.collision", collision);
  put(c, "log.return", episode_return);
  put(c, "log.epsilon", epsilon);
  put(c, "log.loss", loss);
  put(c, "log.eval_episode", eval_episode);
  put(c, "log.eval_success", eval_success);
  put(c, "log.eval_collision", eval_collision);
  put(c, "log.eval_timeout", eval_timeout);
  put(c, "log.eval_spl", eval_spl);
  put(c, "log.eval_f1", eval_f1);
  put(c, "log.eval_steps", eval_steps);
}

void TrainingLog::load(const nn::Checkpoint& c) {
  get(c, "log.episode", episode);
  get(c, "log.steps", steps);
  get(c, "log.success", success);
  get(c, "log.collision", collision);
  get(c, "log.return", episode_return);
  get(c, "log.epsilon", epsilon);
  get(c, "log.loss", loss);
  get(c, "log.eval_episode", eval_episode);
  get(c, "log.eval_success", eval_success);
  get(c, "log.eval_collision", eval_collision);
  get(c, "log.eval_timeout", eval_timeout);
  get(c, "log.eval_spl", eval_spl);
  get(c, "log.eval_f1", eval_f1);
  get(c, "log.eval_steps", eval_steps);
  const std::size_t n = episode.size();
  for (const std::size_t m : {steps.size(), success.size(), collision.size(), episode_return.size(), epsilon.size(), loss.size()})
    if (m != n) fail("checkpoint: the training log's columns differ in length");
}

}  // namespace hernav::rl
