// stipple.draw: points drawn to SVG, PDF, PNG or CSV by the command line's styles and back ends.
#include <pybind11/stl.h>

#include <cmath>

#include "arrays.hpp"
#include "bindings.hpp"
#include "pipeline/drawing_output.hpp"
#include "util/error.hpp"
#include "util/units.hpp"

namespace stipple::python {

namespace {

struct DrawArguments {
  std::string style;
  std::vector<std::string> styleOptions;
  std::optional<std::string> width, height, page, margin;
  double dpi = 96;
  bool plotter = false;
  bool invert = false;
  bool relaxed = true;
};

// --width, --height, --page, --margin, --dpi as jobFrom reads them.
OutputOptions outputOptions(const DrawArguments& a) {
  checkRange("dpi (--dpi)", a.dpi, 1, 100000);
  OutputOptions o;
  o.style = a.style;
  o.styleOptions = a.styleOptions;
  o.dpi = a.dpi;
  o.plotter = a.plotter;
  if (a.width) o.widthMm = parseLengthMm(*a.width, a.dpi);
  if (a.height) o.heightMm = parseLengthMm(*a.height, a.dpi);
  if (a.page) o.page = parsePageSize(*a.page, a.dpi);
  if (a.margin) o.marginMm = parseNonNegativeLengthMm(*a.margin, a.dpi);
  return o;
}

// Each point's importance: the structured array's own field (as sampled), else the map's pixel under it.
std::vector<float> pointImportance(const py::array& points, const std::vector<Vec2>& positions,
                                   const ImportanceMap& map) {
  std::vector<float> values = importanceFieldOf(points);
  if (!values.empty()) return values;
  for (const Vec2& p : positions) {
    const int x = std::clamp(static_cast<int>(std::floor(p.x)), 0, map.width() - 1);
    const int y = std::clamp(static_cast<int>(std::floor(p.y)), 0, map.height() - 1);
    values.push_back(map.values.at(x, y));
  }
  return values;
}

size_t draw(const py::array& points, const py::array& importance, const std::string& path, const DrawArguments& a) {
  const OutputOptions options = outputOptions(a);
  checkOutput(path, options);
  const PreparedStyle style(options);  // checked before the arrays are read, resolved once
  const ImportanceMap map = importanceMapOf(importance, "importance");
  const std::vector<Vec2> positions = pointsOf(points, "points");
  const std::vector<float> values = pointImportance(points, positions, map);
  Drawing drawing;
  drawing.width = map.width();
  drawing.height = map.height();
  drawing.invert = a.invert;
  Layer& layer = drawing.layers.emplace_back();
  layer.map = &map;
  layer.relaxed = a.relaxed;
  for (size_t i = 0; i < positions.size(); ++i) layer.points.push_back({positions[i], values[i]});
  py::gil_scoped_release unlocked;
  return writeDrawing(drawing, path, options, style).marks;
}

}  // namespace

void addDrawing(py::module_& m) {
  m.def(
      "draw",
      [](const py::array& points, const py::array& importance, const std::string& style,
         const std::vector<std::string>& styleOptions, const std::string& path, std::optional<std::string> width,
         std::optional<std::string> height, std::optional<std::string> page, std::optional<std::string> margin,
         double dpi, bool plotter, bool invert, bool relaxed) {
        return draw(points, importance, path,
                    {style, styleOptions, width, height, page, margin, dpi, plotter, invert, relaxed});
      },
      py::arg("points"), py::arg("importance"), py::kw_only(), py::arg("style") = "dots",
      py::arg("style_options") = std::vector<std::string>{}, py::arg("path") = "out.svg",
      py::arg("width") = py::none(), py::arg("height") = py::none(), py::arg("page") = py::none(),
      py::arg("margin") = py::none(), py::arg("dpi") = 96.0, py::arg("plotter") = false, py::arg("invert") = false,
      py::arg("relaxed") = true,
      "Draws points on the map they were sampled from, as the command line does, to path (.svg .pdf .png .csv).\n"
      "Returns the number of marks drawn.");
}

}  // namespace stipple::python
