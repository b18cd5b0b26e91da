#pragma once
// Helpers for the filter and importance tests: run a filter spec on a small
// synthetic map, and write test images with OpenImageIO itself.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "filters/filter.hpp"

namespace stipple::testing {

inline FilterImage filtered(const std::string& spec, cv::Mat pixels) {
  FilterImage image;
  image.domain = SamplingDomain::forImage(pixels.cols, pixels.rows);
  image.pixels = std::move(pixels);
  parseFilterSpec(spec).run(image);
  return image;
}

inline cv::Mat constant(int width, int height, float value) { return cv::Mat(height, width, CV_32FC1, cv::Scalar(value)); }

inline cv::Mat randomMap(int width, int height, uint64_t seed = 1) {
  cv::Mat m(height, width, CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0.0, 1.0);
  return m;
}

// Left half `left`, right half `right`: a vertical step edge.
inline cv::Mat stepEdge(int width, int height, float left, float right) {
  cv::Mat m = constant(width, height, left);
  m.colRange(width / 2, width).setTo(right);
  return m;
}

inline float at(const FilterImage& image, int x, int y) { return image.pixels.at<float>(y, x); }

// A fresh folder per test, removed at the end.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("stipple-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// Writes samples (interleaved, `channels` per pixel, given as floats) with OpenImageIO in `format`.
inline void writeImage(const std::string& path, int width, int height, int channels, OIIO::TypeDesc format,
                       const std::vector<float>& samples,
                       const std::vector<std::pair<std::string, int>>& intAttributes = {}) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(width, height, channels, format);
  for (const auto& [name, value] : intAttributes) spec.attribute(name, value);
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, samples.data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

}  // namespace stipple::testing
