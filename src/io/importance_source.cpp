#include "io/importance_source.hpp"

#include <algorithm>

#include "io/image_input.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

// Rec. 709 / sRGB luminance weights for linear light.
cv::Mat linearLuminance(const LinearImage& image) {
  const int n = image.channels;
  cv::Mat y(image.pixels.rows, image.pixels.cols, CV_32FC1);
  for (int r = 0; r < y.rows; ++r) {
    const float* src = image.pixels.ptr<float>(r);
    float* dst = y.ptr<float>(r);
    for (int c = 0; c < y.cols; ++c, src += n)
      dst[c] = n >= 3 ? 0.2126f * src[0] + 0.7152f * src[1] + 0.0722f * src[2] : src[0];
  }
  return y;
}

}  // namespace

std::vector<ImportanceMap> loadImportance(const std::string& path, const ImportanceOptions& /*options*/,
                                          ImportanceReport* report) {
  const LinearImage image = readLinearImage(path);
  ImportanceMap map;
  cv::Mat luminance = linearLuminance(image);
  map.values = 1.0f - cv::min(cv::max(luminance, 0.0f), 1.0f);
  map.domain = SamplingDomain::forImage(map.values.cols, map.values.rows);
  if (report) {
    report->sourceWidth = image.pixels.cols;
    report->sourceHeight = image.pixels.rows;
    report->highDynamicRange = image.floatingPoint;
  }
  return {map};
}

}  // namespace stipple

#include <OpenImageIO/imageio.h>

#include "util/atomic_file.hpp"

namespace stipple {

void saveImportance(const ImportanceMap& map, const std::string& path) {
  AtomicFile file(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw UserError(path + ": cannot write an image of this type");
  const bool exr = path.size() >= 4 && path.substr(path.size() - 4) == ".exr";
  OIIO::ImageSpec spec(map.width(), map.height(), 1, exr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT16);
  cv::Mat pixels = map.values;
  if (!exr) {
    double peak = 0;
    cv::minMaxLoc(map.values, nullptr, &peak);
    pixels = map.values / std::max(peak, 1e-30);  // PNG keeps the shape, scaled to [0, 1]
  }
  if (!out->open(file.temporaryPath().string(), spec) ||
      !out->write_image(OIIO::TypeDesc::FLOAT, pixels.ptr<float>(0)) || !out->close())
    throw UserError(path + ": cannot write (" + out->geterror() + ")");
  file.commit();
}

}  // namespace stipple
