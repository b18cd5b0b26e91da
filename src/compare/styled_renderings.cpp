#include "compare/styled_renderings.hpp"

#include <filesystem>

#include "model_cv/importance_mat.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace stipple {

namespace fs = std::filesystem;

namespace {

constexpr double kInputDpi = 96;

// The input's pixels at 96 dpi, drawn `zoom` output pixels each.
OutputOptions drawingOptions(const StyledRenderings& styled, int width, int height) {
  OutputOptions o;
  o.style = styled.style;
  o.styleOptions = styled.styleOptions;
  o.widthMm = width / kInputDpi * 25.4;
  o.heightMm = height / kInputDpi * 25.4;
  o.dpi = kInputDpi * styled.zoom;
  return o;
}

}  // namespace

std::optional<PreparedStyle> checkStyledRenderings(const StyledRenderings& styled) {
  if (styled.style.empty()) return std::nullopt;
  if (styled.format != "png" && styled.format != "svg" && styled.format != "pdf")
    throw UserError("--style-format " + styled.format + ": want png, svg or pdf");
  return PreparedStyle(drawingOptions(styled, 1, 1));  // the style does not depend on the size
}

void writeStyledRenderings(const std::vector<MethodRow>& rows, const MethodInput& input,
                           const StyledRenderings& styled, const std::optional<PreparedStyle>& style,
                           const std::string& folder) {
  if (styled.style.empty() || !style) return;
  const fs::path dir = fs::path(folder) / fs::path(styled.style).stem();
  createOutputFolder(dir);
  ImportanceMap map;
  map.values = floatImageOf(input.darkness);
  map.domain = input.domain;
  const OutputOptions options = drawingOptions(styled, input.darkness.cols, input.darkness.rows);
  for (const MethodRow& row : rows)
    writeStyled(style->apply(methodDrawing(row.output, map)), (dir / (row.name + "." + styled.format)).string(), options);
}

}  // namespace stipple
