#pragma once
// What the styles draw: the relaxed points of each ink layer, in map pixels.
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "io/importance_map.hpp"
#include "render/marks.hpp"
#include "util/units.hpp"

namespace stipple {

struct Stipple {
  Vec2 position;     // map pixel coordinates
  float importance;  // I at the point, in the map's own units
};

struct Layer {
  const ImportanceMap* map = nullptr;  // for styles that look at image structure
  std::vector<Stipple> points;
  bool relaxed = false;  // moved by the relaxation table: such points overlap less (the tone rule)
  // Set when `points` are one band of a layer drawn band by band (a streamed run): the
  // whole layer's sum of importance and point count, which the tone rule's mark area
  // needs (toneArea) and the band alone cannot give.
  struct Totals {
    double importanceSum = 0;
    size_t points = 0;
  };
  std::optional<Totals> totals;
};

struct Drawing {
  int width = 0, height = 0;  // map size in pixels: the drawing's coordinate frame
  std::vector<Layer> layers;
  bool invert = false;        // white marks on black paper
};

// A raster halftone (any method of the comparisons) as a layer of points:
// one point at the centre of every pixel of `dots` (CV_8UC1) that is not 0,
// so every style can draw a dithered image too.
Layer rasterLayer(const cv::Mat& dots, const ImportanceMap* map);

// Physical size and format of the output. The drawing keeps the map's aspect:
// widthMm and/or heightMm size it (both: fitted into that box); without them
// it fills the page inside the margins, or, without a page, is the map's
// pixels at 96 dpi (kUnsizedDpi). `dpi` is the PNG's resolution (raised
// when the marks would be smaller than its pixels, see DrawingReport). With a page, a drawing that does not fit inside the
// margins is an error; without one, the sheet is the drawing plus the margins.
// The drawing is centred on the sheet.
struct OutputOptions {
  std::string style = "dots";
  std::vector<std::string> styleOptions;  // "key=value", checked by the style: unknown keys are errors
  std::optional<double> widthMm, heightMm;
  std::optional<PageSizeMm> page;    // the sheet (--page)
  std::optional<double> marginMm;    // blank border; default kDefaultMarginMm with a page, else 0
  double dpi = 96;
  int pngLevel = 1;      // zlib level of PNG output: 1 is the fastest that compresses, 9 the smallest
  bool plotter = false;  // pen-plotter paths in a travel-optimised order (SVG)
  double plotterSeconds = 4;  // time limit of the tour improvement
};

inline constexpr double kDefaultMarginMm = 10;
inline constexpr double kUnsizedDpi = 96;

// Pen-up travel of the plotter order, from the sheet's top-left corner and back,
// before (the sampler's order) and after optimisation.
struct PlotterReport {
  size_t marks = 0;
  double travelBeforeMm = 0, travelAfterMm = 0;
  double seconds = 0;
};

struct DrawingReport {
  size_t marks = 0;
  std::optional<PlotterReport> plotter;  // set when OutputOptions::plotter
};

// One line for stderr, e.g. "plotter: 20000 marks, pen-up travel 51234 mm -> 8123 mm (0.4 s)".
std::string describe(const PlotterReport& report);

// Draws to path by extension: .svg .pdf .png, or .csv (x,y,radius per mark);
// "-" writes SVG to stdout. Written atomically. Throws UserError on bad options.
// options.style is a style name or a preset FILE.txt (see styles/style.hpp).
DrawingReport writeDrawing(const Drawing& drawing, const std::string& path, const OutputOptions& options);

// The marks writeDrawing draws, one MarkLayer per layer (map pixels): what
// the CSV lists, for callers that want them as numbers (the Python module).
std::vector<MarkLayer> drawingMarks(const Drawing& drawing, const OutputOptions& options);

// The drawing as seen, at the map's resolution: the linear light each map
// pixel reflects (CV_32FC3, R G B in [0, 1]), from the same marks every output
// draws, antialiased, each ink with its own colour, layers composed as the PNG
// composes them (inks on paper multiply in linear light). For comparisons of
// methods and for tests.
cv::Mat drawingLight(const Drawing& drawing, const OutputOptions& options);

// 1 − the Rec. 709 luminance of drawingLight (CV_32FC1): for black ink, the
// coverage; for coloured inks, how dark the drawing looks, not how much ink.
cv::Mat drawingDarkness(const Drawing& drawing, const OutputOptions& options);

// Throws UserError for an unknown style or preset, a bad style option or ink,
// or a glyph file that cannot be read: checks to run before long work.
void checkStyle(const OutputOptions& options);

// The output formats writeDrawing accepts, for early checks of -o.
bool isSupportedOutput(const std::string& path);

// Throws UserError for an output writeDrawing would refuse: an unknown
// format, or --plotter with a CSV (which has no paths).
void checkOutput(const std::string& path, const OutputOptions& options);

}  // namespace stipple
