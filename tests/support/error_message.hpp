// The message of the hernav::Error a call throws ("" when it throws none), for tests that check
// what an error says.
#pragma once
#include <string>

#include "hernav/core/error.hpp"

namespace hernav::test {

template <class F>
std::string error_message(const F& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace hernav::test
