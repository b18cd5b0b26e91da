#pragma once
// The back ends: a styled drawing (model/drawing.hpp) written as SVG, PDF, PNG or CSV.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "model/drawing.hpp"
#include "util/units.hpp"

namespace stipple {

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

// A PNG's pixels as the back end draws them (8-bit sRGB, grey or RGB, rows top
// first): writing them to a file is the I/O layer's (io/image_output.hpp).
struct RasterPixels {
  int width = 0, height = 0, channels = 0;
  const unsigned char* pixels = nullptr;
};
using RasterWriter = std::function<void(const std::string& path, const RasterPixels& pixels)>;

// Draws to path by extension: .svg .pdf .png (its pixels handed to writeRaster), or
// .csv (x,y,radius per mark); "-" writes SVG to stdout. Written atomically. Throws
// UserError on bad options.
DrawingReport writeStyledDrawing(StyledDrawing drawing, const std::string& path, const OutputOptions& options,
                                 const RasterWriter& writeRaster);

// A drawing's marks made piece by piece as the writer asks for them, so that they are
// never all held at once: `next(layer, marks)` replaces `marks` with the layer's next
// piece (in order, after those its MarkLayer already holds), false once there are no more.
using NextMarks = std::function<bool(size_t layer, std::vector<Mark>& marks)>;
// The same with the marks from `next`: CSV and SVG write each piece as it comes; the
// other formats (and --plotter, whose tour needs every mark) collect them first.
DrawingReport writeStyledDrawing(StyledDrawing drawing, const NextMarks& next, const std::string& path,
                                 const OutputOptions& options, const RasterWriter& writeRaster);

// The drawing as seen, at the map's resolution: the linear light each map
// pixel reflects (CV_32FC3, R G B in [0, 1]), from the same marks every output
// draws, antialiased, each ink with its own colour, layers composed as the PNG
// composes them (inks on paper multiply in linear light).
cv::Mat styledLight(const StyledDrawing& drawing);

// The output formats writeStyledDrawing accepts, for early checks of -o.
bool isSupportedOutput(const std::string& path);

// Throws UserError for an output writeStyledDrawing would refuse: an unknown
// format, or --plotter with a CSV (which has no paths).
void checkOutput(const std::string& path, const OutputOptions& options);

// The layer's ink coverage in [0, 1] per map pixel (CV_32FC1), as the PNG draws it:
// what tone calibration compares with the map.
cv::Mat coverageOf(const MarkLayer& layer, int width, int height);

}  // namespace stipple
