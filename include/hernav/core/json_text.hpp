// The two pieces of JSON text hernav writes by hand (eval.json, result.json, results.json): a
// number (null when not finite, which JSON cannot hold) and a quoted, escaped string.
#pragma once
#include <string>

namespace hernav {

std::string json_number(double v);
std::string json_string(const std::string& s);

}  // namespace hernav
