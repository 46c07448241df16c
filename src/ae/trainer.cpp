#include "hernav/ae/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "hernav/ae/ae_checkpoint.hpp"
#include "hernav/ae/augment.hpp"
#include "hernav/ae/frame_dataset.hpp"
#include "hernav/ae/linear_start.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/json_writer.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/progress.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/core/run_id.hpp"
#include "hernav/core/stop_request.hpp"
#include "hernav/core/thread_tuner.hpp"
#include "hernav/nn/loss.hpp"
#include "hernav/plot/plot.hpp"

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

// Up to `count` of `indices`, spread evenly over them.
std::vector<std::size_t> subset_of(const std::vector<std::size_t>& indices, std::size_t count) {
  std::vector<std::size_t> out;
  for (const auto k : spread(indices.size(), count)) out.push_back(indices[k]);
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
                          const std::vector<std::size_t>& among, const std::filesystem::path& png) {
  const auto indices = subset_of(among, kReconImages);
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
  plot::write_png(png, grid);
}

// A figure for a CSV cell: empty where none was measured.
std::string number(double v) { return std::isfinite(v) ? cat(v) : std::string(); }

void write_loss_files(const LossHistory& h, const std::filesystem::path& run_dir) {
  std::string csv = "iteration,train_loss,validation_loss,test_loss,validation_psnr_db,test_psnr_db\n";
  plot::Series train{"training loss", {}, {}, plot::palette(0)};
  plot::Series validation{"validation loss (held-out frames of the training rooms)", {}, {}, plot::palette(1)};
  plot::Series test{"test loss (rooms never trained on)", {}, {}, plot::palette(2)};
  const auto add = [&](plot::Series& series, double value, std::int64_t iteration) {
    if (!std::isfinite(value)) return std::string();
    series.x.push_back(double(iteration));
    series.y.push_back(value);
    return cat(value);
  };
  for (std::size_t i = 0; i < h.iteration.size(); ++i) {
    csv += cat(h.iteration[i], ",", h.train[i], ",", add(validation, h.validation[i], h.iteration[i]), ",",
               add(test, h.test[i], h.iteration[i]), ",", number(h.validation_psnr[i]), ",", number(h.test_psnr[i]),
               "\n");
    train.x.push_back(double(h.iteration[i]));
    train.y.push_back(h.train[i]);
  }
  write_file_atomic(RunFiles(run_dir).ae_loss_csv(), csv);
  // Per-iteration losses are noisy: plot a running mean over 1 % of the run.
  const std::size_t window = std::max<std::size_t>(1, train.y.size() / 100);
  plot::Series smooth = train;
  double acc = 0;
  for (std::size_t i = 0; i < train.y.size(); ++i) {
    acc += train.y[i];
    if (i >= window) acc -= train.y[i - window];
    smooth.y[i] = acc / double(std::min(i + 1, window));
  }
  plot::LinePlot plot;
  plot.title = "autoencoder reconstruction loss (MSE, normalised pixels)";
  plot.x_label = "iteration";
  plot.y_label = "loss";
  plot.log_y = true;
  plot.series = {smooth, validation, test};
  plot.save(RunFiles(run_dir).ae_loss_png());
}

// ae.train.linear_start: pca. The linear path at the principal components of the training
// frames (not the held-out ones), the convolutions' parts at zero.
void start_from_pca(Autoencoder<float>& model, const Normalizer& normalizer, const FrameDataset& train,
                    const FrameSplit& frames, std::uint64_t seed) {
  const auto began = std::chrono::steady_clock::now();
  const ModelConfig& m = model.config();
  const LinearCode code = principal_code(train, frames.train, normalizer, m.resolution, m.latent, seed ^ 0x9ca);
  model.start_linear_path(code.basis, code.mean);
  log::info("train-ae: the linear path starts at the ", m.latent, " principal components of ", frames.train.size(),
            " training frames (a randomised SVD, ",
            std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count(), " s)");
}

}  // namespace

TrainSummary train_autoencoder(const AeConfig& config, const std::filesystem::path& dataset_dir,
                               const std::filesystem::path& run_dir, std::uint64_t seed, nn::Precision precision,
                               nn::ConvLibrary library) {
  const auto began = std::chrono::steady_clock::now();
  config.model.validate("ae.model");
  const TrainConfig& tc = config.train;
  const FrameDataset train = FrameDataset::load(split_file(dataset_dir, "train"));
  const FrameDataset test = FrameDataset::load(split_file(dataset_dir, "test"));  // the rooms never trained on
  if (train.width != test.width || train.height != test.height)
    fail(dataset_dir.string(), ": train and test frames differ in size (", train.width, "x", train.height, " vs ",
         test.width, "x", test.height, ")");
  const FrameSplit frames = split_frames(train.size(), tc.validation_frames);
  if (frames.train.empty()) fail(dataset_dir.string(), ": no training frame left after ae.train.validation_frames");

  Autoencoder<float> model(config.model, seed);
  model.set_precision(precision, library);
  nn::Adam<float> adam(model.params().size(), {tc.learning_rate, 0.9, 0.999, 1e-8});
  // The three means and deviations come from every training-room frame, held-out ones included.
  Normalizer normalizer = Normalizer::fit(train);
  Rng rng(seed ^ 0x5eedae);
  LossHistory history;
  std::int64_t start = 0;
  double best = INFINITY;  // the lowest selection loss so far (validation frames; test rooms without them)
  TrainSummary summary;
  std::string run_id;  // this run's, kept across resumes

  const RunFiles files(run_dir);
  const auto latest = files.ae_latest();
  if (tc.resume && std::filesystem::exists(latest)) {
    const nn::Checkpoint c = nn::Checkpoint::load(latest);
    normalizer = get_model(c, latest.string(), model);
    nn::get_adam(c, "adam.", adam);
    start = c.get_int("iteration");
    rng.load_state(c.get_text("rng"));
    history = get_history(c);
    // A checkpoint from before held-out frames picked its best on the test rooms: pick again.
    if (c.has("best_selection")) c.read_array<double>("best_selection", std::span<double>(&best, 1));
    run_id = nn::run_id_of(c);
    summary.resumed = true;
    log::info("train-ae: resuming from ", latest.string(), " at iteration ", start);
  }

  if (run_id.empty()) run_id = new_run_id();
  if (!summary.resumed && tc.linear_start == LinearStart::pca) start_from_pca(model, normalizer, train, frames, seed);
  const auto save_latest = [&](std::int64_t iteration) {
    nn::Checkpoint c;
    c.put_text("lineage.run", run_id);
    put_model(c, model, normalizer);
    nn::put_adam(c, "adam.", adam);
    c.put_int("iteration", iteration);
    c.put_text("rng", rng.save_state());
    c.put_array<double>("best_selection", std::span<const double>(&best, 1), {1});
    put_history(c, history);
    c.save(latest);
    write_loss_files(history, run_dir);
  };

  const std::size_t eval_frames = static_cast<std::size_t>(tc.eval_frames);
  const auto validation_subset = subset_of(frames.validation, eval_frames);
  const auto test_subset = spread(test.size(), eval_frames);
  const auto train_subset = subset_of(frames.train, eval_frames);
  const bool held_out = !validation_subset.empty();
  nn::Tensor<float> x;
  std::vector<std::size_t> batch(static_cast<std::size_t>(tc.batch_size));
  Progress progress("train-ae", tc.iterations, start);
  // The last losses measured (a resumed run's last iteration may have had none).
  double last_validation = NAN, last_test = NAN;
  for (std::size_t i = history.test.size(); i-- > 0 && std::isnan(last_test);) {
    last_validation = history.validation[i];
    last_test = history.test[i];
  }
  // On Eigen no result depends on the thread count (nn/conv.cpp), so each step may follow the
  // machine's load. oneDNN's weight gradients (bf16, or fp32 on oneDNN) do depend on it, and its
  // primitives keep the count they were made with (docs/nn.md), so those stay on `threads`.
  const bool on_dnnl = precision == nn::Precision::bf16 || library == nn::ConvLibrary::onednn;
  ThreadTuner step_threads = on_dnnl ? ThreadTuner(1) : phase_tuner();
  for (std::int64_t it = start; it < tc.iterations; ++it) {
    double loss = 0;
    step_threads.run([&] {
      for (auto& i : batch) i = frames.train[rng.below(frames.train.size())];
      normalizer.to_input(frames_at(train, batch), train.width, train.height, config.model.resolution, x);
      augment_batch(x, tc.augment, rng);
      adam.set_learning_rate(learning_rate_at(tc.lr_schedule, tc.learning_rate, it, tc.iterations));
      loss = model.train_step(x, adam, tc.clip_value);
      return 1.0;
    });
    if (!std::isfinite(loss)) fail("train-ae: the loss became ", loss, " at iteration ", it + 1, " (try a smaller ae.train.learning_rate)");
    double validation_loss = NAN, test_loss = NAN, validation_psnr = NAN, test_psnr = NAN;
    if ((it + 1) % tc.eval_every == 0 || it + 1 == tc.iterations) {
      if (held_out) {
        const SubsetScore score = evaluate(model, normalizer, train, validation_subset, tc.eval_batch_size);
        validation_loss = last_validation = score.loss;
        validation_psnr = score.psnr_db;
      }
      const SubsetScore score = evaluate(model, normalizer, test, test_subset, tc.eval_batch_size);
      test_loss = last_test = score.loss;
      test_psnr = score.psnr_db;
      // The best checkpoint is chosen on the training rooms' held-out frames, never on the test
      // rooms, unless ae.train.validation_frames is 0 (the thesis's choice, which reports test rooms it chose on).
      const double selection = held_out ? validation_loss : test_loss;
      if (selection < best) {
        best = selection;
        nn::Checkpoint c;
        c.put_text("lineage.run", run_id);
        put_model(c, model, normalizer);
        c.put_int("iteration", it + 1);
        c.save(files.ae_best());
      }
    }
    history.iteration.push_back(it + 1);
    history.train.push_back(loss);
    history.validation.push_back(validation_loss);
    history.test.push_back(test_loss);
    history.validation_psnr.push_back(validation_psnr);
    history.test_psnr.push_back(test_psnr);
    const bool saved = (it + 1) % tc.checkpoint_every == 0 || it + 1 == tc.iterations;
    if (saved) save_latest(it + 1);
    progress.update(it + 1, {{"loss", loss}, {held_out ? "val" : "test", held_out ? last_validation : last_test}});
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
  // ae_summary.json describes the checkpoint the agents use, ae_best.ckpt: measured on fixed
  // subsets of each split, without augmentation (training batches are augmented, and the model
  // changes while they are measured).
  const nn::Checkpoint best_file = nn::Checkpoint::load(files.ae_best());
  Autoencoder<float> chosen(config.model, seed);
  chosen.set_precision(precision, library);
  const Normalizer chosen_normalizer = get_model(best_file, files.ae_best().string(), chosen);
  const SubsetScore on_train = evaluate(chosen, chosen_normalizer, train, train_subset, tc.eval_batch_size);
  const SubsetScore on_validation = held_out ? evaluate(chosen, chosen_normalizer, train, validation_subset, tc.eval_batch_size)
                                             : SubsetScore{NAN, NAN};
  const SubsetScore on_test = evaluate(chosen, chosen_normalizer, test, test_subset, tc.eval_batch_size);
  summary.best_iteration = best_file.get_int("iteration");
  summary.train_loss = on_train.loss;
  summary.validation_loss = on_validation.loss;
  summary.test_loss = on_test.loss;
  summary.train_psnr_db = on_train.psnr_db;
  summary.validation_psnr_db = on_validation.psnr_db;
  summary.test_psnr_db = on_test.psnr_db;
  const JsonObject ae_summary = JsonObject()
                                    .add("run_id", run_id)
                                    .add("checkpoint", RunFiles::kAeBest)
                                    .add("iteration", summary.best_iteration)
                                    .add("iterations_trained", std::max<std::int64_t>(start, tc.iterations))
                                    .add("selected_on", held_out ? "validation" : "test")
                                    .add("validation_frames", frames.validation.size())
                                    .add("train_loss", summary.train_loss)
                                    .add("validation_loss", summary.validation_loss)
                                    .add("test_loss", summary.test_loss)
                                    .add("test_over_train", summary.test_loss / summary.train_loss)
                                    .add("train_psnr_db", summary.train_psnr_db)
                                    .add("validation_psnr_db", summary.validation_psnr_db)
                                    .add("test_psnr_db", summary.test_psnr_db);
  write_file_atomic(files.ae_summary(), ae_summary.str() + "\n");
  save_reconstructions(chosen, chosen_normalizer, train, frames.train, files.reconstructions("train"));
  if (held_out) save_reconstructions(chosen, chosen_normalizer, train, frames.validation, files.reconstructions("validation"));
  save_reconstructions(chosen, chosen_normalizer, test, spread(test.size(), test.size()), files.reconstructions("test"));

  summary.iterations = tc.iterations;
  const std::size_t tail = std::min<std::size_t>(history.train.size(), static_cast<std::size_t>(tc.eval_every));
  summary.final_train_loss =
      tail ? std::accumulate(history.train.end() - static_cast<std::ptrdiff_t>(tail), history.train.end(), 0.0) / double(tail) : NAN;
  summary.best_selection_loss = best;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return summary;
}

}  // namespace hernav::ae
