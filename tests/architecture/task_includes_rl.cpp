// Compiled with task's include view by the test architecture.task_cannot_include_rl: rl is above
// task (it runs its episodes through task), so this include must fail ("No such file or
// directory"), as it would in src/task/.
#include "hernav/rl/replay.hpp"

int main() { return 0; }
