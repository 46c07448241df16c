#include "hernav/pipeline/set_aside.hpp"

#include <ctime>
#include <span>
#include <string>
#include <vector>

#include "hernav/core/error.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/mpi.hpp"
#include "hernav/core/run_files.hpp"

namespace hernav::pipeline {

namespace fs = std::filesystem;

namespace {

const char* name_of(Stage stage) { return stage == Stage::train_ae ? "train-ae" : "train"; }

// Whether a run-folder entry is an output of `stage` or of a later one: only the names the
// stages write (their temporary files included) are moved. The rest stays: collect's dataset,
// the resolved config, the lock, earlier set-asides and whatever the user keeps there.
bool belongs_to(const std::string& name, Stage stage) {
  return RunFiles::agent_output(name) || (stage == Stage::train_ae && RunFiles::autoencoder_output(name));
}

// The move is made in a staging folder named for its stage, renamed once every file is in: a
// staging folder found later is a move that was cut short, finished before anything else.
constexpr const char* staging_suffix = ".partial";

fs::path staging_name(const fs::path& run_dir, const std::string& stamp, Stage stage) {
  return run_dir / (".previous-" + stamp + "." + name_of(stage) + staging_suffix);
}

std::string time_stamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", &utc);
  return text;
}

// The folder's entry names, read before any is moved (moving while iterating is unspecified).
std::vector<std::string> entries_of(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  return names;
}

void move(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) fail(from.string(), ": cannot move it aside to ", to.string(), ": ", ec.message());
}

// Moves what belongs to `stage` into `staging`, then renames it to previous-<stamp>; returns that.
fs::path finish(const fs::path& run_dir, const fs::path& staging, const std::string& stamp, Stage stage) {
  for (const std::string& name : entries_of(run_dir))
    if (belongs_to(name, stage)) move(run_dir / name, staging / name);
  fs::path done = run_dir / ("previous-" + stamp);
  for (int k = 2; fs::exists(done); ++k) done = run_dir / ("previous-" + stamp + "-" + std::to_string(k));
  move(staging, done);
  return done;
}

// Whether a file is a temporary of an atomic write (core/files.hpp: <name>.tmp<pid>).
bool is_temporary(const std::string& name) {
  const std::size_t at = name.rfind(".tmp");
  return at != std::string::npos && at + 4 < name.size() &&
         name.find_first_not_of("0123456789", at + 4) == std::string::npos;
}

}  // namespace

void remove_stale_temporaries(const fs::path& run_dir) {
  if (!fs::exists(run_dir)) return;
  int removed = 0;
  for (auto it = fs::recursive_directory_iterator(run_dir); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && name.starts_with("previous-")) {
      it.disable_recursion_pending();  // a set-aside run stays as it was
      continue;
    }
    if (it->is_regular_file() && is_temporary(name)) {
      std::error_code ec;
      removed += fs::remove(it->path(), ec) ? 1 : 0;
    }
  }
  if (removed > 0) log::debug("removed ", removed, " temporary file(s) of writes cut short in ", run_dir.string());
}

void finish_cut_short(const fs::path& run_dir) {
  if (!fs::exists(run_dir)) return;
  // Each under the rule of the stage that began it.
  const std::string prefix = ".previous-";
  for (const std::string& name : entries_of(run_dir)) {
    if (!name.starts_with(prefix) || !name.ends_with(staging_suffix)) continue;
    const std::string middle = name.substr(prefix.size(), name.size() - prefix.size() - std::string(staging_suffix).size());
    const std::size_t dot = middle.find('.');
    if (dot == std::string::npos) continue;
    const Stage began = middle.substr(dot + 1) == name_of(Stage::train_ae) ? Stage::train_ae : Stage::train;
    const fs::path done = finish(run_dir, run_dir / name, middle.substr(0, dot), began);
    log::info(name_of(began), ": finished setting aside an earlier run's files, cut short before, in ", done.string());
  }
}

fs::path set_aside_outputs(const fs::path& run_dir, Stage stage) {
  if (!fs::exists(run_dir)) return {};
  int found = 0;
  for (const std::string& name : entries_of(run_dir)) found += belongs_to(name, stage);
  if (found == 0) return {};
  const std::string stamp = time_stamp();
  const fs::path staging = staging_name(run_dir, stamp, stage);
  std::error_code ec;
  fs::create_directory(staging, ec);
  if (ec) fail(staging.string(), ": cannot create it to set the previous run's files aside: ", ec.message());
  const fs::path done = finish(run_dir, staging, stamp, stage);
  log::info(name_of(stage), ": starting from scratch; the previous run's files (", found, ") are in ", done.string());
  return done;
}

bool settle_run_folder(const fs::path& run_dir, Stage stage, bool resume, const fs::path& checkpoint) {
  double fresh = 0;  // rank 0's decision, for all: the others contribute 0 to the maximum
  if (mpi::rank() == 0) {
    remove_stale_temporaries(run_dir);
    finish_cut_short(run_dir);
    fresh = !resume || !fs::exists(checkpoint) ? 1 : 0;
    if (fresh != 0) set_aside_outputs(run_dir, stage);
  }
  mpi::allreduce_max(std::span<double>(&fresh, 1));  // also: no rank goes on before rank 0 is done
  return fresh != 0;
}

}  // namespace hernav::pipeline
