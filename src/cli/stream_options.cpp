#include "cli/stream_options.hpp"

namespace stipple {

void addStreamOptions(CLI::App& app, int& bandRows, std::string& tile, std::string& planPath) {
  app.add_option("--band-rows", bandRows,
                 "Stream one image too large for memory in bands of R rows (SVG or CSV; --relax 0, dots): "
                 "memory holds one band, not the image")
      ->check(CLI::Range(1, 1 << 24))
      ->group("Large images and clusters");
  app.add_option("--tile", tile, "K/N: draw only the K-th of N tiles (whole bands) of one image, for 'stipple merge'")
      ->group("Large images and clusters");
  app.add_option("--stream-plan", planPath,
                 "FILE: the first pass of a streamed run (integral, magnitude, count): read if it exists, else "
                 "computed and written, so tiles share it")
      ->group("Large images and clusters");
}

}  // namespace stipple
