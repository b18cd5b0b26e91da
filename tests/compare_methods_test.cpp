// The comparison's catalogue and runner: every method renders the map it is
// given, stipples with exactly N coverage-matched dots.
#include "compare/compare_methods.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <set>

#include "compare/compare_runner.hpp"
#include "compare/dot_raster.hpp"
#include "model_cv/importance_mat.hpp"
#include "pipeline/drawing_output.hpp"
#include "test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

MethodInput gradientInput(int w, int h, size_t points) {
  cv::Mat map(h, w, CV_32FC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) map.at<float>(y, x) = static_cast<float>(0.1 + 0.8 * x / (w - 1.0));
  return {map, SamplingDomain::forImage(w, h), points};
}

TEST(CompareMethods, CatalogueNamesAreUniqueAndDescribed) {
  std::set<std::string> names;
  for (const MethodSummary& m : compareMethodCatalogue()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_FALSE(m.summary.empty()) << m.name;
  }
  for (const char* expected : {"floyd-steinberg", "jarvis-judice-ninke", "stucki", "burkes", "sierra", "sierra-lite",
                               "atkinson", "bayer-2", "bayer-16", "blue-noise-64", "penrose", "penrose-table",
                               "lloyd-1", "lloyd-50", "cdf-white", "cdf-stratified", "cdf-halton", "white-noise-dither"})
    EXPECT_EQ(names.count(expected), 1u) << expected;
}

TEST(CompareMethods, SelectionKeepsTheOrderGivenAndRejectsUnknownNames) {
  const auto chosen = selectMethods({}, {"penrose", "bayer-4"});
  ASSERT_EQ(chosen.size(), 2u);
  EXPECT_EQ(chosen[0].name, "penrose");
  EXPECT_EQ(chosen[1].name, "bayer-4");
  EXPECT_THROW(selectMethods({}, {"floyd"}), UserError);
  EXPECT_THROW(selectMethods({}, {"bayer-4", "bayer-4"}), UserError);  // one file per method
  EXPECT_THROW(selectMethods({}, {"penrose-table"}), UserError);  // no table given
}

TEST(CompareMethods, EveryMethodRendersTheMapItIsGiven) {
  const MethodInput input = gradientInput(48, 40, 150);
  for (const CompareMethod& m : compareMethods({})) {
    const MethodOutput out = m.run(input);
    const cv::Mat rendered = renderedDarkness(out, input);
    ASSERT_EQ(rendered.size(), input.darkness.size()) << m.name;
    if (out.isStipple()) {
      EXPECT_EQ(out.points.size(), input.points) << m.name;
    }
    // Darker on the right, as the map: compare the outer thirds.
    const double left = cv::mean(rendered(cv::Rect(0, 0, 16, 40)))[0];
    const double right = cv::mean(rendered(cv::Rect(32, 0, 16, 40)))[0];
    EXPECT_GT(right, left + 0.2) << m.name;
  }
}

TEST(CompareMethods, LloydCanStartFromWhiteNoise) {
  CompareSettings settings;
  settings.lloydFromRandom = true;
  const MethodInput input = gradientInput(40, 40, 120);
  const auto lloyd = selectMethods(settings, {"lloyd-5"});
  EXPECT_NE(lloyd[0].parameters.find("start=white-noise"), std::string::npos);
  const MethodOutput relaxed = lloyd[0].run(input);
  ASSERT_EQ(relaxed.points.size(), 120u);
  const auto fromPenrose = selectMethods({}, {"lloyd-5"})[0].run(input);
  EXPECT_NE(relaxed.points[0].x, fromPenrose.points[0].x);
}

TEST(CompareMethods, StipplePointCountMatchesTheDefaultDotRadius) {
  const cv::Mat grey(100, 100, CV_32FC1, cv::Scalar(0.5));
  const size_t n = stipplePointCount(grey, 0);
  EXPECT_NEAR(coverageMatchedRadius(5000, n), kDefaultDotRadius, 0.01);
  EXPECT_EQ(stipplePointCount(grey, 123), 123u);
}

TEST(CompareRunner, StipplesAreDrawnWithTheToolsToneRule) {
  // A dark constant grey as Penrose dots: the rendering keeps the darkness,
  // where dots sized by coverage alone lose what their overlaps cover twice.
  const cv::Mat grey(200, 200, CV_32FC1, cv::Scalar(0.85));
  const MethodInput input{grey, SamplingDomain::forImage(200, 200), 4000};
  const auto methods = selectMethods({}, {"penrose"});
  const cv::Mat rendered = renderedDarkness(methods[0].run(input), input);
  EXPECT_NEAR(cv::mean(rendered)[0], 0.85, 0.03);
}

TEST(DotRaster, CoverageMatchedRadius) {
  EXPECT_NEAR(coverageMatchedRadius(100 * std::numbers::pi, 25), 2.0, 1e-12);
  EXPECT_EQ(coverageMatchedRadius(10, 0), 0);
}

TEST(CompareRunner, ToneCurveOfErrorDiffusionIsExactAndOfNoiseIsNot) {
  const auto methods = selectMethods({}, {"floyd-steinberg", "bayer-4"});
  EXPECT_LT(toneCurveDeviation(methods[0], 1.5), 1.0 / (64 * 64) + 1e-9);
  EXPECT_LE(toneCurveDeviation(methods[1], 1.5), 1.0 / 16 + 1e-9);
}

TEST(CompareRunner, RowsHaveTimingsErrorsAndMarks) {
  const MethodInput input = gradientInput(64, 64, 300);
  RunSettings settings;
  settings.runs = 3;
  settings.toneCurve = false;
  const auto rows = runComparison(input, selectMethods({}, {"floyd-steinberg", "penrose"}), settings);
  ASSERT_EQ(rows.size(), 2u);
  for (const MethodRow& r : rows) {
    EXPECT_LE(r.seconds.min, r.seconds.median);
    EXPECT_LE(r.seconds.median, r.seconds.max);
    EXPECT_GT(r.error.psnr, 10);
    EXPECT_GE(r.error.shiftedPsnr, r.error.psnr);
  }
  EXPECT_EQ(rows[0].marks, static_cast<size_t>(cv::countNonZero(rows[0].halftone)));
  EXPECT_EQ(rows[1].marks, 300u);
  EXPECT_GT(rows[1].dotRadius, 0);
}

// compare's stippling methods are the main job's stages: each method's points, written
// to CSV by the main job's style and write stages, are byte for byte what
// `stipple IMAGE -n N` writes with the options the method stands for (x, y and the
// radius, which follows the importance the stage keeps). A method with its own
// sampler, table, relaxation, input loading or importance would differ here.
std::string methodCsv(const std::string& method, const std::string& image, size_t points, const std::string& path) {
  MethodInput input = loadMethodInput(image, {});
  input.points = points;
  CompareSettings settings;
  settings.table = &defaultCorrectionTable();
  const MethodOutput output = selectMethods(settings, {method}).front().run(input);
  EXPECT_EQ(output.points.size(), points) << method;
  ImportanceMap map;
  map.values = floatImageOf(input.darkness);
  map.domain = input.domain;
  writeDrawing(methodDrawing(output, map), path, OutputOptions{});
  return testing::readFile(path);
}

std::string mainJobCsv(const std::string& image, const std::string& options, const std::string& path) {
  const testing::RunResult r = testing::runStipple(testing::quoted(image) + " " + options + " -o " + testing::quoted(path));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return testing::readFile(path);
}

TEST(CompareMethods, StipplingMethodsAreTheMainJobsPointsByteForByte) {
  testing::TempDir dir;
  const std::string camera = testing::samplePath("camera.png");
  const struct {
    const char* method;
    const char* options;
  } cases[] = {{"default", "-n 3000"},
               {"penrose", "-n 3000 --no-lut --relax 0"},
               {"penrose-table", "-n 3000 --relax 0"},
               {"relax-2", "-n 3000 --relax 2"}};
  for (const auto& c : cases) {
    const std::string main = mainJobCsv(camera, c.options, dir / (std::string(c.method) + "-main.csv"));
    ASSERT_GT(testing::lineCount(main), 3000) << c.method;
    EXPECT_EQ(methodCsv(c.method, camera, 3000, dir / (std::string(c.method) + "-compare.csv")), main) << c.method;
  }
  // The check can see a difference: relax-1 is not the main job's default.
  EXPECT_NE(methodCsv("relax-1", camera, 3000, dir / "relax-1.csv"), mainJobCsv(camera, "-n 3000", dir / "d.csv"));
}

}  // namespace
}  // namespace stipple
