// Colour as a viewer sees it (issue 10): flat patches drawn in --color rgb and
// cmyk, the PNG read in linear light and averaged (the blur of a flat patch),
// within CIEDE2000 5 of the patch. Each ink on its own part of the tiling and
// the separation inverts the product of independently placed inks.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "compare/colour_difference.hpp"
#include "io/image_input.hpp"
#include "pipeline/stipple_job.hpp"
#include "tests/drawing_fixtures.hpp"
#include "test_support.hpp"

namespace stipple {
namespace {

struct Patch {
  const char* name;
  int r, g, b;
};

const Patch kPatches[] = {{"red", 255, 0, 0},          {"green", 0, 255, 0},        {"blue", 0, 0, 255},
                          {"cyan", 0, 255, 255},       {"magenta", 255, 0, 255},    {"yellow", 255, 255, 0},
                          {"light skin", 255, 219, 172}, {"mid skin", 224, 172, 105}, {"dark skin", 141, 85, 36},
                          {"dark red", 128, 64, 64},   {"grey 64", 64, 64, 64},     {"grey 128", 128, 128, 128},
                          {"grey 192", 192, 192, 192}};

// 128 x 128 at 5000 points: the density of docs/colour.md's first table (256 x 256,
// 20000 points) at a quarter of the work.
LinearRgb drawnColour(const Patch& p, ColorMode mode, testing::TempDir& dir) {
  constexpr int kSize = 128;
  std::vector<float> pixels;
  for (int i = 0; i < kSize * kSize; ++i) pixels.insert(pixels.end(), {p.r / 255.0f, p.g / 255.0f, p.b / 255.0f});
  testing::writeImage(dir / "patch.png", kSize, kSize, 3, pixels);
  StippleJob job;
  job.importance.colorMode = mode;
  job.points = 5000;
  runStippleJob(dir / "patch.png", dir / "drawn.png", job);
  const cv::Mat light = fixtures::readLinearLight(dir / "drawn.png");
  const cv::Scalar mean = cv::mean(light);
  return light.channels() == 3 ? LinearRgb{mean[0], mean[1], mean[2]} : LinearRgb{mean[0], mean[0], mean[0]};
}

// Every patch within `limit`.
void expectPatchesWithinDeltaE(ColorMode mode, const char* modeName, double limit) {
  testing::TempDir dir;
  double worst = 0;
  for (const Patch& p : kPatches) {
    const LinearRgb want{srgbToLinear(p.r / 255.0f), srgbToLinear(p.g / 255.0f), srgbToLinear(p.b / 255.0f)};
    const LinearRgb got = drawnColour(p, mode, dir);
    const double dE = deltaE2000(got, want);
    worst = std::max(worst, dE);
    std::printf("%s %-10s linear (%.3f, %.3f, %.3f) for (%.3f, %.3f, %.3f): dE2000 %.2f\n", modeName, p.name, got[0],
                got[1], got[2], want[0], want[1], want[2], dE);
    EXPECT_LE(dE, limit) << modeName << " " << p.name;
  }
  std::printf("%s worst dE2000 %.2f\n", modeName, worst);
}

// rgb draws a dark grey with three inks at 95 % darkness each: grey 64 came
// out dE2000 6.9 while the table's border points were replaced by spares from
// anywhere (the border short of dots, which dark tones show most); 1.2 since
// they stay where sampled (docs/colour.md lists every patch).
TEST(ColourSeparation, RgbPatchesKeepTheirColour) { expectPatchesWithinDeltaE(ColorMode::Rgb, "rgb", 5); }

TEST(ColourSeparation, CmykPatchesKeepTheirColour) { expectPatchesWithinDeltaE(ColorMode::Cmyk, "cmyk", 5); }

// The inks' dots lie on different parts of the tiling: on a flat patch no
// magenta dot sits on a yellow one (they coincided to 0.01 px), and -n is the
// total, shared by how much of each ink the colour needs.
TEST(ColourSeparation, InksHaveTheirOwnDotsAndShareTheCount) {
  testing::TempDir dir;
  std::vector<float> pixels;
  for (int i = 0; i < 128 * 128; ++i) pixels.insert(pixels.end(), {0.5f, 0.25f, 0.25f});
  testing::writeImage(dir / "red.png", 128, 128, 3, pixels);
  StippleJob job;
  job.importance.colorMode = ColorMode::Cmyk;
  job.points = 4000;
  const std::vector<ImportanceMap> maps = loadImportance(dir / "red.png", job.importance);
  ASSERT_EQ(maps.size(), 4u);
  EXPECT_NE(maps[1].domain.origin.x, maps[2].domain.origin.x);
  const StippleReport r = runStippleJob(dir / "red.png", dir / "red.csv", job);
  EXPECT_EQ(r.points, 4000u);
}

}  // namespace
}  // namespace stipple
