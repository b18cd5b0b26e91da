#include "compare/dot_raster.hpp"

#include <cairo.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace stipple {

double coverageMatchedRadius(double darknessIntegral, size_t count) {
  if (count == 0 || !(darknessIntegral > 0)) return 0;
  return std::sqrt(darknessIntegral / (static_cast<double>(count) * std::numbers::pi));
}

cv::Mat rasteriseDots(const std::vector<Vec2>& centres, double radius, int width, int height) {
  // An alpha-only surface: its 8-bit alpha is exactly the coverage we want.
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_A8, width, height), cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) + " raster");
  {
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
    cairo_set_source_rgba(cr.get(), 0, 0, 0, 1);
    // One path of same-direction circles under the non-zero winding rule: the
    // union is filled once, so antialiased edges of overlapping dots do not stack.
    cairo_set_fill_rule(cr.get(), CAIRO_FILL_RULE_WINDING);
    if (radius > 0) {
      for (const Vec2& c : centres) {
        cairo_new_sub_path(cr.get());
        cairo_arc(cr.get(), c.x, c.y, radius, 0, 2 * std::numbers::pi);
      }
      cairo_fill(cr.get());
    }
  }
  cairo_surface_flush(surface.get());
  const cv::Mat alpha(height, width, CV_8UC1, cairo_image_surface_get_data(surface.get()),
                      static_cast<size_t>(cairo_image_surface_get_stride(surface.get())));
  cv::Mat darkness;
  alpha.convertTo(darkness, CV_32F, 1.0 / 255);
  return darkness;
}

}  // namespace stipple
