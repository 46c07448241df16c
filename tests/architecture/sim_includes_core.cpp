// Compiled with sim's include view by the test architecture.sim_sees_core: a header of a module
// below sim (core) is visible.
#include "hernav/core/error.hpp"

int main() { return 0; }
