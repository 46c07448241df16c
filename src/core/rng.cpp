#include "hernav/core/rng.hpp"

#include <sstream>

#include "hernav/core/error.hpp"

namespace hernav {

std::string Rng::save_state() const {
  std::ostringstream out;
  out << engine_;
  return out.str();
}

void Rng::load_state(const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 engine;
  in >> engine;
  if (in.fail()) fail("random-number state is damaged");
  engine_ = engine;
}

}  // namespace hernav
