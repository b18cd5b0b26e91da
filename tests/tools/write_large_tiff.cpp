// stipple_write_large_tiff PATH WxH: the large test image (tests/large_tiff.hpp) for
// scripts/bench-streamed.sh, e.g. 40000x30000 (1.2 gigapixels) without holding it.
#include <cstdio>
#include <exception>

#include "../large_tiff.hpp"

int main(int argc, char** argv) {
  int w = 0, h = 0;
  if (argc != 3 || std::sscanf(argv[2], "%dx%d", &w, &h) != 2 || w < 1 || h < 1) {
    std::fprintf(stderr, "usage: stipple_write_large_tiff PATH WxH\n");
    return 2;
  }
  try {
    stipple::testing::writeLargeTiff(argv[1], w, h);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stipple_write_large_tiff: %s\n", e.what());
    return 1;
  }
  return 0;
}
