#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"stipple: blue-noise stippling by Penrose-tiling importance sampling"};
  CLI11_PARSE(app, argc, argv);
  return 0;
}
