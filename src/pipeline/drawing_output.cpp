#include "pipeline/drawing_output.hpp"

#include <opencv2/core.hpp>

#include "io/image_output.hpp"

namespace stipple {

namespace {

RasterWriter pngWriter(const OutputOptions& options) {
  return [&options](const std::string& file, const RasterPixels& raster) {
    writeSrgbPng(file, raster.width, raster.height, raster.channels, raster.pixels, options.pngLevel);
  };
}

}  // namespace

DrawingReport writeStyled(StyledDrawing drawing, const std::string& path, const OutputOptions& options) {
  return writeStyledDrawing(std::move(drawing), path, options, pngWriter(options));
}

DrawingReport writeStyled(Drawing&& drawing, const PreparedStyle& style, const std::string& path,
                          const OutputOptions& options) {
  if (!style.drawsInPieces(drawing)) {
    StyledDrawing styled = style.apply(drawing);
    drawing.layers.clear();  // the points are not needed while the marks are written
    return writeStyled(std::move(styled), path, options);
  }
  MarkPieces pieces(style, std::move(drawing));
  return writeStyledDrawing(pieces.layersWithoutMarks(), pieces.next(), path, options, pngWriter(options));
}

DrawingReport writeDrawing(const Drawing& drawing, const std::string& path, const OutputOptions& options,
                           const PreparedStyle& style) {
  checkOutput(path, options);  // before the styling, as the back end would refuse it
  return writeStyled(style.apply(drawing), path, options);
}

DrawingReport writeDrawing(const Drawing& drawing, const std::string& path, const OutputOptions& options) {
  checkOutput(path, options);
  return writeDrawing(drawing, path, options, PreparedStyle(options));
}

std::vector<MarkLayer> drawingMarks(const Drawing& drawing, const OutputOptions& options) {
  return PreparedStyle(options).apply(drawing).layers;
}

cv::Mat drawingLight(const Drawing& drawing, const OutputOptions& options) {
  return styledLight(PreparedStyle(options).apply(drawing));
}

cv::Mat drawingDarkness(const Drawing& drawing, const PreparedStyle& style) {
  cv::Mat luminance;
  cv::transform(styledLight(style.apply(drawing)), luminance, cv::Matx13f(0.2126f, 0.7152f, 0.0722f));  // Rec. 709
  return 1.0f - luminance;
}

cv::Mat drawingDarkness(const Drawing& drawing, const OutputOptions& options) {
  return drawingDarkness(drawing, PreparedStyle(options));
}

}  // namespace stipple
