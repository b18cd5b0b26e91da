#pragma once
// A drawing written band by band (streamed runs, pipeline/streamed_job.hpp): the
// same bytes as writeDrawing writes for the whole drawing, with only one band's marks
// in memory. SVG, CSV and PNG, one layer or several (a colour mode's inks), no
// --plotter (its tour needs every mark). An SVG or CSV of several layers writes the
// first layer's marks to the file and each other layer's to a temporary file of its own
// beside it, appended in order at the end (each layer's group is whole in the file);
// PDF too: the bands' dots are kept (40 bytes each, no map) and drawn into Cairo's page
// at the end, as writePdf draws them (Cairo records a page whole until it is finished).
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/drawing.hpp"
#include "util/atomic_file.hpp"

namespace stipple {

// A drawing's marks as the style stage makes them (pipeline/drawing_output.hpp's
// drawingMarks): render draws marks, it does not run styles.
using MarksOfDrawing = std::function<std::vector<MarkLayer>(const Drawing&)>;

struct Scene;

// A PNG of discs drawn in strips of rows (render/cairo_render.cpp): writePng draws its
// discs through these functions, and a streamed run draws each strip with them once
// every mark that reaches it is known, so both write the same pixels.
struct PngRaster {
  int width = 0, height = 0, channels = 1;
  int subpixels = 1;  // k x k subpixels a PNG pixel (1 for discs; else from the marks' mean radius)
  int stripRows = 1;  // PNG rows a strip; the strips are the same for any band height
  bool inStrips = false;  // discs, drawn in strips
  int strips() const { return (height + stripRows - 1) / stripRows; }
};
// The raster writePng draws for `scene` (page, inks; its marks are looked at only when
// they are not all discs, whose mean size sets Cairo's subpixels) at `dpi`, with `marks`
// marks in all layers (the strips' height). Throws UserError naming `path` for a PNG too
// large.
PngRaster pngRaster(const Scene& scene, double dpi, size_t marks, const std::string& path);
// The strips [first, last] a disc reaches into (first > last: none), with a row to spare;
// ...ByRows: of a disc covering map rows [top, bottom].
std::pair<int, int> stripsReached(const PngRaster& raster, const Scene& scene, double dpi, const Mark& mark);
std::pair<int, int> stripsReachedByRows(const PngRaster& raster, const Scene& scene, double dpi, double top,
                                        double bottom);
// Strip `strip`'s rows (raster.stripRows of them, fewer at the bottom), composed into
// `out` (width x channels bytes a row): `layers` (scene.layers' inks, in order) hold
// at least every disc that reaches the strip, in any order.
void drawPngStrip(const PngRaster& raster, const Scene& scene, double dpi, int strip,
                  const std::vector<MarkLayer>& layers, unsigned char* out, const std::string& path);
MarkLayer withoutMarks(const MarkLayer& layer);

// A one-page PDF drawn in pieces (render/cairo_render.cpp; writePdf is one piece): the
// page and its paper from `page` (its marks are not looked at), then each draw()'s
// layers as writePdf draws layers. Cairo records the page until finish() writes it, so
// its memory grows with the marks drawn; nothing else is held. Throws UserError naming
// `path` (a page too large, Cairo's errors).
class PdfPage {
 public:
  PdfPage(const Scene& page, const std::string& path);
  ~PdfPage();  // unfinished: Cairo's file is left for the caller's temporary to remove
  PdfPage(const PdfPage&) = delete;
  PdfPage& operator=(const PdfPage&) = delete;
  void draw(const Scene& marks);
  void finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
  std::string path_;
};

// Where a streamed PNG's rows go: the I/O layer's row writer (io/image_output.hpp's
// SrgbPngWriter), opened with the PNG's size; rows top first; finish() makes the file appear.
class PngRows {
 public:
  virtual ~PngRows() = default;
  virtual void write(const unsigned char* rows, int count) = 0;
  virtual void finish() = 0;
};
using OpenPngRows = std::function<std::unique_ptr<PngRows>(const std::string& path, int width, int height, int channels)>;

class StreamedDrawing {
 public:
  // `note`: a line written after the SVG's header (a tile's "<!-- stipple tile K/N -->"),
  // which `stipple merge` reads and drops; empty for none. Throws UserError for an
  // output it cannot stream.
  // `openPng`: how to write a .png (refused without).
  // `inks`: each layer's name and colour (no pixels), in order; one black "ink" by default.
  StreamedDrawing(const std::string& path, const OutputOptions& options, int width, int height, bool invert,
                  MarksOfDrawing marksOf, const std::string& note = "", OpenPngRows openPng = {},
                  std::vector<ImportanceMap> inks = {ImportanceMap{}});
  ~StreamedDrawing();
  StreamedDrawing(const StreamedDrawing&) = delete;
  StreamedDrawing& operator=(const StreamedDrawing&) = delete;

  // The marks of `band` (one Layer a layer, in the inks' order: its points in drawing
  // coordinates, with totals set), in order. A layer's map, if set, is the rows around
  // the band that its style reads (Layer::mapTop; oriented marks) with the layer's name
  // and ink; unset, the ink's. Tone calibration cannot be streamed.
  // `rows`: the band's rows [y0, y1) of the image, in order band after band.
  void addBand(const std::vector<Layer>& band, std::pair<int, int> rows);
  size_t marks() const { return marks_; }
  // The marks every band will add, for a PNG's strip height (about 1024 marks a strip on
  // average, as in memory; the strips' bytes do not depend on it). Before the first addBand.
  void expectMarks(size_t marks) { expectedMarks_ = marks; }
  // The footer, then the file appears (in the open OutputGroup, if any).
  void finish();

 private:
  void write(std::FILE* out, const std::string& text);
  Scene sceneOf(const std::vector<Layer>& band) const;
  std::string documentOf(const std::vector<Layer>& band, size_t layer) const;
  void startLayerFiles(const std::vector<std::string>& documents);
  void appendLayerFiles();
  void addPngBand(const std::vector<Layer>& band, std::pair<int, int> rows);
  void addPdfBand(const std::vector<Layer>& band);
  void startPageScene(const Scene& band);
  std::vector<MarkLayer> inksWithoutMarks() const;  // pageScene_'s layers, empty
  void writePngStrips(int end);

  std::string path_;
  OutputOptions options_;
  MarksOfDrawing marksOf_;
  int width_, height_;
  bool invert_, svg_, png_, pdf_;
  std::string note_;
  std::vector<ImportanceMap> inks_;  // the layers' names and colours, no pixels
  AtomicFile file_;
  std::FILE* out_ = nullptr;
  // SVG and CSV of several layers: layer k >= 1's marks until finish() appends them, after
  // separators_[k] (the SVG's "</g>" and layer k's opening tag; nothing in a CSV).
  std::vector<std::unique_ptr<AtomicFile>> layerFiles_;  // never committed: removed
  std::vector<std::FILE*> layerOut_;
  std::vector<std::string> separators_;
  bool started_ = false;
  size_t marks_ = 0;
  // PNG and PDF: the page and the layers' inks; a PDF's also holds every band's marks
  // until finish() draws them (a PNG's holds none: they wait in pending_ by strip).
  std::unique_ptr<Scene> pageScene_;
  // PNG
  OpenPngRows openPng_;
  std::unique_ptr<PngRows> pngRows_;
  PngRaster raster_;
  size_t expectedMarks_ = 0;
  std::map<int, std::vector<MarkLayer>> pending_;  // strip -> the marks that reach it, by layer
  int nextStrip_ = 0;                              // strips before it are written
  double reachUp_ = 0;                             // the farthest a disc reached above its band's first row
  // PDF (after file_: an unfinished page is written by Cairo as it is destroyed, then removed)
  std::unique_ptr<PdfPage> pdfPage_;
};

// The SVG's or CSV's parts: header (through the layer's opening tag, or the CSV's
// first line), marks, footer. Throws UserError naming `path` when `text` is not one
// layer as stipple writes it.
struct DrawingParts {
  std::string header, body, footer;
};
DrawingParts splitDrawing(const std::string& text, bool svg, const std::string& path);
// The same for each document of a drawing of several layers whose layer k holds marks in
// the k-th document only (a streamed band): layer k's marks are the k-th part's body;
// the first part has the header and footer.
std::vector<DrawingParts> splitLayers(const std::vector<std::string>& documents, bool svg, const std::string& path);
// An SVG's "</g>\n" and layer k's opening tag line, from one of those documents.
std::string layerSeparator(const std::string& document, size_t k, const std::string& path);

}  // namespace stipple
