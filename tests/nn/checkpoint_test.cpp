#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "hernav/ae/autoencoder.hpp"
#include "hernav/core/files.hpp"
#include "hernav/nn/checkpoint.hpp"

namespace hernav::nn {
namespace {

namespace fs = std::filesystem;

ae::ModelConfig small_model(double first_width = 2) {
  ae::ModelConfig c;
  c.resolution = 32;
  c.latent = 8;
  c.bottleneck_channels = 2;
  c.encoder_widths = {first_width, 2, 3, 3, 4, 4};
  c.decoder_widths = {4, 3, 3, 2, 2, 3};
  return c;
}

class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hernav_ckpt_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    path_ = dir_ / "model.ckpt";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes a checkpoint of the small autoencoder and returns its bytes.
  std::string write_model() {
    ae::Autoencoder<float> net(small_model(), 3);
    Checkpoint ck;
    put_params(ck, "ae.", net.params());
    ck.put_int("step", 1234);
    ck.save(path_);
    return read_file(path_);
  }
  // The message of the Error that loading `bytes` into the small autoencoder throws.
  std::string load_error(const std::string& bytes, double first_width = 2) {
    write_file_atomic(path_, bytes);
    try {
      const Checkpoint ck = Checkpoint::load(path_);
      ae::Autoencoder<float> net(small_model(first_width), 4);
      get_params(ck, "ae.", net.params());
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path dir_, path_;
};

TEST_F(CheckpointFile, RoundTripsBitExactly) {
  ae::Autoencoder<float> net(small_model(), 3);
  Checkpoint ck;
  put_params(ck, "ae.", net.params());
  const std::vector<double> moments{0.1, -2.5e-300, 3.0};
  ck.put_array<double>("adam.m", moments, {3});
  ck.put_int("step", -7);
  ck.put_text("rng", "1 2 3 state");
  ck.save(path_);

  const Checkpoint back = Checkpoint::load(path_);
  ae::Autoencoder<float> other(small_model(), 99);  // different initial weights
  get_params(back, "ae.", other.params());
  ASSERT_EQ(other.params().size(), net.params().size());
  EXPECT_EQ(std::memcmp(other.params().values().data(), net.params().values().data(),
                        net.params().size() * sizeof(float)),
            0);
  std::vector<double> m(3);
  back.read_array<double>("adam.m", m);
  EXPECT_EQ(std::memcmp(m.data(), moments.data(), sizeof(double) * 3), 0);
  EXPECT_EQ(back.get_int("step"), -7);
  EXPECT_EQ(back.get_text("rng"), "1 2 3 state");
  EXPECT_EQ(back.serialize(), read_file(path_));
  EXPECT_FALSE(fs::exists(path_.string() + ".tmp" + std::to_string(::getpid())));  // atomic write cleaned up
}

// Training resumes exactly: parameters and Adam state restored, the next step is bit-identical.
TEST_F(CheckpointFile, ResumedTrainingStepIsBitIdentical) {
  ae::Autoencoder<float> a(small_model(), 5), b(small_model(), 6);
  Adam<float> adam_a(a.params().size()), adam_b(b.params().size());
  Tensor<float> x({2, 3, 32, 32});
  Rng rng(3);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.uniform());
  a.train_step(x, adam_a, 1.0);
  Checkpoint ck;
  put_params(ck, "ae.", a.params());
  put_adam(ck, "adam.", adam_a);
  ck.save(path_);
  const Checkpoint back = Checkpoint::load(path_);
  get_params(back, "ae.", b.params());
  get_adam(back, "adam.", adam_b);
  EXPECT_EQ(adam_b.steps(), 1);
  a.train_step(x, adam_a, 1.0);
  b.train_step(x, adam_b, 1.0);
  EXPECT_EQ(std::memcmp(a.params().values().data(), b.params().values().data(), a.params().size() * sizeof(float)),
            0);
}

// put_adam writes the entries both trainers wrote by hand before it existed (ae_latest.ckpt,
// agent_latest.ckpt): the same names, dtypes, shapes and order, so their checkpoints keep their bytes.
TEST(AdamState, SameBytesAsTheTrainersEntries) {
  Adam<float> adam(5);
  for (std::size_t i = 0; i < 5; ++i) {
    adam.first_moment()[i] = 0.25f * static_cast<float>(i);
    adam.second_moment()[i] = 1.5f + static_cast<float>(i);
  }
  adam.set_steps(42);
  Checkpoint by_hand;
  by_hand.put_int("iteration", 7);
  by_hand.put_array<float>("adam.m", adam.first_moment(), {static_cast<std::int64_t>(adam.first_moment().size())});
  by_hand.put_array<float>("adam.v", adam.second_moment(), {static_cast<std::int64_t>(adam.second_moment().size())});
  by_hand.put_int("adam.t", adam.steps());
  Checkpoint written;
  written.put_int("iteration", 7);
  put_adam(written, "adam.", adam);
  EXPECT_EQ(written.serialize(), by_hand.serialize());

  Adam<float> back(5);
  get_adam(Checkpoint::parse(by_hand.serialize(), "by_hand"), "adam.", back);
  EXPECT_EQ(back.steps(), 42);
  EXPECT_EQ(std::memcmp(back.first_moment().data(), adam.first_moment().data(), 5 * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(back.second_moment().data(), adam.second_moment().data(), 5 * sizeof(float)), 0);
}

TEST(AdamState, WrongSizeIsAnError) {
  Adam<float> adam(5), other(6);
  Checkpoint ck;
  put_adam(ck, "adam.", adam);
  try {
    get_adam(Checkpoint::parse(ck.serialize(), "small.ckpt"), "adam.", other);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("small.ckpt: entry 'adam.m' has shape [5], expected [6]"), std::string::npos)
        << e.what();
  }
}

TEST_F(CheckpointFile, WrongMagic) {
  std::string bytes = write_model();
  bytes[0] = 'X';
  EXPECT_NE(load_error(bytes).find("not a hernav checkpoint (wrong magic number)"), std::string::npos)
      << load_error(bytes);
}

TEST_F(CheckpointFile, NewerVersion) {
  std::string bytes = write_model();
  const std::uint32_t version = Checkpoint::format_version + 1;
  std::memcpy(bytes.data() + 8, &version, 4);
  const std::string msg = load_error(bytes);
  EXPECT_NE(msg.find("format version 2 is newer than this build reads (1)"), std::string::npos) << msg;
}

TEST_F(CheckpointFile, ShapeMismatch) {
  const std::string msg = load_error(write_model(), /*first_width=*/5);
  EXPECT_NE(msg.find("entry 'ae.enc.0.c1.weight' has shape [2, 3, 3, 3], expected [5, 3, 3, 3]"), std::string::npos)
      << msg;
}

TEST_F(CheckpointFile, Truncated) {
  const std::string bytes = write_model();
  const std::string msg = load_error(bytes.substr(0, bytes.size() - 100));
  EXPECT_NE(msg.find("truncated: " + std::to_string(bytes.size() - 100) + " bytes, expected " +
                     std::to_string(bytes.size())),
            std::string::npos)
      << msg;
  const std::string header = load_error(bytes.substr(0, 10));
  EXPECT_NE(header.find("truncated: 10 bytes, shorter than the 32-byte header"), std::string::npos) << header;
  EXPECT_NE(load_error("").find("truncated: 0 bytes"), std::string::npos);
}

TEST_F(CheckpointFile, BadChecksum) {
  std::string bytes = write_model();
  bytes[bytes.size() / 2] ^= 0x10;
  const std::string msg = load_error(bytes);
  EXPECT_NE(msg.find("checksum mismatch: the file is damaged"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path_.string()), std::string::npos) << "the message names the file: " << msg;
}

// A payload that passes the checksum but lies about its sizes must still never be read past.
TEST_F(CheckpointFile, LyingEntryIsRejectedWithoutOverrun) {
  Checkpoint ck;
  ck.put_int("a", 1);
  std::string bytes = ck.serialize();
  const std::uint32_t huge_name = 1u << 30;
  std::memcpy(bytes.data() + Checkpoint::header_size, &huge_name, 4);
  const std::uint32_t crc = crc32_of(bytes.data() + Checkpoint::header_size, bytes.size() - Checkpoint::header_size);
  std::memcpy(bytes.data() + 24, &crc, 4);
  try {
    Checkpoint::parse(bytes, "lie.ckpt");
    FAIL() << "parsed a lying entry";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("lie.ckpt: damaged: entry 0 name at offset 36 runs past the end"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(CheckpointFile, MissingEntryAndWrongType) {
  Checkpoint ck;
  ck.put_int("step", 3);
  std::vector<float> out(1);
  EXPECT_THROW(ck.get("nothing"), Error);
  try {
    ck.read_array<float>("step", out);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("entry 'step' holds i64, expected f32"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hernav::nn
