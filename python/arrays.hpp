#pragma once
// NumPy arrays in and out of the library's types, checked as the command line
// checks its inputs: one-line messages, nothing sampled from a bad array.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "model/importance_map.hpp"

namespace stipple::python {

namespace py = pybind11;

// A 2-D float32 or float64 array of finite values >= 0 as an importance map.
// float32 with unit column stride (any C-contiguous float32 array, or a view
// of rows of one) is wrapped without a copy: the map points into `array`,
// which must outlive it. Anything else is converted once to float32.
// TypeError for another dtype, ValueError for another shape, an empty array,
// or a value that is not finite or is negative. `what` names the argument.
ImportanceMap importanceMapOf(const py::array& array, const std::string& what);

// An environment map: (H, W, 3) linear RGB or (H, W) grey, as CV_32FC3 (a copy).
cv::Mat radianceOf(const py::array& array, const std::string& what);

// A map's values as a float32 array that owns them (no copy: the array keeps the pixels).
py::array_t<float> arrayOf(const FloatImage& values);

// Points from an (N, 2) array of x, y, or a structured array with fields x and y
// (what stipple.sample returns). ValueError for NaN or infinite coordinates.
std::vector<Vec2> pointsOf(const py::array& points, const std::string& what);

// The "importance" field of a structured array, or nothing.
std::vector<float> importanceFieldOf(const py::array& points);

// The data pointer of the last map handed to the sampler, for the test that no copy was made.
const void* lastSampledData();
void noteSampledData(const void* data);

// Seconds the library spent in the last stipple.sample, without the binding's own work (for the overhead figure).
double lastCoreSeconds();
void noteCoreSeconds(double seconds);

}  // namespace stipple::python
