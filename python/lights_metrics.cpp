// stipple.lights (the paper's environment-map case study) and stipple.metrics (ρ, the radial spectrum).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "arrays.hpp"
#include "bindings.hpp"
#include "core/metrics.hpp"
#include "io/image_input.hpp"
#include "lights/environment_lights.hpp"
#include "util/error.hpp"

namespace stipple::python {

namespace {

// An environment map from a file (as `stipple lights` reads it) or an array.
cv::Mat radianceFrom(const py::object& envmap) {
  if (!py::isinstance<py::str>(envmap)) return radianceOf(py::array::ensure(envmap), "envmap");
  const LinearImage image = readLinearImage(envmap.cast<std::string>());
  if (image.pixels.channels() == 3) return image.pixels;
  cv::Mat rgb;
  cv::merge(std::vector<cv::Mat>{image.pixels, image.pixels, image.pixels}, rgb);
  return rgb;
}

template <size_t Columns, class Value>
py::array_t<double> rows(const std::vector<EnvironmentLight>& lights, Value value) {
  py::array_t<double> out({static_cast<py::ssize_t>(lights.size()), static_cast<py::ssize_t>(Columns)});
  auto r = out.mutable_unchecked<2>();
  for (size_t i = 0; i < lights.size(); ++i) {
    const std::array<double, Columns> v = value(lights[i]);
    for (size_t c = 0; c < Columns; ++c) r(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(c)) = v[c];
  }
  return out;
}

py::dict lights(const py::object& envmap, long long n, const py::object& table, std::optional<int> threads) {
  checkRange("n (--lights)", static_cast<double>(n), 1, 1e6);
  CorrectionTable loaded;
  LightsOptions options;
  options.count = static_cast<size_t>(n);
  options.correction = tableOf(table, loaded);
  options.threads = threads ? threadsOf(threads) : 1;  // `stipple lights` runs on one thread unless -j
  const cv::Mat radiance = radianceFrom(envmap);
  LightsResult r;
  {
    py::gil_scoped_release unlocked;
    r = environmentLights(radiance, options);
  }
  py::dict out;
  out["direction"] = rows<3>(r.lights, [](const auto& l) { return std::array{l.direction.x, l.direction.y, l.direction.z}; });
  out["pixel"] = rows<2>(r.lights, [](const auto& l) { return std::array{l.pixel.x, l.pixel.y}; });
  out["rgb"] = rows<3>(r.lights, [](const auto& l) { return std::array{l.rgb[0], l.rgb[1], l.rgb[2]}; });
  py::array_t<double> solidAngle(static_cast<py::ssize_t>(r.lights.size()));
  for (size_t i = 0; i < r.lights.size(); ++i) solidAngle.mutable_at(static_cast<py::ssize_t>(i)) = r.lights[i].solidAngle;
  out["solid_angle"] = solidAngle;
  out["total_rgb"] = py::make_tuple(r.totalRgb[0], r.totalRgb[1], r.totalRgb[2]);
  return out;
}

// (x0, y0, x1, y1), or the importance map's extent, or the points' bounding box.
Rect domainOf(const std::optional<std::vector<double>>& domain, const std::optional<ImportanceMap>& map,
              const std::vector<Vec2>& points) {
  if (domain) {
    const std::vector<double>& d = *domain;
    if (d.size() != 4 || !std::all_of(d.begin(), d.end(), [](double v) { return std::isfinite(v); }) ||
        !(d[2] > d[0] && d[3] > d[1]))
      throw UserError("domain: want (x0, y0, x1, y1), finite, with x1 > x0 and y1 > y0");
    return {d[0], d[1], d[2], d[3]};
  }
  if (map) return {0, 0, static_cast<double>(map->width()), static_cast<double>(map->height())};
  Rect box{HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const Vec2& p : points) box = {std::min(box.x0, p.x), std::min(box.y0, p.y), std::max(box.x1, p.x), std::max(box.y1, p.y)};
  return box;
}

py::dict rho(const py::array& points, const std::optional<py::array>& importance,
             const std::optional<std::vector<double>>& domain, double border) {
  const std::vector<Vec2> p = pointsOf(points, "points");
  if (p.size() < 2) throw UserError("points: rho needs at least 2 points, not " + std::to_string(p.size()));
  checkRange("border", border, 0, 1e6);
  std::optional<ImportanceMap> map;
  if (importance) map = importanceMapOf(*importance, "importance");
  const Rect d = domainOf(domain, map, p);
  NearestNeighbourStats s;
  {
    py::gil_scoped_release unlocked;
    s = map ? nearestNeighbourRho(p, d, densityFromImportance(p, map->view()), border) : nearestNeighbourRho(p, d, border);
  }
  py::dict out;
  out["rho_min"] = s.rhoMin;
  out["rho_avg"] = s.rhoAvg;
  out["measured"] = s.measured;
  return out;
}

py::dict spectrum(const py::array& points, const std::optional<std::vector<double>>& window,
                  std::optional<int> maxFrequency) {
  const std::vector<Vec2> p = pointsOf(points, "points");
  Rect w = domainOf(window, std::nullopt, p);
  const double side = std::min(w.width(), w.height());
  if (!(side > 0)) throw UserError("points: the window of the spectrum is empty");
  w.x1 = w.x0 + side, w.y1 = w.y0 + side;  // a square, as cropToUnitSquare wants
  const std::vector<Vec2> unit = cropToUnitSquare(p, w);
  if (unit.empty()) throw UserError("points: no point inside the window of the spectrum");
  // As lut learning measures it: up to 1.5 times the set's own frequency √N / 2.
  const int kMax = maxFrequency.value_or(static_cast<int>(std::ceil(3 * std::sqrt(static_cast<double>(unit.size())) / 2)));
  checkRange("max_frequency", kMax, 1, 4096);
  RadialSpectrum s;
  {
    py::gil_scoped_release unlocked;
    s = radialSpectrum({unit}, kMax);
  }
  py::dict out;
  out["frequency"] = py::array_t<double>(static_cast<py::ssize_t>(s.frequency.size()), s.frequency.data());
  out["power"] = py::array_t<double>(static_cast<py::ssize_t>(s.power.size()), s.power.data());
  out["anisotropy_db"] = py::array_t<double>(static_cast<py::ssize_t>(s.anisotropyDb.size()), s.anisotropyDb.data());
  out["count"] = unit.size();
  return out;
}

}  // namespace

void addLights(py::module_& m) {
  m.def("lights", &lights, py::arg("envmap"), py::kw_only(), py::arg("n") = 300, py::arg("table") = "builtin",
        py::arg("threads") = py::none(),
        "Point lights of a lat-long environment map (a path, or an (H, W, 3) linear RGB array), as `stipple lights`.\n"
        "Returns a dict of arrays: direction (n, 3), pixel (n, 2), rgb (n, 3), solid_angle (n,), and total_rgb.");
}

void addMetrics(py::module_& m) {
  py::module_ metrics = m.def_submodule("metrics", "Blue-noise measures of point sets (docs/quality-metrics.md).");
  metrics.def("rho", &rho, py::arg("points"), py::kw_only(), py::arg("importance") = py::none(),
              py::arg("domain") = py::none(), py::arg("border") = 3.0,
              "Normalised nearest-neighbour distances rho_min, rho_avg: against the constant density over domain,\n"
              "or the local density N I(p) / sum(I) when importance is given.");
  metrics.def("spectrum", &spectrum, py::arg("points"), py::kw_only(), py::arg("window") = py::none(),
              py::arg("max_frequency") = py::none(),
              "Radial power spectrum of the points inside a square window (x0, y0, x1, y1), in the unit square:\n"
              "frequency in units of sqrt(N)/2, power, anisotropy_db.");
}

}  // namespace stipple::python
