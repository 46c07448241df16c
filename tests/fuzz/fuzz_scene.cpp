// scene.yaml: an input is the file; the meshes and textures it names are looked up beside it
// (the seed corpus's room.obj is copied there), as a user's scene folder would hold them.
#include "fuzz_support.hpp"
#include "hernav/sim/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  // The scene's files are the reader's concern, other files of the machine are not: assimp on
  // /proc or /dev is outside what this target tests.
  for (const char* outside : {"/proc", "/dev", "/sys"})
    if (input.find(outside) != std::string_view::npos) return 0;
  static const bool meshes = [] {
    std::filesystem::copy_file(HERNAV_FUZZ_ROOM "/room.obj", hernav::fuzz::scratch() / "room.obj",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::copy_file(HERNAV_FUZZ_ROOM "/room.mtl", hernav::fuzz::scratch() / "room.mtl",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::copy_file(HERNAV_FUZZ_ROOM "/checker.png", hernav::fuzz::scratch() / "checker.png",
                               std::filesystem::copy_options::overwrite_existing);
    return true;
  }();
  (void)meshes;
  const auto file = hernav::fuzz::write_input("scene.yaml", input);
  hernav::fuzz::expect_clean([&] { hernav::sim::load_scene(file); });
  return 0;
}
