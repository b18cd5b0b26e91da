#include "render/streamed_drawing.hpp"

#include <algorithm>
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

// Where layer k's opening tag starts in an SVG of every layer (documentOf).
size_t layerTagAt(const std::string& document, size_t k, const std::string& path) {
  size_t at = 0;
  for (size_t g = 0; g <= k; ++g, ++at)
    if ((at = document.find("<g inkscape:groupmode=\"layer\"", at)) == std::string::npos)
      throw UserError(path + ": not a layered drawing as stipple writes it");
  return at - 1;
}

// Each layer's document (documentOf) taken apart: layer 0's header (through its group's
// opening tag, or the CSV's first line) and footer, and each layer's marks.
std::vector<DrawingParts> splitLayers(const std::vector<std::string>& documents, bool svg, const std::string& path) {
  std::vector<DrawingParts> parts;
  if (documents.size() == 1) return {splitDrawing(documents.front(), svg, path)};
  const std::string bad = path + ": not a layered drawing as stipple writes it";
  for (size_t k = 0; k < documents.size(); ++k) {
    const std::string& text = documents[k];
    DrawingParts p;
    if (!svg) {
      const size_t line = text.find('\n');
      if (line == std::string::npos) throw UserError(bad);
      p.header = text.substr(0, line + 1), p.body = text.substr(line + 1);
    } else {
      const size_t start = text.find('\n', layerTagAt(text, k, path));
      const size_t end = start == std::string::npos ? start : text.find("</g>\n", start);
      if (end == std::string::npos || !endsWith(text, "</g>\n</svg>\n")) throw UserError(bad);
      p.header = text.substr(0, text.find('\n', layerTagAt(text, 0, path)) + 1);
      p.body = text.substr(start + 1, end - start - 1);
      p.footer = "</g>\n</svg>\n";
    }
    parts.push_back(std::move(p));
  }
  return parts;
}

// What comes between layer k - 1's marks and layer k's in an SVG: "</g>" and layer k's
// opening tag, from a document of every layer (documentOf).
std::string layerSeparator(const std::string& document, size_t k, const std::string& path) {
  const size_t open = layerTagAt(document, k, path);
  const size_t end = document.find('\n', open);
  if (open < 5 || end == std::string::npos || document.compare(open - 5, 5, "</g>\n") != 0)
    throw UserError(path + ": not a layered drawing as stipple writes it");
  return document.substr(open - 5, end + 1 - (open - 5));
}

StreamedDrawing::StreamedDrawing(const std::string& path, const OutputOptions& options, int width, int height,
                                 bool invert, MarksOfDrawing marksOf, const std::string& note, OpenPngRows openPng,
                                 std::vector<ImportanceMap> inks)
    : path_(path), options_(options), marksOf_(std::move(marksOf)), width_(width), height_(height), invert_(invert),
      svg_(std::filesystem::path(path).extension() == ".svg"), png_(std::filesystem::path(path).extension() == ".png"),
      pdf_(std::filesystem::path(path).extension() == ".pdf"), note_(note), inks_(std::move(inks)), file_(path),
      openPng_(std::move(openPng)) {
  if (path == "-" || (!svg_ && !pdf_ && !(png_ && openPng_) && std::filesystem::path(path).extension() != ".csv"))
    throw UserError(path + ": a streamed run writes .svg, .csv, .pdf or .png files");
  if (options.plotter) throw UserError("--plotter orders every mark of the drawing: it cannot be streamed");
  if (png_ || pdf_) return;  // their writers open their own files (a PNG once its size is known)
  out_ = std::fopen(file_.temporaryPath().c_str(), "wb");
  if (!out_) throw UserError(withReason(path + ": cannot write", errno));
}

StreamedDrawing::~StreamedDrawing() {
  if (out_) std::fclose(out_);
  for (std::FILE* out : layerOut_)
    if (out) std::fclose(out);
}

Scene StreamedDrawing::sceneOf(const std::vector<Layer>& band) const {
  Drawing drawing;
  drawing.width = width_;
  drawing.height = height_;
  drawing.invert = invert_;
  drawing.layers = band;
  for (size_t k = 0; k < band.size(); ++k)
    if (!band[k].map) drawing.layers[k].map = &inks_[k];
  Scene scene;
  scene.page = pageFor(width_, height_, options_);
  scene.invert = invert_;
  scene.layers = marksOf_(drawing);
  return scene;
}

// The document of every layer with only `layer`'s points: its marks alone in their
// group (the SVG) or lines (the CSV), which the layers' files take apart.
std::string StreamedDrawing::documentOf(const std::vector<Layer>& band, size_t layer) const {
  std::vector<Layer> one(band.size());
  for (size_t k = 0; k < band.size(); ++k) {
    one[k].map = band[k].map, one[k].relaxed = band[k].relaxed, one[k].totals = band[k].totals;
    one[k].mapTop = band[k].mapTop;
  }
  one[layer].points = band[layer].points;
  const Scene scene = sceneOf(one);
  return svg_ ? svgText(scene) : csvText(scene);
}

void StreamedDrawing::write(std::FILE* out, const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), out) != text.size())
    throw UserError(withReason(path_ + ": cannot write", errno));
}

void StreamedDrawing::addBand(const std::vector<Layer>& band, std::pair<int, int> rows) {
  if (png_) return addPngBand(band, rows);
  if (pdf_) return addPdfBand(band);
  std::vector<std::string> documents;
  for (size_t k = 0; k < band.size(); ++k) documents.push_back(documentOf(band, k));
  const std::vector<DrawingParts> parts = splitLayers(documents, svg_, path_);
  if (!started_) {
    write(out_, parts.front().header);
    if (svg_ && !note_.empty()) write(out_, note_ + "\n");
    startLayerFiles(documents);
    started_ = true;
  }
  write(out_, parts.front().body);
  for (size_t k = 1; k < parts.size(); ++k) write(layerOut_[k], parts[k].body);
  for (const Layer& layer : band) marks_ += layer.points.size();
}

// Layer k's temporary (for k >= 1) and what comes before its marks in the file.
void StreamedDrawing::startLayerFiles(const std::vector<std::string>& documents) {
  layerFiles_.resize(documents.size());
  layerOut_.assign(documents.size(), nullptr);
  separators_.assign(documents.size(), "");
  for (size_t k = 1; k < documents.size(); ++k) {
    if (svg_) separators_[k] = layerSeparator(documents[k], k, path_);
    layerFiles_[k] = std::make_unique<AtomicFile>(path_ + ".layer" + std::to_string(k + 1));
    layerOut_[k] = std::fopen(layerFiles_[k]->temporaryPath().c_str(), "w+b");
    if (!layerOut_[k]) throw UserError(withReason(path_ + ": cannot write a temporary beside it", errno));
  }
}

// The other layers' marks after the first's, each after its separator, in order.
void StreamedDrawing::appendLayerFiles() {
  std::vector<char> buffer(size_t{1} << 20);
  for (size_t k = 1; k < layerOut_.size(); ++k) {
    std::FILE* in = layerOut_[k];
    if (std::fflush(in) != 0 || std::ferror(in) || std::fseek(in, 0, SEEK_SET) != 0)
      throw UserError(withReason(path_ + ": cannot write a temporary beside it", errno));
    write(out_, separators_[k]);
    for (size_t got; (got = std::fread(buffer.data(), 1, buffer.size(), in)) > 0;)
      if (std::fwrite(buffer.data(), 1, got, out_) != got) throw UserError(withReason(path_ + ": cannot write", errno));
    if (std::ferror(in)) throw UserError(withReason(path_ + ": cannot read its temporary back", errno));
    std::fclose(in);
    layerOut_[k] = nullptr;
    layerFiles_[k].reset();  // removed once appended
  }
}

// The page and the layers' inks, from the first band's scene, without its marks.
void StreamedDrawing::startPageScene(const Scene& band) {
  pageScene_ = std::make_unique<Scene>();
  pageScene_->page = band.page;
  pageScene_->invert = band.invert;
  for (const MarkLayer& layer : band.layers) pageScene_->layers.push_back(withoutMarks(layer));
}

std::vector<MarkLayer> StreamedDrawing::inksWithoutMarks() const {
  std::vector<MarkLayer> layers;
  for (const MarkLayer& layer : pageScene_->layers) layers.push_back(withoutMarks(layer));
  return layers;
}

void StreamedDrawing::addPngBand(const std::vector<Layer>& band, std::pair<int, int> rows) {
  const Scene scene = sceneOf(band);
  const double dpi = options_.dpi;
  if (!started_) {
    startPageScene(scene);
    raster_ = pngRaster(*pageScene_, dpi, expectedMarks_, path_);
    if (!raster_.inStrips) throw UserError(path_ + ": a streamed PNG draws dots only");
    pngRows_ = openPng_(path_, raster_.width, raster_.height, raster_.channels);
    started_ = true;
  }
  for (size_t i = 0; i < scene.layers.size(); ++i)
    for (const Mark& m : scene.layers[i].marks) {
      const auto [first, last] = stripsReached(raster_, *pageScene_, dpi, m);
      if (first <= last && first < nextStrip_)
        throw UserError(path_ + ": a dot at row " + std::to_string(m.center.y) +
                        " reaches rows already written: give a larger --band-rows");
      for (int j = first; j <= last; ++j) {
        std::vector<MarkLayer>& layers = pending_[j];
        if (layers.empty()) layers = inksWithoutMarks();
        layers[i].marks.push_back(m);
      }
      reachUp_ = std::max(reachUp_, rows.first - (m.center.y - m.radius));
    }
  for (const Layer& layer : band) marks_ += layer.points.size();
  // The strips no later dot reaches: later bands' points lie below this band, and no dot
  // so far has reached farther than reachUp_ above its band's first row (twice that,
  // and 64 rows, to spare; a dot that reaches farther is an error, above).
  const double below = rows.second - 64 - 2 * reachUp_;
  writePngStrips(stripsReachedByRows(raster_, *pageScene_, dpi, below, below).first);
}

// The band's dots join the page's (40 bytes each), drawn at the end: writePdf strokes
// every dot of one radius at once, in one order, and so does this. Cairo would hold
// them anyway: it records a PDF page whole until the page is finished.
void StreamedDrawing::addPdfBand(const std::vector<Layer>& band) {
  Scene scene = sceneOf(band);
  if (!started_) {
    try {
      pdfPage_ = std::make_unique<PdfPage>(scene, file_.temporaryPath().string());
    } catch (const UserError& e) {
      throw UserError(file_.userMessage(e.what()));
    }
    startPageScene(scene);
    started_ = true;
  }
  for (size_t i = 0; i < scene.layers.size(); ++i) {
    std::vector<Mark>& marks = pageScene_->layers[i].marks;
    marks.insert(marks.end(), scene.layers[i].marks.begin(), scene.layers[i].marks.end());
  }
  for (const Layer& layer : band) marks_ += layer.points.size();
}

void StreamedDrawing::writePngStrips(int end) {
  std::vector<unsigned char> rows;
  for (; nextStrip_ < end; ++nextStrip_) {
    std::vector<MarkLayer> layers;
    if (const auto it = pending_.find(nextStrip_); it != pending_.end()) {
      layers = std::move(it->second);
      pending_.erase(it);
    } else {
      layers = inksWithoutMarks();
    }
    const int count = std::min(raster_.stripRows, raster_.height - nextStrip_ * raster_.stripRows);
    rows.resize(static_cast<size_t>(count) * raster_.width * raster_.channels);
    drawPngStrip(raster_, *pageScene_, options_.dpi, nextStrip_, layers, rows.data(), path_);
    pngRows_->write(rows.data(), count);
  }
}

void StreamedDrawing::finish() {
  if (!started_) addBand(std::vector<Layer>(inks_.size()), {0, 0});
  if (png_) {
    writePngStrips(raster_.strips());
    return pngRows_->finish();
  }
  if (pdf_) {
    try {
      pdfPage_->draw(*pageScene_);
      pageScene_.reset();  // the marks, once Cairo holds them
      pdfPage_->finish();
    } catch (const UserError& e) {
      throw UserError(file_.userMessage(e.what()));
    }
    return file_.commit();
  }
  appendLayerFiles();
  if (svg_) write(out_, "</g>\n</svg>\n");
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
