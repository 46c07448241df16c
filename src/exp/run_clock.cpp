#include "hernav/exp/run_clock.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "hernav/core/files.hpp"

namespace hernav::exp {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHeader = "started_unix,ended_unix\n";

struct Call {
  double started = 0;
  double ended = -1;  // -1: the call never wrote its end (it was killed)
};

std::vector<Call> read_calls(const fs::path& file) {
  std::vector<Call> calls;
  if (!fs::exists(file)) return calls;
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos) continue;
    Call c;
    c.started = std::atof(line.substr(0, comma).c_str());
    const std::string end = line.substr(comma + 1);
    if (!end.empty()) c.ended = std::atof(end.c_str());
    calls.push_back(c);
  }
  return calls;
}

// Unix seconds to the millisecond (a stream's default 6 digits would round them to 1000 s).
std::string unix_text(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", t);
  return text;
}

void write_calls(const fs::path& file, const std::vector<Call>& calls) {
  std::string text = kHeader;
  for (const auto& c : calls) text += unix_text(c.started) + "," + (c.ended < 0 ? "" : unix_text(c.ended)) + "\n";
  write_file_atomic(file, text);
}

// The modification time of the newest file under `folder` (run_calls.csv aside), in unix seconds.
double newest_write(const fs::path& folder, const fs::path& skip) {
  double newest = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    struct stat s {};
    if (it->path() == skip || ::stat(it->path().c_str(), &s) != 0 || !S_ISREG(s.st_mode)) continue;
    newest = std::max(newest, double(s.st_mtim.tv_sec) + 1e-9 * double(s.st_mtim.tv_nsec));
  }
  return newest;
}

}  // namespace

fs::path run_calls_file(const fs::path& folder) { return folder / "run_calls.csv"; }

void begin_run_call(const fs::path& folder, double now_unix) {
  make_directories(folder);
  const fs::path file = run_calls_file(folder);
  auto calls = read_calls(file);
  for (auto& c : calls)
    if (c.ended < 0) c.ended = std::clamp(newest_write(folder, file), c.started, now_unix);
  calls.push_back(Call{now_unix, -1});
  write_calls(file, calls);
}

double end_run_call(const fs::path& folder, double now_unix) {
  const fs::path file = run_calls_file(folder);
  auto calls = read_calls(file);
  if (calls.empty() || calls.back().ended >= 0) calls.push_back(Call{now_unix, -1});
  calls.back().ended = now_unix;
  write_calls(file, calls);
  double seconds = 0;
  for (const auto& c : calls) seconds += c.ended - c.started;
  return seconds;
}

}  // namespace hernav::exp
