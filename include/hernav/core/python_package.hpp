// `package:NAME/REST` paths: a file shipped inside an installed Python package, so a scene can use
// a package's meshes and textures (miniworld's) without copying them into the repository.
//
//   package:miniworld/meshes/office_desk.obj  ->  <miniworld's folder>/meshes/office_desk.obj
//
// The package's folder is asked of a Python interpreter once per package name and remembered for
// the rest of the process. The interpreter is $HERNAV_PYTHON if set, else the Python the build
// was configured with (CMake's Python_EXECUTABLE, as `make test` passes it), else python3.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace hernav {

inline constexpr std::string_view kPackagePathPrefix = "package:";

bool is_package_path(std::string_view text);

// The file a `package:` path names (it need not exist). Throws an Error with a one-line message
// that names neither file nor key (the caller knows them): an unknown or malformed package, or
// an interpreter that cannot be run.
std::filesystem::path resolve_package_path(std::string_view text);

// The interpreter that package lookups run, as described above.
std::string python_interpreter();

}  // namespace hernav
