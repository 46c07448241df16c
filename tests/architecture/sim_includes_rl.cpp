// Compiled with sim's include view by the test architecture.sim_cannot_include_rl: rl is above
// sim, so this include must fail ("No such file or directory"), as it would in src/sim/.
#include "hernav/rl/agent.hpp"

int main() { return 0; }
