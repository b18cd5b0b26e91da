#include <CLI/CLI.hpp>

#include "cli/lut_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"stipple: blue-noise stippling by Penrose-tiling importance sampling"};
  stipple::registerLutCommand(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
