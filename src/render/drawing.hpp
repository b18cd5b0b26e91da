#pragma once
// What the styles draw: the relaxed points of each ink layer, in map pixels.
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "io/importance_map.hpp"

namespace stipple {

struct Stipple {
  Vec2 position;     // map pixel coordinates
  float importance;  // I at the point, in the map's own units
};

struct Layer {
  const ImportanceMap* map = nullptr;  // for styles that look at image structure
  std::vector<Stipple> points;
};

struct Drawing {
  int width = 0, height = 0;  // map size in pixels: the drawing's coordinate frame
  std::vector<Layer> layers;
  bool invert = false;        // white marks on black paper
};

// Physical size and format of the output; unset sizes follow the map's pixels at `dpi`.
struct OutputOptions {
  std::string style = "dots";
  std::vector<std::string> styleOptions;  // "key=value", checked by the style: unknown keys are errors
  std::optional<double> widthMm, heightMm;
  double dpi = 96;
  bool plotter = false;  // pen-plotter paths in a travel-optimised order (SVG)
};

// Draws to path by extension: .svg .pdf .png, or .csv (x,y,radius per mark);
// "-" writes SVG to stdout. Written atomically. Throws UserError on bad options.
void writeDrawing(const Drawing& drawing, const std::string& path, const OutputOptions& options);

// The output formats writeDrawing accepts, for early checks of -o.
bool isSupportedOutput(const std::string& path);

}  // namespace stipple
