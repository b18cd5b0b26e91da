#pragma once
// The drawing after styling: what every output back end renders. Internal to src/render.
#include <algorithm>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/drawing.hpp"
#include "render/mark_outlines.hpp"

namespace stipple {

// Where the drawing sits on the sheet: a map pixel is mmPerPixel() mm, and
// the map's corner is offsetMm() from the sheet's top-left corner.
struct Page {
  int width = 0, height = 0;  // map pixels: the coordinate frame of the marks
  double widthMm = 0, heightMm = 0;  // the sheet
  double scaleMm = 0;                // mm per map pixel
  Vec2 originMm;                     // the map's corner on the sheet
  bool physical = false;  // a size, page or margin was asked for (else: map pixels at the dpi)
  double mmPerPixel() const { return scaleMm; }
  Vec2 offsetMm() const { return originMm; }
  // The sheet's top-left corner, where a plotter's pen starts, in map pixels.
  Vec2 homePixels() const { return {-originMm.x / scaleMm, -originMm.y / scaleMm}; }
  double widthPt() const { return widthMm / 25.4 * 72; }
  double heightPt() const { return heightMm / 25.4 * 72; }
};

// The layout of a width x height map on the sheet the options ask for. Throws UserError.
Page pageFor(int width, int height, const OutputOptions& options);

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
  using PenDots = stipple::PenDots;
  PenDots penDots = PenDots::Auto;
  std::vector<PenLayer> pen;  // one per layer when plotter
  // More marks of each layer after those it holds, piece by piece (SVG and CSV only).
  NextMarks nextMarks;

  RGB paper() const { return invert ? RGB{0, 0, 0} : RGB{1, 1, 1}; }
  // On black paper inks become light: each is drawn as its complement, added.
  RGB inkOf(const MarkLayer& layer) const {
    return invert ? RGB{1 - layer.ink[0], 1 - layer.ink[1], 1 - layer.ink[2]}
                  : RGB{layer.ink[0], layer.ink[1], layer.ink[2]};
  }
  // Several inks overlap like inks on paper (multiply) or light on black (screen).
  bool blendsLayers() const { return layers.size() > 1; }
};

// In linear light, the fraction of the light a layer keeps where it covers
// `coverage` of the paper with an ink of linear reflectance `inkLinear`:
// 1 − a(1 − r), layers multiplying; inverted, the fraction of the darkness,
// 1 − a·c for a light of linear value c (the PNG and drawingLight both use it).
inline double keptFraction(double coverage, double inkLinear, bool invert) {
  return 1 - coverage * (invert ? inkLinear : 1 - inkLinear);
}

// Each mark of layer `index` in order: those it holds, then the scene's next pieces.
template <class Visit>
void forEachMark(const Scene& scene, size_t index, Visit&& visit) {
  for (const Mark& m : scene.layers[index].marks) visit(m);
  if (!scene.nextMarks) return;
  std::vector<Mark> piece;
  while (scene.nextMarks(index, piece))
    for (const Mark& m : piece) visit(m);
}

class TextSink;
// SVG and CSV, streamed through `out` (and whole, as a string, for tests).
void writeSvg(const Scene& scene, TextSink& out);
void writeCsv(const Scene& scene, TextSink& out);
std::string svgText(const Scene& scene);
std::string csvText(const Scene& scene);
void writePdf(const Scene& scene, const std::string& path);
// Dots as disc samples (render/disc_coverage.hpp) in strips; other marks and pen paths by Cairo.
void writePng(const Scene& scene, const std::string& path, double dpi, const RasterWriter& writeRaster);

}  // namespace stipple
