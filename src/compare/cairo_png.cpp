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

void writeSurfacePng(cairo_surface_t* surface, const std::string& path) {
  AtomicFile file(path);
  if (cairo_surface_write_to_png(surface, file.temporaryPath().c_str()) != CAIRO_STATUS_SUCCESS)
    throw UserError("cannot write " + path);
  file.commit();
}

}  // namespace stipple
