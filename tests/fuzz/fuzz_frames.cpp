// The frame-dataset reader (train.frames / test.frames): an input is the file's bytes.
#include "fuzz_support.hpp"
#include "hernav/ae/frame_dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = hernav::fuzz::write_input(
      "input.frames", hernav::fuzz::with_valid_header({reinterpret_cast<const char*>(data), size}));
  hernav::fuzz::expect_clean([&] { hernav::ae::FrameDataset::load(file); });
  return 0;
}
