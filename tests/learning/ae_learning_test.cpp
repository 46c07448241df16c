// The autoencoder learns, and an interrupted train-ae resumes bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../ae/ae_test_support.hpp"
#include "../support/test_precision.hpp"
#include "hernav/ae/trainer.hpp"
#include "hernav/core/json_writer.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/nn/checkpoint.hpp"

namespace hernav {
namespace {

using test::AeRun;

TEST(TrainAe, LowersTheLossAndResumesWithTheSameOptimiserState) {
  AeRun s("train");
  s.dataset.frames_per_scene = 64;
  ae::collect(s.dataset, s.sim, s.task, s.dir, 3);
  s.ae.train.iterations = 400;
  const auto full = ae::train_autoencoder(s.ae, s.data_dir(), s.dir, 11, test::precision(), test::conv_library());
  std::ifstream csv(s.dir / "ae_loss.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "iteration,train_loss,validation_loss,test_loss,validation_psnr_db,test_psnr_db");
  double first_loss = 0;  // mean of the first 10 iterations
  double lowest_validation = INFINITY;
  std::int64_t lowest_at = 0;
  for (int k = 0; std::getline(csv, row); ++k) {
    std::vector<std::string> cells;
    for (std::size_t from = 0, to; from <= row.size(); from = to + 1) {
      to = std::min(row.find(',', from), row.size());
      cells.push_back(row.substr(from, to - from));
    }
    ASSERT_EQ(cells.size(), 6u) << row;
    if (k < 10) first_loss += std::stod(cells[1]) / 10;
    // An evaluation row carries its PSNR, bounded below by its loss as the summary's is (below).
    ASSERT_EQ(cells[2].empty(), cells[4].empty()) << row;
    if (!cells[2].empty()) {
      EXPECT_GE(std::stod(cells[4]), -10 * std::log10(0.25 * std::stod(cells[2])) - 1e-4) << row;
      EXPECT_GE(std::stod(cells[5]), -10 * std::log10(0.25 * std::stod(cells[3])) - 1e-4) << row;
    }
    if (!cells[2].empty() && std::stod(cells[2]) < lowest_validation) {
      lowest_validation = std::stod(cells[2]);
      lowest_at = std::stoll(cells[0]);
    }
  }
  EXPECT_LE(full.final_train_loss, 0.5 * first_loss) << "first " << first_loss << ", last " << full.final_train_loss;
  // ae_best.ckpt is the lowest loss on the held-out frames of the training rooms (not on the
  // test rooms), and the summary describes that checkpoint: measured again, the same loss.
  EXPECT_EQ(full.best_iteration, lowest_at);
  EXPECT_EQ(nn::Checkpoint::load(RunFiles(s.dir).ae_best()).get_int("iteration"), lowest_at);
  // ae_loss.csv keeps 6 significant digits: half a unit in the sixth is up to 5e-6 relative.
  EXPECT_NEAR(full.validation_loss, lowest_validation, 5e-6 * lowest_validation);
  EXPECT_LE(full.train_loss, 0.5 * first_loss);
  EXPECT_GT(full.test_loss, 0.0);
  for (const char* f : {"ae_loss.png", "recon_train.png", "recon_validation.png", "recon_test.png", "ae_best.ckpt",
                        "ae_latest.ckpt", "ae_summary.json"})
    EXPECT_TRUE(std::filesystem::exists(s.dir / f)) << f;
  // PSNR in pixels of [0, 1]: a channel's standard deviation there is at most 0.5, so the pixel
  // error is at most a quarter of the normalised loss (clipping only lowers it), which bounds the
  // PSNR from below; one computed on 0-255 values or on the normalised ones would miss it.
  EXPECT_GE(full.train_psnr_db, -10 * std::log10(0.25 * full.train_loss));
  EXPECT_GE(full.validation_psnr_db, -10 * std::log10(0.25 * full.validation_loss));
  EXPECT_GE(full.test_psnr_db, -10 * std::log10(0.25 * full.test_loss));
  std::ifstream summary_file(s.dir / "ae_summary.json");
  const std::string summary((std::istreambuf_iterator<char>(summary_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("\"train_psnr_db\": " + json_number(full.train_psnr_db)), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"test_psnr_db\": " + json_number(full.test_psnr_db)), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"selected_on\": \"validation\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"iteration\": " + std::to_string(lowest_at)), std::string::npos) << summary;

  // Interrupted at 100 (a checkpoint), resumed to 150: the same parameters as 150 straight, with
  // the augmentation's random draws continuing from the saved generator.
  AeRun r("resume");
  r.dataset = s.dataset;
  r.ae.train.augment.flip = true;
  r.ae.train.augment.brightness = 0.2;
  ae::collect(r.dataset, r.sim, r.task, r.dir, 3);
  r.ae.train.iterations = 100;
  ae::train_autoencoder(r.ae, r.data_dir(), r.dir, 11, test::precision(), test::conv_library());
  r.ae.train.iterations = 150;
  EXPECT_TRUE(ae::train_autoencoder(r.ae, r.data_dir(), r.dir, 11, test::precision(), test::conv_library()).resumed);
  AeRun straight("straight");
  straight.dataset = s.dataset;
  straight.ae.train.augment = r.ae.train.augment;
  ae::collect(straight.dataset, straight.sim, straight.task, straight.dir, 3);
  straight.ae.train.iterations = 150;
  ae::train_autoencoder(straight.ae, straight.data_dir(), straight.dir, 11, test::precision(), test::conv_library());
  const auto a = nn::Checkpoint::load(RunFiles(r.dir).ae_latest());
  const auto b = nn::Checkpoint::load(RunFiles(straight.dir).ae_latest());
  EXPECT_TRUE(a.get("adam.m").bytes == b.get("adam.m").bytes);
  EXPECT_TRUE(a.get("ae.fc1.weight").bytes == b.get("ae.fc1.weight").bytes);
  EXPECT_EQ(a.get_int("iteration"), 150);
}

}  // namespace
}  // namespace hernav
