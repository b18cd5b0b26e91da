// Tone reproduction of the default style (docs/quality-metrics.md): a
// constant grey patch of darkness g, sampled and drawn as dots to PNG, comes
// back with mean darkness close to g.
#include <gtest/gtest.h>

#include "tests/drawing_fixtures.hpp"

namespace stipple {
namespace {

double meanDarknessOfPng(const std::string& path) {
  const cv::Mat darkness = fixtures::readDarkness(path);
  EXPECT_FALSE(darkness.empty()) << path;
  return cv::mean(darkness)[0];
}

// Largest |rendered − g| over g = 0.1 … 0.9 on an 800 × 800 patch (docs/styles.md
// lists the measured values): 20000 dots are 1–3.5 px in radius, 5000 dots 2–7 px.
constexpr double kToneTolerance = 0.035;  // measured worst: 0.030

class ToneReproduction : public testing::TestWithParam<size_t> {};

TEST_P(ToneReproduction, DefaultDotsFollowTheInputGrey) {
  double worst = 0;
  for (int step = 1; step <= 9; ++step) {
    const float g = 0.1f * static_cast<float>(step);
    const ImportanceMap map = fixtures::constantMap(800, 800, g);
    const Drawing drawing = fixtures::drawingOf(map, GetParam());
    const std::string path = fixtures::temporaryPath("tone.png");
    writeDrawing(drawing, path, {});
    const double rendered = meanDarknessOfPng(path);
    worst = std::max(worst, std::abs(rendered - g));
    EXPECT_NEAR(rendered, g, kToneTolerance) << "grey " << g;
    std::printf("%zu dots, grey %.1f -> rendered %.4f\n", GetParam(), g, rendered);
  }
  RecordProperty("largest_tone_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(DotCounts, ToneReproduction, testing::Values(5000, 20000));

}  // namespace
}  // namespace stipple
