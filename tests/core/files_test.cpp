#include <gtest/gtest.h>

#include <filesystem>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/rng.hpp"

namespace hernav {
namespace {

TEST(Files, AtomicWriteReplacesWholeFileAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / ("hernav_files_" + std::to_string(::getpid()));
  make_directories(dir);
  const auto path = dir / "a.bin";
  write_file_atomic(path, "first version");
  write_file_atomic(path, "second");
  EXPECT_EQ(read_file(path), "second");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(dir);
}

TEST(Files, WriteIntoMissingFolderIsAnError) {
  EXPECT_THROW(write_file_atomic("/nonexistent-folder/x.bin", "x"), Error);
  EXPECT_THROW(read_file("/nonexistent-folder/x.bin"), Error);
}

TEST(Files, ReadingAFolderSaysItIsAFolder) {
  const auto dir = std::filesystem::temp_directory_path() / ("hernav_files_dir_" + std::to_string(::getpid()));
  make_directories(dir);
  try {
    read_file(dir);
    ADD_FAILURE() << "read_file accepted a folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder, not a file"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Files, Crc32MatchesKnownValue) {
  // The standard check value of CRC-32 over "123456789".
  EXPECT_EQ(crc32_of("123456789", 9), 0xCBF43926u);
}

TEST(RngState, SavedStateContinuesTheSameStream) {
  Rng a(42);
  a.below(100);
  const std::string state = a.save_state();
  const auto next = a.below(1000000);
  Rng b(7);
  b.load_state(state);
  EXPECT_EQ(b.below(1000000), next);
  EXPECT_THROW(b.load_state("garbage"), Error);
}

}  // namespace
}  // namespace hernav
