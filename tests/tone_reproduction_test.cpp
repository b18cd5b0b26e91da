// Tone reproduction of the default style (docs/quality-metrics.md): a
// constant grey patch of darkness g, sampled and drawn as dots to PNG, comes
// back with mean darkness close to g.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "io/image_input.hpp"
#include "model_cv/importance_mat.hpp"
#include "pipeline/importance_source.hpp"
#include "pipeline/stipple_job.hpp"
#include "styles/style.hpp"
#include "test_support.hpp"
#include "tests/drawing_fixtures.hpp"

namespace stipple {
namespace {

double meanDarknessOfPng(const std::string& path) {
  const cv::Mat darkness = fixtures::readDarkness(path);
  EXPECT_FALSE(darkness.empty()) << path;
  return cv::mean(darkness)[0];
}

// Largest |rendered − g| over g = 0, 0.1 … 1 on an 800 × 800 patch (docs/styles.md
// lists the measured values): 20000 dots are 1–3.5 px in radius, 5000 dots 2–7 px;
// points relaxed by the built-in table (the default) and raw (--no-lut).
constexpr double kRawTolerance = 0.035;      // measured worst: 0.030
constexpr double kRelaxedTolerance = 0.015;  // measured worst: 0.007

// The last 3 rows of a flat patch against the patch, as the main command draws
// it (EveryBorderCarriesItsShareOfInk). Marks the border cuts grow by the
// tone rule's border factor (styles/shared_params.cpp). Measured worst, dots:
// with the default of 3 relaxation iterations 0.049 dark (20000 points, the
// left; 0.064 light at 8000 before the factor); with the table alone
// (--relax 0) 0.098 light (8000, the bottom; 0.19-0.21 light before).
// Table alone, squares 0.118 light and ellipses 0.093 (0.19-0.22 and
// 0.09-0.17 before); with relaxation both within 0.03.
constexpr double kBorderTolerance = 0.07;
constexpr double kTableOnlyBorderTolerance = 0.12;

class ToneReproduction : public ::testing::TestWithParam<std::tuple<size_t, bool>> {};

TEST_P(ToneReproduction, DefaultDotsFollowTheInputGrey) {
  const auto [count, relaxed] = GetParam();
  double worst = 0;
  for (int step = 0; step <= 10; ++step) {
    const float g = 0.1f * static_cast<float>(step);
    const ImportanceMap map = fixtures::constantMap(800, 800, g);
    const Drawing drawing = fixtures::drawingOf(map, count, relaxed);
    const std::string path = testing::temporaryPath("tone.png");
    writeDrawing(drawing, path, {});
    const double rendered = meanDarknessOfPng(path);
    worst = std::max(worst, std::abs(rendered - g));
    EXPECT_NEAR(rendered, g, relaxed ? kRelaxedTolerance : kRawTolerance) << "grey " << g;
    std::printf("%zu %s dots, grey %.1f -> rendered %.4f\n", count, relaxed ? "relaxed" : "raw", g, rendered);
  }
  RecordProperty("largest_tone_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(DotCounts, ToneReproduction,
                         ::testing::Combine(::testing::Values(size_t{5000}, size_t{20000}), ::testing::Bool()));

// Every style's default keeps the input's tone as a viewer sees it: the PNG
// (two pixels per map pixel, so that small marks are resolved) read in linear
// light and averaged back to map pixels, blurred by an eye filter of two mark
// spacings, against the clipped importance blurred alike; away from the
// border, where the blur sees outside. The bounds are what dots meet: measured
// bias +0.0009 and mean |error| 0.0088 for dots; the worst style, strokes,
// -0.0078 and 0.0100. Ellipses, strokes and glyphs overlap unlike the tone
// rule's dots and drew 0.017-0.053 light before their default calibrate=2
// (docs/styles.md); the plotter's filled pen dots -0.0094 and 0.0118.
constexpr double kStyleToneBias = 0.015;  // mean of blurred drawing − blurred input
constexpr double kStyleToneError = 0.02;  // mean |blurred drawing − blurred input|

// A PNG of `map` (at any resolution) as a viewer sees it against the map:
// read in linear light, averaged back to map pixels, both blurred by an eye
// filter of two mark spacings, compared away from the border.
struct BlurredTone {
  double bias = 0;   // mean of blurred drawing − blurred input
  double error = 0;  // mean |blurred drawing − blurred input|
};

BlurredTone blurredToneAgainstMap(cv::Mat darkness, const ImportanceMap& map, size_t marks) {
  EXPECT_FALSE(darkness.empty());
  if (darkness.empty()) return {1, 1};
  cv::resize(darkness, darkness, matOf(map).size(), 0, 0, cv::INTER_AREA);  // the mean of the light
  const double sigma = 2 * std::sqrt(static_cast<double>(map.width()) * map.height() / static_cast<double>(marks));
  cv::Mat seen, wanted;
  cv::GaussianBlur(darkness, seen, cv::Size(0, 0), sigma);
  cv::GaussianBlur(cv::min(matOf(map), 1.0f), wanted, cv::Size(0, 0), sigma);
  const int margin = static_cast<int>(std::ceil(2 * sigma));
  const cv::Rect inner(margin, margin, map.width() - 2 * margin, map.height() - 2 * margin);
  const cv::Mat difference = seen(inner) - wanted(inner);
  return {cv::mean(difference)[0], cv::mean(cv::abs(difference))[0]};
}

class StyleTone : public ::testing::TestWithParam<std::string> {};

TEST_P(StyleTone, DefaultKeepsTheInputsTone) {
  const ImportanceMap map = fixtures::photoLikeMap(400, 300);
  constexpr size_t kMarks = 6000;
  OutputOptions o;
  o.style = GetParam();
  o.dpi = 2 * 96.0;
  const std::string path = testing::temporaryPath("style-tone.png");
  writeDrawing(fixtures::drawingOf(map, kMarks, true), path, o);
  const BlurredTone tone = blurredToneAgainstMap(fixtures::readDarkness(path), map, kMarks);
  std::printf("%-9s blurred tone: bias %+.4f, mean |error| %.4f\n", GetParam().c_str(), tone.bias, tone.error);
  EXPECT_NEAR(tone.bias, 0, kStyleToneBias);
  EXPECT_LT(tone.error, kStyleToneError);
}

// The table alone (--relax 0) on a photo: the points it damps where the
// importance changes, or whose moves the pair rule shortens, overlap more than
// relaxed points, so the tone rule mixes the raw and relaxed coverage by the
// share of the move each kept (Stipple::tableShare). Judged as StyleTone judges
// a style, against the same drawing with every share taken as 1 (the layer
// drawn as relaxed everywhere, as before). Measured: bias +0.0035 and mean
// |error| 0.0112 with the shares, -0.0071 and 0.0126 without.
TEST(ToneReproduction, TableAloneKeepsAPhotosToneWhereItDamps) {
  ImportanceOptions options;
  const ImportanceMap map = loadImportance(std::string(STIPPLE_SOURCE_DIR) + "/samples/camera.png", options).front();
  constexpr size_t kMarks = 25000;
  Drawing drawing;
  drawing.width = map.width();
  drawing.height = map.height();
  drawing.layers.push_back(fixtures::sampledLayer(map, kMarks, true));
  OutputOptions o;
  o.dpi = 2 * 96.0;
  auto toneOf = [&](const Drawing& d) {
    const std::string path = testing::temporaryPath("table-tone.png");
    writeDrawing(d, path, o);
    return blurredToneAgainstMap(fixtures::readDarkness(path), map, kMarks);
  };
  const BlurredTone shared = toneOf(drawing);
  for (Stipple& s : drawing.layers[0].points) s.tableShare = 1;
  const BlurredTone forced = toneOf(drawing);
  std::printf("table alone on camera: bias %+.4f (error %.4f) with the shares, %+.4f (%.4f) without\n", shared.bias,
              shared.error, forced.bias, forced.error);
  EXPECT_LT(std::abs(shared.bias), std::abs(forced.bias) - 0.002);
  EXPECT_LT(shared.error, forced.error);
  EXPECT_NEAR(shared.bias, 0, kStyleToneBias);
}

// Pen-plotter output (dots filled with concentric loops a pen width apart)
// keeps the map's tone, judged as StyleTone judges a style: 200 mm wide at
// 300 dpi, pen 0.3 mm, dots 0.4-1.2 mm across (PngPlotter compares it with
// the filled drawing; this with the map).
TEST(ToneReproduction, PlottedDotsKeepTheMapsTone) {
  const fixtures::PlottedPhoto& plot = fixtures::plottedPhotoLike(testing::temporaryPath("plotted.png"));
  ASSERT_TRUE(plot.options.plotter);
  const BlurredTone tone = blurredToneAgainstMap(plot.darkness, plot.map, plot.drawing.layers.front().points.size());
  std::printf("plotted dots, blurred tone: bias %+.4f, mean |error| %.4f\n", tone.bias, tone.error);
  EXPECT_NEAR(tone.bias, 0, kStyleToneBias);
  EXPECT_LT(tone.error, kStyleToneError);
}

std::vector<std::string> styleNames() {
  std::vector<std::string> names;
  for (const StyleInfo& info : styleCatalogue()) names.push_back(info.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryStyle, StyleTone, ::testing::ValuesIn(styleNames()),
                         [](const auto& style) { return style.param; });

// From 10^3 dots on a 512^2 image (radius about 7 px) to four dots a pixel
// (radius 0.3 px; 10^6 on 512^2, here 2^18 on 256^2, which draws the same dots
// on a quarter of the area) the default PNG, read in linear light as a viewer
// shows it, keeps the tone of a flat sRGB 120 patch: sub-pixel dots are drawn
// with subpixels (they lost ink: linear 0.28 for 0.19 at 10^6).
TEST(ToneReproduction, PngKeepsTheToneFromAThousandDotsToFourAPixel) {
  const double reflectance = srgbToLinear(120 / 255.0f);
  const std::pair<int, size_t> cases[] = {{512, 1000}, {512, 10000}, {512, 100000}, {256, 4 * 256 * 256}};
  for (const auto& [size, count] : cases) {
    const ImportanceMap map = fixtures::constantMap(size, size, static_cast<float>(1 - reflectance));
    const std::string path = testing::temporaryPath("million.png");
    writeDrawing(fixtures::drawingOf(map, count, true), path, {});
    const cv::Mat light = fixtures::readLinearLight(path);
    ASSERT_EQ(light.size(), cv::Size(size, size)) << "the PNG keeps its size";
    cv::Mat seen;
    const double sigma = std::max(2.0, 2 * std::sqrt(static_cast<double>(size) * size / static_cast<double>(count)));
    cv::GaussianBlur(light, seen, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
    const double mean = cv::mean(seen)[0];
    std::printf("%zu dots on %d^2: blurred linear reflectance %.4f (target %.4f)\n", count, size, mean, reflectance);
    EXPECT_NEAR(mean, reflectance, 0.02) << count << " dots";
  }
}

// Filters that overshoot 1 (unsharp, dog) keep the drawing's tone: its ink is
// the clipped importance, min(I, 1), whatever the peak (the marks were divided
// by the peak: unsharp=2 on a photo drew 0.56 instead of 0.80). Contrast,
// levels and exposure clip at 1 themselves. The camera photo, 20000 dots.
TEST(ToneReproduction, FiltersThatOvershootKeepTheClippedTone) {
  const std::string photo = std::string(STIPPLE_SOURCE_DIR) + "/samples/camera.png";
  const std::vector<std::string> chains[] = {{},
                                             {"unsharp=2"},
                                             {"unsharp=sigma:2,amount:0.3"},
                                             {"unsharp=sigma:4,amount:3"},
                                             {"dog"},
                                             {"dog=gain:20"},
                                             {"contrast=3"},
                                             {"levels=black:0.2,white:0.6"},
                                             {"exposure=-1"}};
  for (const auto& chain : chains) {
    ImportanceOptions options;
    options.filters = chain;
    const ImportanceMap map = loadImportance(photo, options).front();
    double peak = 0;
    cv::minMaxLoc(matOf(map), nullptr, &peak);
    const double wanted = cv::mean(cv::min(matOf(map), 1.0f))[0];
    const std::string path = testing::temporaryPath("overshoot.png");
    writeDrawing(fixtures::drawingOf(map, 20000, true), path, {});
    const double rendered = meanDarknessOfPng(path);
    const std::string name = chain.empty() ? "no filter" : chain.front();
    std::printf("%-28s peak %.2f: clipped darkness %.4f, drawn %.4f\n", name.c_str(), peak, wanted, rendered);
    EXPECT_NEAR(rendered, wanted, 0.02) << name << " (peak " << peak << ")";
  }
}

// Mean darkness, in linear light, of the last `k` rows or columns at each edge:
// top, bottom, left, right.
std::array<double, 4> edgeDarkness(const cv::Mat& darkness, int k) {
  const int w = darkness.cols, h = darkness.rows;
  const cv::Rect strips[] = {{0, 0, w, k}, {0, h - k, w, k}, {0, 0, k, h}, {w - k, 0, k, h}};
  std::array<double, 4> d{};
  for (int i = 0; i < 4; ++i) d[static_cast<size_t>(i)] = cv::mean(darkness(strips[i]))[0];
  return d;
}

// Marks near every border carry their share (issue 10): the table moved border
// points out of the image and a spare from anywhere took the place; they now
// stay where sampled, and a mark whose disc the border cuts grows (its own ink
// cut off, and its neighbours beyond the border that do not exist). A flat
// sRGB 120 patch, 500 x 500, drawn as the main command draws it with -n and
// with -m (the magnitude -n found), with and without the fast Lloyd stage, in
// dots, squares and ellipses; the last 3 rows or columns at each edge, read in
// linear light, against the patch. (Strokes, whose reach is their length, and
// glyphs, whose outline is not centred, are not met: docs/relaxation.md.)
TEST(ToneReproduction, EveryBorderCarriesItsShareOfInk) {
  testing::TempDir dir;
  constexpr int kSize = 500;
  testing::writeImage(dir / "grey.png", kSize, kSize, 1, std::vector<float>(kSize * kSize, 120 / 255.0f));
  const double target = 1 - srgbToLinear(120 / 255.0f);
  const char* edges[] = {"top", "bottom", "left", "right"};
  for (const char* style : {"dots", "squares", "ellipses"})
    for (size_t count : {8000u, 20000u})
      for (int relax : {0, kDefaultRelaxIterations}) {
        StippleJob job;
        job.output.style = style;
        job.points = count;
        job.relaxIterations = relax;
        const StippleReport byCount = runStippleJob(dir / "grey.png", dir / "n.png", job);
        job.points.reset();
        job.magnitude = byCount.magnitude;
        runStippleJob(dir / "grey.png", dir / "m.png", job);
        for (const char* file : {"n.png", "m.png"}) {
          const std::array<double, 4> d = edgeDarkness(fixtures::readDarkness(dir / file), 3);
          std::printf("%-8s %s %zu points relax %d: edges %.3f %.3f %.3f %.3f (patch %.3f)\n", style,
                      file[0] == 'n' ? "-n" : "-m", count, relax, d[0], d[1], d[2], d[3], target);
          for (size_t e = 0; e < 4; ++e)
            EXPECT_NEAR(d[e], target, relax == 0 ? kTableOnlyBorderTolerance : kBorderTolerance)
                << style << ", " << edges[e] << " edge, " << file << ", " << count << " points, relax " << relax;
        }
      }
}

}  // namespace
}  // namespace stipple
