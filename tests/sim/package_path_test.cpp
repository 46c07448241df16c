// `package:NAME/PATH` meshes and textures resolve to files inside an installed Python package.
// The package is one this test makes (a folder with __init__.py on PYTHONPATH), so the test needs
// a Python 3 but no third-party package; an unknown package is one clear line naming file and key.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>

#include "hernav/core/error.hpp"
#include "hernav/core/python_package.hpp"
#include "hernav/sim/scene.hpp"
#include "sim_test_support.hpp"

namespace hernav {
namespace {

// A 2 x 2 m floor quad: two triangles.
const char* kPackageQuad = "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 4 3 2\n";

// Puts `folder` first on PYTHONPATH for the test's lifetime, so the interpreter finds its packages.
class PythonPathGuard {
 public:
  explicit PythonPathGuard(const std::filesystem::path& folder) {
    const char* old = std::getenv("PYTHONPATH");
    if (old) old_ = old;
    const std::string value = folder.string() + (old_ && !old_->empty() ? ":" + *old_ : "");
    ::setenv("PYTHONPATH", value.c_str(), 1);
  }
  ~PythonPathGuard() {
    if (old_) ::setenv("PYTHONPATH", old_->c_str(), 1);
    else ::unsetenv("PYTHONPATH");
  }

 private:
  std::optional<std::string> old_;
};

std::string package_load_error(const std::filesystem::path& scene_yaml) {
  try {
    sim::load_scene(scene_yaml);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(PackagePath, MeshAndTextureResolveToTheInstalledPackagesFiles) {
  test::ScratchDir dir("package_path");
  // A name unique to this process: lookups are remembered per name for the process's life.
  const std::string package = "hernav_test_assets_" + std::to_string(::getpid());
  dir.write("site/" + package + "/__init__.py", "");
  const auto mesh = dir.write("site/" + package + "/meshes/quad.obj", kPackageQuad);
  // A 2 x 1 PNG would need an encoder here; the test room's texture serves as the package's.
  std::filesystem::copy_file(std::filesystem::path(HERNAV_TEST_DATA) / "small_room" / "checker.png",
                             dir.path() / "site" / package / "checker.png");
  const PythonPathGuard python_path(dir.path() / "site");

  const std::string interpreter = python_interpreter();
  const std::filesystem::path resolved = resolve_package_path("package:" + package + "/meshes/quad.obj");
  EXPECT_TRUE(std::filesystem::equivalent(resolved, mesh))
      << resolved << " is not " << mesh << " (interpreter " << interpreter << ")";

  const auto scene_yaml = dir.write("room/scene.yaml", "start: [0, 0]\nbounds: [-1, -1, 1, 1]\nobjects:\n"
                                                      "  - mesh: package:" + package + "/meshes/quad.obj\n"
                                                      "    texture: package:" + package + "/checker.png\n"
                                                      "    collide: false\n");
  const sim::Scene scene = sim::load_scene(scene_yaml);
  EXPECT_EQ(scene.triangle_count(), 2u);
  ASSERT_EQ(scene.textures.size(), 1u);
  EXPECT_GT(scene.textures[0].cols, 0);
}

TEST(PackagePath, AnUnknownPackageIsOneLineNamingFileAndKey) {
  test::ScratchDir dir("package_unknown");
  dir.write("floor.obj", kPackageQuad);
  const auto scene_yaml = dir.write("scene.yaml", "start: [0, 0]\nobjects:\n  - mesh: floor.obj\n"
                                                  "  - mesh: package:hernav_no_such_package_x/meshes/desk.obj\n");
  const std::string e = package_load_error(scene_yaml);
  EXPECT_NE(e.find("scene.yaml:4: objects[1].mesh: Python package 'hernav_no_such_package_x' is not installed"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("pip install hernav_no_such_package_x"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "not one line: " << e;
}

TEST(PackagePath, AMalformedPackageNameIsRejectedBeforePythonRuns) {
  test::ScratchDir dir("package_malformed");
  const auto scene_yaml = dir.write("scene.yaml", "start: [0, 0]\nobjects:\n  - mesh: package:-c/x.obj\n");
  const std::string e = package_load_error(scene_yaml);
  EXPECT_NE(e.find("objects[0].mesh: 'package:-c/x.obj': expected package:NAME/PATH"), std::string::npos) << e;
}

TEST(PackagePath, AnInterpreterThatCannotRunIsNamed) {
  const char* old = std::getenv("HERNAV_PYTHON");
  const std::optional<std::string> saved = old ? std::optional<std::string>(old) : std::nullopt;
  ::setenv("HERNAV_PYTHON", "/nonexistent/hernav-python", 1);
  std::string e;
  try {
    // A name no other test asks for: the answer for a name is remembered.
    resolve_package_path("package:hernav_interpreter_probe/x.obj");
  } catch (const Error& error) {
    e = error.what();
  }
  if (saved) ::setenv("HERNAV_PYTHON", saved->c_str(), 1);
  else ::unsetenv("HERNAV_PYTHON");
  EXPECT_NE(e.find("cannot run the Python interpreter '/nonexistent/hernav-python'"), std::string::npos) << e;
}

}  // namespace
}  // namespace hernav
