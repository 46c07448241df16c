// Compiled with task's include view by the test architecture.task_sees_core: a header of a
// module below task (core) is visible.
#include "hernav/core/error.hpp"

int main() { return 0; }
