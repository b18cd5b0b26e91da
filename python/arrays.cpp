#include "arrays.hpp"

#include <atomic>
#include <cmath>

#include "model_cv/importance_mat.hpp"
#include "util/error.hpp"

namespace stipple::python {

namespace {

std::atomic<const void*> lastData{nullptr};
std::atomic<double> coreSeconds{0};

bool isFloat32(const py::array& a) { return a.dtype().is(py::dtype::of<float>()); }
bool isFloat64(const py::array& a) { return a.dtype().is(py::dtype::of<double>()); }

std::string dtypeName(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

std::string shapeText(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) text += (i ? ", " : "") + std::to_string(a.shape(i));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

void checkFloatArray(const py::array& a, const std::string& what) {
  if (!isFloat32(a) && !isFloat64(a))
    throw py::type_error(what + ": dtype " + dtypeName(a) + ", want float32 or float64");
}

// The first value that the sampler cannot take, named by its row and column.
void checkValues(const cv::Mat& values, const std::string& what) {
  for (int y = 0; y < values.rows; ++y) {
    const float* row = values.ptr<float>(y);
    for (int x = 0; x < values.cols; ++x)
      if (!std::isfinite(row[x]) || row[x] < 0)
        throw UserError(what + ": value " + shortNumber(row[x]) + " at row " + std::to_string(y) + ", column " +
                        std::to_string(x) + ": importance must be finite and >= 0");
  }
}

}  // namespace

ImportanceMap importanceMapOf(const py::array& array, const std::string& what) {
  checkFloatArray(array, what);
  if (array.ndim() != 2)
    throw py::value_error(what + ": shape " + shapeText(array) + ", want a 2-D array (rows, columns)");
  if (array.shape(0) == 0 || array.shape(1) == 0) throw py::value_error(what + ": empty array " + shapeText(array));
  if (array.shape(0) > INT32_MAX || array.shape(1) > INT32_MAX)
    throw py::value_error(what + ": shape " + shapeText(array) + " is too large");
  const int rows = static_cast<int>(array.shape(0)), cols = static_cast<int>(array.shape(1));
  ImportanceMap map;
  const py::ssize_t rowBytes = array.strides(0);  // ImportanceView takes any whole-float row stride past a row
  const bool wrappable = isFloat32(array) && array.strides(1) == sizeof(float) &&
                         rowBytes >= static_cast<py::ssize_t>(cols * sizeof(float)) && rowBytes % sizeof(float) == 0;
  if (wrappable) {
    map.values = FloatImage(static_cast<float*>(const_cast<void*>(array.data())), cols, rows,
                            static_cast<std::ptrdiff_t>(rowBytes / sizeof(float)), nullptr);  // borrowed
  } else {
    const auto converted = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
    map.values = FloatImage(cols, rows);
    cv::Mat(rows, cols, CV_32FC1, const_cast<float*>(converted.data())).copyTo(matOf(map));
  }
  checkValues(matOf(map), what);
  map.domain = SamplingDomain::forImage(cols, rows);
  return map;
}

cv::Mat radianceOf(const py::array& array, const std::string& what) {
  checkFloatArray(array, what);
  const bool rgb = array.ndim() == 3 && array.shape(2) == 3;
  if (!rgb && array.ndim() != 2)
    throw py::value_error(what + ": shape " + shapeText(array) + ", want (rows, columns, 3) RGB or (rows, columns)");
  if (array.shape(0) == 0 || array.shape(1) == 0) throw py::value_error(what + ": empty array " + shapeText(array));
  const auto c = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
  const int rows = static_cast<int>(c.shape(0)), cols = static_cast<int>(c.shape(1));
  const cv::Mat wrapped(rows, cols, rgb ? CV_32FC3 : CV_32FC1, const_cast<float*>(c.data()));
  checkValues(wrapped.reshape(1, rows), what);
  cv::Mat radiance;
  if (rgb) {
    wrapped.copyTo(radiance);
  } else {
    cv::merge(std::vector<cv::Mat>{wrapped, wrapped, wrapped}, radiance);
  }
  return radiance;
}

py::array_t<float> arrayOf(const FloatImage& values) {
  auto* owner = new FloatImage(values);  // shares the pixels, keeps them alive
  py::capsule release(owner, [](void* p) { delete static_cast<FloatImage*>(p); });
  return py::array_t<float>({values.height(), values.width()},
                            {static_cast<py::ssize_t>(values.stride() * sizeof(float)), static_cast<py::ssize_t>(sizeof(float))},
                            owner->data(), release);
}

std::vector<Vec2> pointsOf(const py::array& points, const std::string& what) {
  using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
  std::vector<Vec2> out;
  if (points.dtype().kind() == 'V') {  // structured: the fields x and y
    const py::object fields = points.dtype().attr("fields");
    if (fields.is_none() || !fields.contains("x") || !fields.contains("y"))
      throw py::value_error(what + ": a structured array needs fields x and y");
    const Doubles x = Doubles::ensure(points[py::str("x")]), y = Doubles::ensure(points[py::str("y")]);
    if (x.ndim() != 1) throw py::value_error(what + ": shape " + shapeText(points) + ", want (N,)");
    for (py::ssize_t i = 0; i < x.shape(0); ++i) out.push_back({x.at(i), y.at(i)});
  } else {
    if (points.ndim() != 2 || points.shape(1) != 2)
      throw py::value_error(what + ": shape " + shapeText(points) + ", want (N, 2) of x, y");
    const Doubles xy = Doubles::ensure(points);
    if (!xy) throw py::type_error(what + ": dtype " + dtypeName(points) + ", want numbers");
    for (py::ssize_t i = 0; i < xy.shape(0); ++i) out.push_back({xy.at(i, 0), xy.at(i, 1)});
  }
  for (size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y))
      throw UserError(what + ": point " + std::to_string(i) + " is not finite");
  return out;
}

std::vector<float> importanceFieldOf(const py::array& points) {
  if (points.dtype().kind() != 'V') return {};
  const py::object fields = points.dtype().attr("fields");
  if (fields.is_none() || !fields.contains("importance")) return {};
  const auto values = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(points[py::str("importance")]);
  return {values.data(), values.data() + values.size()};
}

const void* lastSampledData() { return lastData.load(); }
void noteSampledData(const void* data) { lastData.store(data); }
double lastCoreSeconds() { return coreSeconds.load(); }
void noteCoreSeconds(double seconds) { coreSeconds.store(seconds); }

}  // namespace stipple::python
