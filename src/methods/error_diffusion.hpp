#pragma once
// Error diffusion as data: a kernel is a small matrix of weights that says
// where the quantisation error of the current pixel goes (didder's model).
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace stipple {

struct DiffusionKernel {
  std::string name;
  std::string summary;             // one line, with the reference
  int originColumn = 0;            // column of the current pixel in row 0
  int columns = 0, rows = 0;
  std::vector<double> weights;     // rows x columns, row-major; row 0 only right of the origin

  double at(int row, int column) const { return weights[static_cast<size_t>(row * columns + column)]; }
  double total() const;            // 1 for all kernels but Atkinson's (3/4, by design)
};

// The published kernels, in one explicit list.
const std::vector<DiffusionKernel>& diffusionKernels();
// Throws UserError naming the known kernels when `name` is not one of them.
const DiffusionKernel& findDiffusionKernel(std::string_view name);

// A kernel from JSON: {"name": "...", "origin": 1, "weights": [[0,0,7],[3,5,1]], "divisor": 16}
// ("divisor" optional, default 1). Throws UserError (one line, naming `source`) on bad input.
DiffusionKernel parseDiffusionKernel(const std::string& json, const std::string& source);

struct DiffusionOptions {
  bool serpentine = false;  // alternate the scan direction every row, mirroring the kernel
  // Pixels another ink has already made dark (CV_32FC1, 1 = dark; the map's
  // size), or none: no dot goes there, and they count as darkness 1 for the
  // error (a colour ink diffused on the light a black layer leaves).
  const cv::Mat* alreadyDark = nullptr;
};

// Binary halftone (CV_32FC1, 1 = dot) of a darkness map (CV_32FC1 in [0, 1]).
// Error that would leave the image is shared among the kernel's in-image
// targets, so the mean darkness is kept to within one pixel's error.
cv::Mat diffuseError(const cv::Mat& darkness, const DiffusionKernel& kernel, const DiffusionOptions& options = {});

}  // namespace stipple
