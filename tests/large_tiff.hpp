#pragma once
// A large 8-bit tiled TIFF (zip, 256-pixel tiles) of rings over a ramp, written a row of
// tiles at a time so that it is never held whole: the image of StreamedJob's
// larger-than-memory test, and of scripts/bench-streamed.sh through
// tests/tools/write_large_tiff.cpp.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace stipple::testing {

inline void writeLargeTiff(const std::string& path, int w, int h) {
  constexpr int kTile = 256;
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error(path + ": no TIFF writer");
  OIIO::ImageSpec spec(w, h, 1, OIIO::TypeDesc::UINT8);
  spec.tile_width = spec.tile_height = kTile;
  spec.attribute("compression", "zip");
  if (!out->open(path, spec)) throw std::runtime_error(path + ": " + out->geterror());
  std::vector<unsigned char> rows(static_cast<size_t>(w) * kTile);
  std::vector<double> ring(static_cast<size_t>(w));
  for (int y0 = 0; y0 < h; y0 += kTile) {
    const int y1 = std::min(h, y0 + kTile);
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) {
        // Columns x and w - x lie at the same distance from the centre (x - w/2 negated,
        // exactly): the cosine, most of the writer's time, once for both.
        const size_t column = static_cast<size_t>(x), mirror = static_cast<size_t>(w - x);
        ring[column] = mirror < column ? ring[mirror]
                                       : 0.5 + 0.5 * std::cos(std::hypot(x - w / 2.0, y - h / 2.0) / 300.0);
        rows[static_cast<size_t>(y - y0) * w + x] = static_cast<unsigned char>(40 + 200 * ring[column] * x / w);
      }
    if (!out->write_tiles(0, w, y0, y1, 0, 1, OIIO::TypeDesc::UINT8, rows.data()))
      throw std::runtime_error(path + ": " + out->geterror());
  }
  if (!out->close()) throw std::runtime_error(path + ": " + out->geterror());
}

}  // namespace stipple::testing
