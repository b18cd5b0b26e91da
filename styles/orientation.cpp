#include "styles/orientation.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "model_cv/importance_mat.hpp"

namespace stipple {

std::vector<ParamSpec> orientationParams(const std::string& orientDefault, double angleDefault) {
  return {
      choiceParam("orient", "edge: marks along contours; gradient: across them; fixed: all at 'angle'",
                  {"edge", "gradient", "fixed"}, orientDefault),
      numberParam("angle", "degrees: the direction for orient=fixed and where the image is flat", angleDefault, -360,
                  360),
      numberParam("sigma", "smoothing of the structure tensor, map pixels (larger: calmer directions)", 3, 0.5, 100),
  };
}

int orientationRows(const StyleOptions& options) {
  if (options.text("orient") == "fixed") return 0;
  // OpenCV's float Gaussian: ksize = round(8 sigma + 1) | 1, so its reach is at most
  // 4 sigma + 1 rows; the 3 x 3 Sobel under it reaches one row more.
  return static_cast<int>(std::ceil(4 * options.number("sigma"))) + 2;
}

BandNeeds orientationNeeds(const StyleOptions& options) {
  BandNeeds needs;
  needs.mapRows = orientationRows(options);
  return needs;
}

namespace {

struct StructureTensor {
  cv::Mat xx, xy, yy;  // smoothed products of the gradient, CV_32FC1
};

StructureTensor structureTensor(const cv::Mat& values, double sigma) {
  cv::Mat gx, gy;
  cv::Sobel(values, gx, CV_32F, 1, 0, 3);
  cv::Sobel(values, gy, CV_32F, 0, 1, 3);
  StructureTensor t;
  const auto smooth = [sigma](const cv::Mat& m) {
    cv::Mat out;
    cv::GaussianBlur(m, out, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
    return out;
  };
  t.xx = smooth(gx.mul(gx));
  t.xy = smooth(gx.mul(gy));
  t.yy = smooth(gy.mul(gy));
  return t;
}

// Below this coherence ((λ1 − λ2) / (λ1 + λ2)) the region has no clear direction.
constexpr double kMinCoherence = 0.1;

}  // namespace

std::vector<double> markAngles(const StyleInput& input, const StyleOptions& options) {
  const double fallback = options.number("angle") * kPi / 180;
  const std::string& orient = options.text("orient");
  std::vector<double> angles(input.layer.points.size(), fallback);
  const ImportanceMap* map = input.layer.map;
  if (orient == "fixed" || !map || map->values.empty()) return angles;
  const StructureTensor t = structureTensor(matOf(*map), options.number("sigma"));
  const double quarterTurn = orient == "edge" ? kPi / 2 : 0;
  for (size_t i = 0; i < angles.size(); ++i) {
    const Vec2 p = input.layer.points[i].position;
    const int x = std::clamp(static_cast<int>(p.x), 0, map->width() - 1);
    const int top = input.layer.mapTop;  // a band's map: its rows' place in the image
    const int y = std::clamp(static_cast<int>(p.y), top, top + map->height() - 1) - top;
    const double xx = t.xx.at<float>(y, x), xy = t.xy.at<float>(y, x), yy = t.yy.at<float>(y, x);
    const double spread = std::hypot(xx - yy, 2 * xy), trace = xx + yy;
    if (trace <= 1e-12 || spread < kMinCoherence * trace) continue;
    angles[i] = 0.5 * std::atan2(2 * xy, xx - yy) + quarterTurn;
  }
  return angles;
}

}  // namespace stipple
