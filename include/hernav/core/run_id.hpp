// A run's identity (docs/reliability.md): 16 hex digits drawn when a stage starts from scratch,
// kept across resumes, and written into every checkpoint and summary the run makes, so a file
// says which run made it and a stage can refuse inputs from another run.
#pragma once
#include <string>

namespace hernav {

// A fresh id: drawn from the OS's entropy and the clock, so two runs never share one.
std::string new_run_id();

}  // namespace hernav
