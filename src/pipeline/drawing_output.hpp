#pragma once
// The last stages composed: style (pipeline/style_stage.hpp), then render and write
// (render/drawing.hpp), the PNG's pixels written by io/image_output.hpp.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "model/drawing.hpp"
#include "pipeline/style_stage.hpp"
#include "render/drawing.hpp"

namespace stipple {

// The write stage: the styled drawing to `path` by its extension (render/drawing.hpp).
DrawingReport writeStyled(StyledDrawing drawing, const std::string& path, const OutputOptions& options);
// Style and write a drawing the caller no longer needs: in pieces when the style allows
// (MarkPieces), so that its points and all its marks are never held at once.
DrawingReport writeStyled(Drawing&& drawing, const PreparedStyle& style, const std::string& path,
                          const OutputOptions& options);

// Style and write in one call. options.style is a style name or a preset FILE.txt
// (styles/style.hpp); the first form resolves it for this drawing only.
DrawingReport writeDrawing(const Drawing& drawing, const std::string& path, const OutputOptions& options);
DrawingReport writeDrawing(const Drawing& drawing, const std::string& path, const OutputOptions& options,
                           const PreparedStyle& style);

// The marks writeDrawing draws, one MarkLayer per layer (map pixels): what
// the CSV lists, for callers that want them as numbers (the Python module).
std::vector<MarkLayer> drawingMarks(const Drawing& drawing, const OutputOptions& options);

// The drawing as seen, at the map's resolution (render/drawing.hpp, styledLight): for
// comparisons of methods and for tests.
cv::Mat drawingLight(const Drawing& drawing, const OutputOptions& options);

// 1 − the Rec. 709 luminance of drawingLight (CV_32FC1): for black ink, the
// coverage; for coloured inks, how dark the drawing looks, not how much ink.
cv::Mat drawingDarkness(const Drawing& drawing, const OutputOptions& options);
cv::Mat drawingDarkness(const Drawing& drawing, const PreparedStyle& style);

}  // namespace stipple
