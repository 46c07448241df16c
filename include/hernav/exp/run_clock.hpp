// A run's working time over every call of `hernav experiment` that worked on it, so that a run
// resumed after a kill states its whole cost. FOLDER/run_calls.csv holds one line per call,
// "started_unix,ended_unix"; a call killed before it could write its end leaves the end empty,
// and the next call fills it with the time of the newest file the killed call wrote there.
#pragma once
#include <filesystem>

namespace hernav::exp {

std::filesystem::path run_calls_file(const std::filesystem::path& folder);

// Opens this call's line at `now_unix`, first closing a line that a killed call left open.
void begin_run_call(const std::filesystem::path& folder, double now_unix);

// Closes this call's line at `now_unix`; returns the seconds of every call's line.
double end_run_call(const std::filesystem::path& folder, double now_unix);

}  // namespace hernav::exp
