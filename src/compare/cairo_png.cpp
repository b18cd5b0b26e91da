#include "compare/cairo_png.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace stipple {

SurfacePtr whiteSurface(int width, int height) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) + " image");
  ContextPtr cr = contextFor(surface.get());
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  return surface;
}

ContextPtr contextFor(cairo_surface_t* surface) { return {cairo_create(surface), cairo_destroy}; }

SurfacePtr surfaceFromDarkness(const cv::Mat& darkness) {
  CV_Assert(darkness.type() == CV_32FC1);
  SurfacePtr surface = whiteSurface(darkness.cols, darkness.rows);
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < darkness.rows; ++y) {
    auto* row = reinterpret_cast<uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < darkness.cols; ++x) {
      const auto grey = static_cast<uint32_t>(std::lround(255 * (1 - std::clamp(darkness.at<float>(y, x), 0.0f, 1.0f))));
      row[x] = 0xff000000u | grey << 16 | grey << 8 | grey;
    }
  }
  cairo_surface_mark_dirty(surface.get());
  return surface;
}

// Encoded in memory and written by writeFileAtomically: Cairo's own file writer does not
// check fclose, where a full disk shows.
void writeSurfacePng(cairo_surface_t* surface, const std::string& path) {
  std::string encoded;
  const auto append = [](void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface, append, &encoded);
  if (status != CAIRO_STATUS_SUCCESS) throw UserError(path + ": cannot write (" + cairo_status_to_string(status) + ")");
  writeFileAtomically(path, encoded);
}

}  // namespace stipple
