#pragma once
// A drawing written band by band (streamed runs, pipeline/streamed_job.hpp): the
// same bytes as writeDrawing writes for the whole layer, with only one band's marks
// in memory. SVG and CSV, one layer, no --plotter (its tour needs every mark).
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "render/drawing.hpp"
#include "util/atomic_file.hpp"

namespace stipple {

// A drawing's marks as the style stage makes them (pipeline/drawing_output.hpp's
// drawingMarks): render draws marks, it does not run styles.
using MarksOfDrawing = std::function<std::vector<MarkLayer>(const Drawing&)>;

class StreamedDrawing {
 public:
  // `note`: a line written after the SVG's header (a tile's "<!-- stipple tile K/N -->"),
  // which `stipple merge` reads and drops; empty for none. Throws UserError for an
  // output it cannot stream.
  StreamedDrawing(const std::string& path, const OutputOptions& options, int width, int height, bool invert,
                  MarksOfDrawing marksOf, const std::string& note = "");
  ~StreamedDrawing();
  StreamedDrawing(const StreamedDrawing&) = delete;
  StreamedDrawing& operator=(const StreamedDrawing&) = delete;

  // The marks of `band` (its points in drawing coordinates, with totals set), in order,
  // drawn as one black "ink" layer (the map is not looked at: styles that read it,
  // and tone calibration, cannot be streamed).
  void addBand(const Layer& band);
  size_t marks() const { return marks_; }
  // The footer, then the file appears (in the open OutputGroup, if any).
  void finish();

 private:
  void write(const std::string& text);
  std::string documentOf(const Layer& band) const;

  std::string path_;
  OutputOptions options_;
  MarksOfDrawing marksOf_;
  int width_, height_;
  bool invert_, svg_;
  std::string note_;
  ImportanceMap ink_;  // the layer's name and colour, no pixels
  AtomicFile file_;
  std::FILE* out_ = nullptr;
  bool started_ = false;
  size_t marks_ = 0;
};

// The SVG's or CSV's parts: header (through the layer's opening tag, or the CSV's
// first line), marks, footer. Throws UserError naming `path` when `text` is not one
// layer as stipple writes it.
struct DrawingParts {
  std::string header, body, footer;
};
DrawingParts splitDrawing(const std::string& text, bool svg, const std::string& path);

}  // namespace stipple
