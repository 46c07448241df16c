// The hernav executable: everything lives in the library; this only hands over the arguments.
#include "hernav/app/cli.hpp"

int main(int argc, char** argv) { return hernav::app::run_cli(argc, argv); }
