// Resolves `package:NAME/REST` by asking a Python interpreter where package NAME is installed.
#include "hernav/core/python_package.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

#include "hernav/core/error.hpp"

extern char** environ;

namespace hernav {
namespace {

// Exit statuses of the lookup script below, beside 0 (the folder on stdout).
constexpr int kNotInstalled = 3;
constexpr int kNotAPackage = 4;

// find_spec locates the package without importing it: importing miniworld would import pyglet,
// which may want a display. A dotted name imports only its parents.
constexpr const char* kLookupScript =
    "import importlib.util, sys\n"
    "try:\n"
    "    spec = importlib.util.find_spec(sys.argv[1])\n"
    "except (ImportError, ValueError):\n"
    "    spec = None\n"
    "if spec is None:\n"
    "    sys.exit(3)\n"
    "if not spec.submodule_search_locations:\n"
    "    sys.exit(4)\n"
    "sys.stdout.write(list(spec.submodule_search_locations)[0] + '\\n')\n";

// A Python module name: identifiers joined by dots. Checked so the name can be no option.
bool is_module_name(std::string_view name) {
  bool start = true;
  for (const char c : name) {
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    const bool digit = c >= '0' && c <= '9';
    if (c == '.') {
      if (start) return false;
      start = true;
    } else if (letter || (digit && !start)) {
      start = false;
    } else {
      return false;
    }
  }
  return !start;
}

struct Outcome {
  int status = -1;       // the interpreter's exit status, -1 when it did not exit normally
  std::string out;       // its standard output
  int spawn_error = 0;   // errno when it could not be started
};

// Runs `python -c kLookupScript name` without a shell; its stderr goes to /dev/null so that a
// failure reaches the user as our one line, not as a traceback.
Outcome run_lookup(const std::string& python, const std::string& name) {
  Outcome outcome;
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return outcome.spawn_error = errno, outcome;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> args{python, "-c", kLookupScript, name};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawned != 0) {
    close(pipe_fds[0]);
    return outcome.spawn_error = spawned, outcome;
  }
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer);
    if (n > 0) outcome.out.append(buffer, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR) break;
  }
  close(pipe_fds[0]);
  int wait_status = 0;
  while (waitpid(pid, &wait_status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(wait_status)) outcome.status = WEXITSTATUS(wait_status);
  return outcome;
}

// The package's folder, or the one-line reason there is none.
struct Lookup {
  std::optional<std::filesystem::path> folder;
  std::string error;
};

Lookup look_up(const std::string& name) {
  const std::string python = python_interpreter();
  const Outcome o = run_lookup(python, name);
  // posix_spawnp reports a missing program as ENOENT; some C libraries start the child and let it
  // exit with 127 instead.
  if (o.spawn_error != 0 || o.status == 127)
    return {std::nullopt, cat("cannot run the Python interpreter '", python, "' to find package '", name, "' (",
                              o.spawn_error != 0 ? std::strerror(o.spawn_error) : "not found",
                              "; set HERNAV_PYTHON to a Python 3)")};
  const std::string top = name.substr(0, name.find('.'));
  if (o.status == kNotInstalled)
    return {std::nullopt, cat("Python package '", name, "' is not installed for ", python, " (pip install ", top,
                              "; HERNAV_PYTHON picks the interpreter)")};
  if (o.status == kNotAPackage)
    return {std::nullopt, cat("Python module '", name, "' (", python, ") is a single file, not a package folder")};
  std::string folder = o.out;
  while (!folder.empty() && (folder.back() == '\n' || folder.back() == '\r')) folder.pop_back();
  if (o.status != 0 || folder.empty())
    return {std::nullopt, cat("the Python interpreter '", python, "' failed to look up package '", name,
                              "' (exit status ", o.status, ")")};
  return {std::filesystem::path(folder), ""};
}

// One interpreter run per package name per process; failures are remembered too.
const Lookup& cached_look_up(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, Lookup> cache;
  const std::lock_guard lock(mutex);
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, look_up(name)).first;
  return it->second;
}

}  // namespace

bool is_package_path(std::string_view text) { return text.starts_with(kPackagePathPrefix); }

std::string python_interpreter() {
  if (const char* env = std::getenv("HERNAV_PYTHON"); env && *env) return env;
#ifdef HERNAV_BUILD_PYTHON
  if (*HERNAV_BUILD_PYTHON) return HERNAV_BUILD_PYTHON;  // CMakeLists.txt: the configured Python
#endif
  return "python3";
}

std::filesystem::path resolve_package_path(std::string_view text) {
  if (!is_package_path(text)) fail("'", text, "' is not a package: path");
  const std::string_view rest = text.substr(kPackagePathPrefix.size());
  const std::size_t slash = rest.find('/');
  const std::string name(rest.substr(0, slash));
  const std::string_view inside = slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1);
  if (!is_module_name(name))
    fail("'", text, "': expected package:NAME/PATH with NAME a Python package name (such as miniworld)");
  if (inside.starts_with("/")) fail("'", text, "': the path inside the package must be relative");
  const Lookup& found = cached_look_up(name);
  if (!found.folder) fail(found.error);
  return (*found.folder / std::filesystem::path(inside)).lexically_normal();
}

}  // namespace hernav
