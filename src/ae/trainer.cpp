#include "hernav/ae/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "hernav/ae/ae_checkpoint.hpp"
#include "hernav/ae/augment.hpp"
#include "hernav/ae/frame_dataset.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/json_writer.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/progress.hpp"
#include "hernav/core/run_id.hpp"
#include "hernav/core/stop_request.hpp"
#include "hernav/core/thread_tuner.hpp"
#include "hernav/nn/loss.hpp"
#include "hernav/report/plot.hpp"

namespace hernav::ae {
namespace {

constexpr int kReconImages = 8;

std::vector<const std::uint8_t*> frames_at(const FrameDataset& d, const std::vector<std::size_t>& indices) {
  std::vector<const std::uint8_t*> frames;
  for (const auto i : indices) frames.push_back(d.frame(i));
  return frames;
}

// Indices spread evenly over a split: the same frames at every evaluation.
std::vector<std::size_t> spread(std::size_t size, std::size_t count) {
  count = std::min(size, count);
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < count; ++k) out.push_back(k * size / count);
  return out;
}

// The model on a fixed subset of a split, without augmentation: the mean loss, and the PSNR of
// the reconstructions in dB, pixels back in [0, 1] (the reconstruction clipped there, as a
// picture shows it; the squared error averaged over every pixel and channel: 10 log10(1 / MSE)).
struct SubsetScore {
  double loss = 0;
  double psnr_db = 0;
};

SubsetScore evaluate(Autoencoder<float>& model, const Normalizer& normalizer, const FrameDataset& split,
                     const std::vector<std::size_t>& subset, int batch_size) {
  nn::Tensor<float> x, grad;
  double loss = 0, squared = 0;
  std::size_t images = 0, values = 0;
  const auto& mean = normalizer.mean();
  const auto& stddev = normalizer.stddev();
  for (std::size_t begin = 0; begin < subset.size(); begin += static_cast<std::size_t>(batch_size)) {
    const std::vector<std::size_t> batch(subset.begin() + static_cast<std::ptrdiff_t>(begin),
                                         subset.begin() + static_cast<std::ptrdiff_t>(std::min(subset.size(), begin + static_cast<std::size_t>(batch_size))));
    normalizer.to_input(frames_at(split, batch), split.width, split.height, model.config().resolution, x);
    const auto& y = model.forward(x);
    loss += nn::mse_loss(y, x, grad) * double(batch.size());
    images += batch.size();
    const std::size_t plane = static_cast<std::size_t>(x.dim(2)) * x.dim(3);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const int c = static_cast<int>((i / plane) % 3);
      const double target = x[i] * stddev[c] + mean[c];
      const double shown = std::clamp(y[i] * stddev[c] + mean[c], 0.0f, 1.0f);
      squared += (shown - target) * (shown - target);
    }
    values += x.size();
  }
  return {loss / double(images), 10.0 * std::log10(1.0 / (squared / double(values)))};
}

// Inputs above, reconstructions below (thesis figures 4.5 and 4.6), scaled up to be seen.
void save_reconstructions(Autoencoder<float>& model, const Normalizer& normalizer, const FrameDataset& d,
                          const std::filesystem::path& png) {
  const auto indices = spread(d.size(), kReconImages);
  nn::Tensor<float> x;
  const int r = model.config().resolution;
  normalizer.to_input(frames_at(d, indices), d.width, d.height, r, x);
  const auto& y = model.forward(x);
  const int cell = std::max(128, r);
  cv::Mat grid(2 * cell, cell * static_cast<int>(indices.size()), CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(r * r * 3));
  for (std::size_t i = 0; i < indices.size(); ++i)
    for (int row = 0; row < 2; ++row) {
      const nn::Tensor<float>& source = row == 0 ? x : y;
      normalizer.to_rgb(source.data() + i * static_cast<std::size_t>(3 * r * r), r, rgb.data());
      cv::Mat image(r, r, CV_8UC3, rgb.data()), bgr, big;
      cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
      cv::resize(bgr, big, cv::Size(cell, cell), 0, 0, cv::INTER_NEAREST);
      big.copyTo(grid(cv::Rect(static_cast<int>(i) * cell, row * cell, cell, cell)));
    }
  report::write_png(png, grid);
}

void write_loss_files(const LossHistory& h, const std::filesystem::path& run_dir) {
  std::string csv = "iteration,train_loss,val_loss\n";
  report::Series train{"training loss", {}, {}, report::palette(0)};
  report::Series val{"validation loss", {}, {}, report::palette(1)};
  for (std::size_t i = 0; i < h.iteration.size(); ++i) {
    csv += cat(h.iteration[i], ",", h.train[i], ",");
    if (std::isfinite(h.val[i])) {
      csv += cat(h.val[i]);
      val.x.push_back(double(h.iteration[i]));
      val.y.push_back(h.val[i]);
    }
    csv += "\n";
    train.x.push_back(double(h.iteration[i]));
    train.y.push_back(h.train[i]);
  }
  write_file_atomic(run_dir / "ae_loss.csv", csv);
  // Per-iteration losses are noisy: plot a running mean over 1 % of the run.
  const std::size_t window = std::max<std::size_t>(1, train.y.size() / 100);
  report::Series smooth = train;
  double acc = 0;
  for (std::size_t i = 0; i < train.y.size(); ++i) {
    acc += train.y[i];
    if (i >= window) acc -= train.y[i - window];
    smooth.y[i] = acc / double(std::min(i + 1, window));
  }
  report::LinePlot plot;
  plot.title = "autoencoder reconstruction loss (MSE, normalised pixels)";
  plot.x_label = "iteration";
  plot.y_label = "loss";
  plot.log_y = true;
  plot.series = {smooth, val};
  plot.save(run_dir / "ae_loss.png");
}

}  // namespace

std::filesystem::path latest_checkpoint(const std::filesystem::path& run_dir) { return run_dir / "ae_latest.ckpt"; }

std::string run_id_of(const std::filesystem::path& checkpoint) {
  const nn::Checkpoint c = nn::Checkpoint::load(checkpoint);
  return c.has("lineage.run") ? c.get_text("lineage.run") : "";
}
std::filesystem::path best_checkpoint(const std::filesystem::path& run_dir) { return run_dir / "ae_best.ckpt"; }

TrainSummary train_autoencoder(const AeConfig& config, const std::filesystem::path& dataset_dir,
                               const std::filesystem::path& run_dir, std::uint64_t seed, nn::Precision precision) {
  const auto began = std::chrono::steady_clock::now();
  config.model.validate("ae.model");
  const TrainConfig& tc = config.train;
  const FrameDataset train = FrameDataset::load(split_file(dataset_dir, "train"));
  const FrameDataset val = FrameDataset::load(split_file(dataset_dir, "val"));
  if (train.width != val.width || train.height != val.height)
    fail(dataset_dir.string(), ": train and val frames differ in size (", train.width, "x", train.height, " vs ",
         val.width, "x", val.height, ")");

  Autoencoder<float> model(config.model, seed);
  model.set_precision(precision);
  nn::Adam<float> adam(model.params().size(), {tc.learning_rate, 0.9, 0.999, 1e-8});
  Normalizer normalizer = Normalizer::fit(train);
  Rng rng(seed ^ 0x5eedae);
  LossHistory history;
  std::int64_t start = 0;
  double best_val = INFINITY;
  TrainSummary summary;
  std::string run_id;  // this run's, kept across resumes

  const auto latest = latest_checkpoint(run_dir);
  if (tc.resume && std::filesystem::exists(latest)) {
    const nn::Checkpoint c = nn::Checkpoint::load(latest);
    normalizer = get_model(c, latest.string(), model);
    nn::get_adam(c, "adam.", adam);
    start = c.get_int("iteration");
    rng.load_state(c.get_text("rng"));
    history = get_history(c);
    c.read_array<double>("best_val", std::span<double>(&best_val, 1));
    if (c.has("lineage.run")) run_id = c.get_text("lineage.run");
    summary.resumed = true;
    log::info("train-ae: resuming from ", latest.string(), " at iteration ", start);
  }

  if (run_id.empty()) run_id = new_run_id();
  const auto save_latest = [&](std::int64_t iteration) {
    nn::Checkpoint c;
    c.put_text("lineage.run", run_id);
    put_model(c, model, normalizer);
    nn::put_adam(c, "adam.", adam);
    c.put_int("iteration", iteration);
    c.put_text("rng", rng.save_state());
    c.put_array<double>("best_val", std::span<const double>(&best_val, 1), {1});
    put_history(c, history);
    c.save(latest);
    write_loss_files(history, run_dir);
  };

  const auto val_subset = spread(val.size(), static_cast<std::size_t>(tc.eval_frames));
  nn::Tensor<float> x;
  std::vector<std::size_t> batch(static_cast<std::size_t>(tc.batch_size));
  Progress progress("train-ae", tc.iterations, start);
  // The last validation loss measured (a resumed run's last iteration may have had none).
  double last_val = NAN;
  for (auto v = history.val.rbegin(); v != history.val.rend() && std::isnan(last_val); ++v) last_val = *v;
  // In fp32 no result depends on the thread count (nn/conv.cpp), so each step may follow the
  // machine's load. oneDNN's bf16 weight gradients do depend on it, and its primitives keep the
  // count they were made with (docs/nn.md), so bf16 stays on `threads`.
  ThreadTuner step_threads = precision == nn::Precision::bf16 ? ThreadTuner(1) : phase_tuner();
  for (std::int64_t it = start; it < tc.iterations; ++it) {
    double loss = 0;
    step_threads.run([&] {
      for (auto& i : batch) i = rng.below(train.size());
      normalizer.to_input(frames_at(train, batch), train.width, train.height, config.model.resolution, x);
      augment_batch(x, tc.augment, rng);
      adam.set_learning_rate(learning_rate_at(tc.lr_schedule, tc.learning_rate, it, tc.iterations));
      loss = model.train_step(x, adam, tc.clip_value);
      return 1.0;
    });
    if (!std::isfinite(loss)) fail("train-ae: the loss became ", loss, " at iteration ", it + 1, " (try a smaller ae.train.learning_rate)");
    double val_loss = NAN;
    if ((it + 1) % tc.eval_every == 0 || it + 1 == tc.iterations) {
      val_loss = last_val = evaluate(model, normalizer, val, val_subset, tc.eval_batch_size).loss;
      if (val_loss < best_val) {
        best_val = val_loss;
        nn::Checkpoint c;
        c.put_text("lineage.run", run_id);
        put_model(c, model, normalizer);
        c.put_int("iteration", it + 1);
        c.save(best_checkpoint(run_dir));
      }
    }
    history.iteration.push_back(it + 1);
    history.train.push_back(loss);
    history.val.push_back(val_loss);
    const bool saved = (it + 1) % tc.checkpoint_every == 0 || it + 1 == tc.iterations;
    if (saved) save_latest(it + 1);
    progress.update(it + 1, {{"loss", loss}, {"val", last_val}});
    if (stop_requested() && it + 1 < tc.iterations) {
      if (!saved) save_latest(it + 1);
      progress.finish();
      throw_stopped(cat("train-ae: stopped at iteration ", it + 1, " of ", tc.iterations, ", saved in ", latest.string()),
                    0, tc.resume ? "" : "--set ae.train.resume=true");
    }
  }
  progress.finish();
  if (start >= tc.iterations) {
    log::info("train-ae: already trained for ", start, " iterations (", latest.string(), ")");
    write_loss_files(history, run_dir);
  }
  // Training batches are augmented and the model changes while they are measured: compare the
  // splits with the final model, on fixed subsets of the same size, the same way.
  const SubsetScore final_train = evaluate(model, normalizer, train,
                                           spread(train.size(), static_cast<std::size_t>(tc.eval_frames)), tc.eval_batch_size);
  const SubsetScore final_val = evaluate(model, normalizer, val, val_subset, tc.eval_batch_size);
  summary.final_train_eval_loss = final_train.loss;
  summary.final_val_eval_loss = final_val.loss;
  summary.train_psnr_db = final_train.psnr_db;
  summary.val_psnr_db = final_val.psnr_db;
  const JsonObject ae_summary = JsonObject()
                                    .add("run_id", run_id)
                                    .add("iteration", std::max<std::int64_t>(start, tc.iterations))
                                    .add("train_loss", summary.final_train_eval_loss)
                                    .add("val_loss", summary.final_val_eval_loss)
                                    .add("val_over_train", summary.final_val_eval_loss / summary.final_train_eval_loss)
                                    .add("train_psnr_db", summary.train_psnr_db)
                                    .add("val_psnr_db", summary.val_psnr_db);
  write_file_atomic(run_dir / "ae_summary.json", ae_summary.str() + "\n");
  save_reconstructions(model, normalizer, train, run_dir / "recon_train.png");
  save_reconstructions(model, normalizer, val, run_dir / "recon_val.png");

  summary.iterations = tc.iterations;
  const std::size_t tail = std::min<std::size_t>(history.train.size(), static_cast<std::size_t>(tc.eval_every));
  summary.final_train_loss =
      tail ? std::accumulate(history.train.end() - static_cast<std::ptrdiff_t>(tail), history.train.end(), 0.0) / double(tail) : NAN;
  summary.final_val_loss = last_val;
  summary.best_val_loss = best_val;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return summary;
}

}  // namespace hernav::ae
