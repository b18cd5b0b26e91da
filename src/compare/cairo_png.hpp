#pragma once
// Cairo image surfaces for the report: from darkness, to PNG files written atomically.
#include <cairo.h>

#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace stipple {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

// A white RGB surface; throws std::runtime_error when Cairo cannot make it.
SurfacePtr whiteSurface(int width, int height);
ContextPtr contextFor(cairo_surface_t* surface);

// Darkness (CV_32FC1 in [0, 1]) as grey: 0 white, 1 black.
SurfacePtr surfaceFromDarkness(const cv::Mat& darkness);

// Writes the surface as PNG to `path`, atomically; throws UserError on failure.
void writeSurfacePng(cairo_surface_t* surface, const std::string& path);

}  // namespace stipple
