#include "pipeline/tone_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "model_cv/importance_mat.hpp"
#include "render/drawing.hpp"

namespace stipple {

namespace {

cv::Mat eyeFiltered(const cv::Mat& image, double sigma) {
  cv::Mat out;
  cv::GaussianBlur(image, out, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
  return out;
}

// Area grows as radius² for every shape but a stroke of fixed width, whose area is linear in its length.
void scaleArea(MarkLayer& layer, Mark& mark, double factor) {
  mark.radius *= layer.shape == MarkShape::Stroke ? factor : std::sqrt(factor);
}

}  // namespace

void calibrateTone(MarkLayer& marks, const Layer& layer, int width, int height, int rounds) {
  if (!layer.map || marks.marks.empty() || rounds <= 0) return;
  // A few mark spacings: the scale at which the eye sees tone rather than marks.
  const double spacing = std::sqrt(static_cast<double>(width) * height / static_cast<double>(marks.marks.size()));
  const double sigma = std::clamp(2 * spacing, 1.0, 50.0);
  const cv::Mat wanted = eyeFiltered(cv::min(matOf(*layer.map), 1.0), sigma);  // inkDarkness
  for (int round = 0; round < rounds; ++round) {
    const cv::Mat seen = eyeFiltered(coverageOf(marks, width, height), sigma);
    for (Mark& m : marks.marks) {
      const int x = std::clamp(static_cast<int>(m.center.x), 0, width - 1);
      const int y = std::clamp(static_cast<int>(m.center.y), 0, height - 1);
      const double ratio = wanted.at<float>(y, x) / std::max(seen.at<float>(y, x), 1e-3f);
      scaleArea(marks, m, std::clamp(ratio, 0.5, 2.0));  // bounded: one round never more than doubles a mark
    }
  }
}

}  // namespace stipple
