// The config reader with --set: an input is a config file, then after a line "--set", one
// override per line, as `hernav <command> FILE --set a=b ...` would get them.
#include <sstream>
#include <vector>

#include "fuzz_support.hpp"
#include "hernav/pipeline/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find("\n--set\n");
  const auto file = hernav::fuzz::write_input("config.yaml", input.substr(0, split));
  std::vector<std::string> overrides;
  if (split != std::string_view::npos) {
    std::istringstream lines{std::string(input.substr(split + 7))};
    for (std::string line; std::getline(lines, line);) overrides.push_back(line);
  }
  hernav::fuzz::expect_clean([&] { hernav::pipeline::load_config(file.string(), overrides); });
  return 0;
}
