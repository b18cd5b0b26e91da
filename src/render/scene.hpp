#pragma once
// The drawing after styling: what every output back end renders. Internal to src/render.
#include <algorithm>
#include <string>
#include <vector>

#include "render/drawing.hpp"
#include "render/marks.hpp"

namespace stipple {

struct Page {
  int width = 0, height = 0;  // map pixels: the coordinate frame of the marks
  double widthMm = 0, heightMm = 0;
  bool physical = false;  // a size was asked for (else: map pixels at the dpi)
  // The drawing keeps its aspect: fitted into the page and centred.
  double mmPerPixel() const { return std::min(widthMm / width, heightMm / height); }
  Vec2 offsetMm() const { return {(widthMm - width * mmPerPixel()) / 2, (heightMm - height * mmPerPixel()) / 2}; }
  double widthPt() const { return widthMm / 25.4 * 72; }
  double heightPt() const { return heightMm / 25.4 * 72; }
};

struct RGB {
  double r = 0, g = 0, b = 0;
};

// A layer's pen paths in drawing order, for --plotter.
struct PenLayer {
  std::vector<Polyline> paths;  // closed loops are drawn back to their first point
  std::vector<bool> closed;
};

struct Scene {
  Page page;
  bool invert = false;
  std::vector<MarkLayer> layers;
  bool plotter = false;
  double penWidth = 1;  // map pixels
  std::vector<PenLayer> pen;  // one per layer when plotter

  RGB paper() const { return invert ? RGB{0, 0, 0} : RGB{1, 1, 1}; }
  // On black paper inks become light: each is drawn as its complement, added.
  RGB inkOf(const MarkLayer& layer) const {
    return invert ? RGB{1 - layer.ink[0], 1 - layer.ink[1], 1 - layer.ink[2]}
                  : RGB{layer.ink[0], layer.ink[1], layer.ink[2]};
  }
  // Several inks overlap like inks on paper (multiply) or light on black (screen).
  bool blendsLayers() const { return layers.size() > 1; }
};

std::string svgText(const Scene& scene);
std::string csvText(const Scene& scene);
void writePdf(const Scene& scene, const std::string& path);
void writePng(const Scene& scene, const std::string& path, double dpi);

}  // namespace stipple
