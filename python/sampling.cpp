// stipple.sample and stipple.importance: the command line's pipeline up to
// the points, on an array or a file.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>

#include "arrays.hpp"
#include "bindings.hpp"
#include "cli/lut_command.hpp"
#include "core/max_pyramid.hpp"
#include "pipeline/stipple_job.hpp"
#include "util/error.hpp"

namespace stipple::python {

namespace {

// One row of stipple.sample's structured array.
struct PointRecord {
  double x, y;       // map pixels, as the CSV's x, y
  float importance;  // I at the point, as sampled (what sizes its dot)
  int32_t level;     // the point's local level k in the tiling (section 6: spacing about s_k)
  double radius;     // of the dot the default style draws there, as the CSV's radius
};

struct SampleArguments {
  std::optional<long long> n;  // signed, so that -5 gets the range message, not a cast error
  std::optional<double> magnitude;
  py::object table;
  std::optional<int> relax;
  std::optional<int> threads;
  double relaxStep = kDefaultRelaxStep;
  std::optional<std::vector<double>> domain;
  bool radius = true;  // false: the dots are not styled (radius NaN), for speed at millions of points
};

StippleJob jobOf(const SampleArguments& a, CorrectionTable& loaded) {
  if (a.n && a.magnitude) throw UserError("n (--points) excludes magnitude (--magnitude)");
  if (a.n) checkRange("n (--points)", static_cast<double>(*a.n), 0, static_cast<double>(kMaxPoints));
  if (a.magnitude && !(*a.magnitude > 0 && *a.magnitude <= 1e300))
    throw UserError("magnitude (--magnitude): '" + shortNumber(*a.magnitude) +
                    "': want a number above 0 and at most 1e+300");
  StippleJob job;
  if (a.n) job.points = static_cast<size_t>(*a.n);
  job.magnitude = a.magnitude;
  job.correction = tableOf(a.table, loaded);
  if (a.relax) relaxExactly(job, *a.relax);  // as --relax K: exactly K
  checkRange("relax (--relax)", job.relaxIterations, 0, 1000);
  job.relaxStep = a.relaxStep;
  checkRange("relax_step (--relax-step)", job.relaxStep, 1, 1.9);
  job.samplerThreads = threadsOf(a.threads);
  return job;
}

// (reference_size, origin_x, origin_y): where the map sits in the tiling (SamplingDomain).
SamplingDomain domainOf(const std::vector<double>& d) {
  if (d.size() != 3 || !std::isfinite(d[0]) || !(d[0] > 0) || !std::isfinite(d[1]) || !std::isfinite(d[2]))
    throw UserError("domain: want (reference_size > 0, origin_x, origin_y), all finite");
  return {d[0], {d[1], d[2]}};
}

py::tuple domainTuple(const SamplingDomain& d) { return py::make_tuple(d.referenceSize, d.origin.x, d.origin.y); }

struct Sampled {
  std::vector<Sample> samples;
  std::vector<Mark> marks;
  StippleReport report;
};

// The dots `-o points.csv` lists for these samples: the default style, its tone rule and calibration.
std::vector<Mark> defaultDots(const ImportanceMap& map, const StippleJob& job, const std::vector<Sample>& samples) {
  Drawing drawing;
  drawing.width = map.width();
  drawing.height = map.height();
  Layer& layer = drawing.layers.emplace_back();
  layer.map = &map;
  layer.relaxed = job.correction != nullptr || job.relaxIterations > 0;
  for (const Sample& s : samples) layer.points.push_back({s.position, s.importance});
  return drawingMarks(drawing, OutputOptions{}).front().marks;
}

// The command line's runStippleJob for one luminance map, up to the marks of the default style.
Sampled sampleMap(const ImportanceMap& map, const StippleJob& job, bool radius) {
  const auto start = std::chrono::steady_clock::now();
  Sampled out;
  const MaxPyramid pyramid(map.view());
  noteSampledData(map.view().data);
  out.samples = placeSamples(pyramid, map, job.points.value_or(kDefaultPoints), job, out.report);
  if (radius) out.marks = defaultDots(map, job, out.samples);
  noteCoreSeconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return out;
}

py::array_t<PointRecord> recordsOf(const Sampled& s) {
  py::array_t<PointRecord> records(static_cast<py::ssize_t>(s.samples.size()));
  auto r = records.mutable_unchecked<1>();
  for (size_t i = 0; i < s.samples.size(); ++i) {
    const Sample& p = s.samples[i];
    const int level = localFrame(p, s.report.magnitude, 1).level;
    const double radius = s.marks.empty() ? std::nan("") : s.marks[i].radius;
    r(static_cast<py::ssize_t>(i)) = {p.position.x, p.position.y, p.importance, level, radius};
  }
  return records;
}

void warn(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1);
}

// releaseGil false only for the test that the result does not depend on it.
py::array_t<PointRecord> sample(const py::array& importance, const SampleArguments& arguments, bool releaseGil) {
  CorrectionTable loaded;
  const StippleJob job = jobOf(arguments, loaded);
  ImportanceMap map = importanceMapOf(importance, "importance");
  if (arguments.domain) map.domain = domainOf(*arguments.domain);
  Sampled sampled;
  if (releaseGil) {
    py::gil_scoped_release unlocked;  // other Python threads run while the core samples
    sampled = sampleMap(map, job, arguments.radius);
  } else {
    sampled = sampleMap(map, job, arguments.radius);
  }
  if (sampled.samples.empty() && job.points != size_t{0})
    sampled.report.warnings.push_back("importance is zero everywhere: no points");
  warn(sampled.report.warnings);
  return recordsOf(sampled);
}

ImportanceOptions importanceOptions(const std::vector<std::string>& filters, const std::string& color,
                                    const std::string& tone, const std::string& inputTransfer) {
  ImportanceOptions options;
  options.filters = filters;
  if (color != "luminance" && color != "rgb" && color != "cmyk")
    throw UserError("color (--color): '" + color + "' is not one of luminance, rgb, cmyk");
  options.colorMode = color == "rgb" ? ColorMode::Rgb : color == "cmyk" ? ColorMode::Cmyk : ColorMode::Luminance;
  if (tone != "linear" && tone != "perceptual")
    throw UserError("tone (--tone): '" + tone + "' is not one of linear, perceptual");
  options.tone = tone == "perceptual" ? Tone::Perceptual : Tone::Linear;
  options.transfer = parseInputTransfer(inputTransfer);
  return options;
}

// The map(s) the command line samples for `path`: one array, or {ink: array} for rgb and cmyk;
// with_domain adds each map's place in the tiling, to pass to sample(domain=...).
py::object importance(const std::string& path, const std::vector<std::string>& filters, const std::string& color,
                      const std::string& tone, const std::string& inputTransfer, bool withDomain) {
  const ImportanceOptions options = importanceOptions(filters, color, tone, inputTransfer);
  ImportanceReport report;
  std::vector<ImportanceMap> maps;
  {
    py::gil_scoped_release unlocked;
    maps = loadImportance(path, options, &report);
  }
  warn(report.warnings);
  const auto entry = [&](const ImportanceMap& m) -> py::object {
    if (withDomain) return py::make_tuple(arrayOf(m.values), domainTuple(m.domain));
    return arrayOf(m.values);
  };
  if (options.colorMode == ColorMode::Luminance) return entry(maps.front());
  py::dict inks;
  for (const ImportanceMap& m : maps) inks[py::str(m.name)] = entry(m);
  return inks;
}

}  // namespace

void addSampling(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(PointRecord, x, y, importance, level, radius);
  const auto bind = [&](const char* name, bool releaseGil, const char* doc) {
    m.def(
        name,
        [releaseGil](const py::array& importance, std::optional<long long> n, std::optional<double> magnitude,
                     py::object table, std::optional<int> relax, std::optional<int> threads, double relaxStep,
                     std::optional<std::vector<double>> domain, bool radius) {
          return sample(importance,
                        {n, magnitude, std::move(table), relax, threads, relaxStep, std::move(domain), radius},
                        releaseGil);
        },
        py::arg("importance"), py::kw_only(), py::arg("n") = py::none(), py::arg("magnitude") = py::none(),
        py::arg("table") = "builtin", py::arg("relax") = py::none(), py::arg("threads") = py::none(),
        py::arg("relax_step") = kDefaultRelaxStep, py::arg("domain") = py::none(), py::arg("radius") = true, doc);
  };
  bind("sample", true,
       "Points of a 2-D float32/float64 importance map, as `stipple MAP -o points.csv` places them.\n"
       "Returns a structured array with fields x, y (map pixels), importance, level, radius (docs/python.md).");
  bind("_sample_holding_gil", false, "sample() without releasing the GIL, for the tests.");
  m.def("importance", &importance, py::arg("path"), py::arg("filters") = std::vector<std::string>{}, py::kw_only(),
        py::arg("color") = "luminance", py::arg("tone") = "linear", py::arg("input_transfer") = "auto",
        py::arg("with_domain") = false,
        "The importance map the command line samples for an image file, after the filter chain (float32).");
}

}  // namespace stipple::python
