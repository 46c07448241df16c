// The checkpoint reader: an input is a checkpoint file's bytes; every entry it yields is read
// back as its type says, as the trainers do.
#include "fuzz_support.hpp"
#include "hernav/nn/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = hernav::fuzz::write_input(
      "input.ckpt", hernav::fuzz::with_valid_header({reinterpret_cast<const char*>(data), size}));
  hernav::fuzz::expect_clean([&] {
    const hernav::nn::Checkpoint c = hernav::nn::Checkpoint::load(file);
    for (const auto& entry : c.entries()) {
      c.get(entry.name);
      hernav::fuzz::expect_clean([&] { c.get_text(entry.name); });
      hernav::fuzz::expect_clean([&] { c.get_int(entry.name); });
    }
  });
  return 0;
}
