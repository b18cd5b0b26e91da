#include "render/streamed_drawing.hpp"

#include <cerrno>
#include <filesystem>
#include <utility>

#include "render/scene.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

bool endsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

DrawingParts splitDrawing(const std::string& text, bool svg, const std::string& path) {
  DrawingParts parts;
  const std::string bad = path + (svg ? ": not a one-layer SVG as stipple writes it" : ": not a CSV as stipple writes it");
  if (!svg) {
    const size_t line = text.find('\n');
    if (line == std::string::npos) throw UserError(bad);
    parts.header = text.substr(0, line + 1);
    parts.body = text.substr(line + 1);
    return parts;
  }
  const std::string footer = "</g>\n</svg>\n";
  const size_t layer = text.find("<g inkscape:groupmode=\"layer\"");
  const size_t open = layer == std::string::npos ? layer : text.find('\n', layer);
  if (open == std::string::npos || !endsWith(text, footer) || text.find("<g ", open) != std::string::npos ||
      open + 1 > text.size() - footer.size())
    throw UserError(bad);
  parts.header = text.substr(0, open + 1);
  parts.body = text.substr(open + 1, text.size() - footer.size() - open - 1);
  parts.footer = footer;
  return parts;
}

StreamedDrawing::StreamedDrawing(const std::string& path, const OutputOptions& options, int width, int height,
                                 bool invert, MarksOfDrawing marksOf, const std::string& note)
    : path_(path), options_(options), marksOf_(std::move(marksOf)), width_(width), height_(height), invert_(invert),
      svg_(std::filesystem::path(path).extension() == ".svg"), note_(note), file_(path) {
  if (path == "-" || (!svg_ && std::filesystem::path(path).extension() != ".csv"))
    throw UserError(path + ": a streamed run writes .svg or .csv files (PDF and PNG need every mark at once)");
  if (options.plotter) throw UserError("--plotter orders every mark of the drawing: it cannot be streamed");
  out_ = std::fopen(file_.temporaryPath().c_str(), "wb");
  if (!out_) throw UserError(withReason(path + ": cannot write", errno));
}

StreamedDrawing::~StreamedDrawing() {
  if (out_) std::fclose(out_);
}

std::string StreamedDrawing::documentOf(const Layer& band) const {
  Drawing drawing;
  drawing.width = width_;
  drawing.height = height_;
  drawing.invert = invert_;
  drawing.layers.push_back(band);
  drawing.layers.back().map = &ink_;
  Scene scene;
  scene.page = pageFor(width_, height_, options_);
  scene.invert = invert_;
  scene.layers = marksOf_(drawing);
  return svg_ ? svgText(scene) : csvText(scene);
}

void StreamedDrawing::write(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), out_) != text.size())
    throw UserError(withReason(path_ + ": cannot write", errno));
}

void StreamedDrawing::addBand(const Layer& band) {
  DrawingParts parts = splitDrawing(documentOf(band), svg_, path_);
  if (!started_) {
    write(parts.header);
    if (svg_ && !note_.empty()) write(note_ + "\n");
    started_ = true;
  }
  write(parts.body);
  marks_ += band.points.size();
}

void StreamedDrawing::finish() {
  if (!started_) addBand(Layer{});
  if (svg_) write("</g>\n</svg>\n");
  std::FILE* out = out_;
  out_ = nullptr;
  if (std::fflush(out) != 0 || std::ferror(out)) {
    const int error = errno;
    std::fclose(out);
    throw UserError(withReason(path_ + ": cannot write", error));
  }
  if (std::fclose(out) != 0) throw UserError(withReason(path_ + ": cannot write", errno));
  file_.commit();
}

}  // namespace stipple
