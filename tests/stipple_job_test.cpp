// The place-points stage of the main job (pipeline/stipple_job.hpp): -n and
// -m go through the same damped table and the same relaxation; the no-points warning.
#include "pipeline/stipple_job.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "core/max_pyramid.hpp"
#include "core/metrics.hpp"
#include "test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

// Four levels of importance across x and a ripple along y: the table's
// damping and the relaxation both have work to do.
struct SteppedMap {
  int width = 240, height = 180;
  std::vector<float> values;
  SteppedMap() : values(static_cast<size_t>(width) * height) {
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        values[static_cast<size_t>(y) * width + x] =
            (0.1f + 0.3f * static_cast<float>(4 * x / width)) * (0.8f + 0.2f * static_cast<float>(std::sin(0.15 * y)));
  }
  ImportanceView view() const { return {values.data(), width, height, width}; }
};

bool samePositions(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i].position, &b[i].position, sizeof(Vec2)) != 0) return false;
  return true;
}

TEST(StippleJob, MagnitudeAndCountGoThroughTheSameDampedTableAndRelaxation) {
  const SteppedMap map;
  const MaxPyramid pyramid(map.view());
  const SamplingDomain domain = SamplingDomain::forImage(map.width, map.height);
  const CorrectionTable* table = &defaultCorrectionTable();
  const PlacedPoints byCount = placePoints(pyramid, map.view(), 3000, domain, table, defaultRelaxOptions());
  ASSERT_EQ(byCount.set.samples.size(), 3000u);
  const double m = byCount.set.magnitude;
  const PlacedPoints byMagnitude =
      placePoints(pyramid, map.view(), PointRequest::atMagnitude(m), domain, table, defaultRelaxOptions());
  ASSERT_GT(byMagnitude.set.samples.size(), 2500u);
  EXPECT_EQ(byMagnitude.set.magnitude, m);
  EXPECT_EQ(byMagnitude.relax.iterations.size(), byCount.relax.iterations.size());
  EXPECT_GE(byMagnitude.relax.iterations.size(), static_cast<size_t>(kDefaultRelaxIterations));

  // -m by hand: the damped table (as sampleCountCorrected damps), then the default relaxation.
  const RelaxOptions relax = defaultRelaxOptions();
  const ImportanceView view = map.view();
  CorrectedSet damped = correctEvery(sampleByMagnitude(pyramid, m, domain), *table, map.width, map.height, &view);
  relaxSamples(map.view(), damped.samples, relax);
  EXPECT_TRUE(samePositions(byMagnitude.set.samples, damped.samples));
  // Not the undamped table, and not the table alone: both stages ran.
  CorrectedSet undamped = correctEvery(sampleByMagnitude(pyramid, m, domain), *table, map.width, map.height);
  relaxSamples(map.view(), undamped.samples, relax);
  EXPECT_FALSE(samePositions(byMagnitude.set.samples, undamped.samples));
  const PlacedPoints unrelaxed =
      placePoints(pyramid, map.view(), PointRequest::atMagnitude(m), domain, table, RelaxOptions{});
  EXPECT_FALSE(samePositions(byMagnitude.set.samples, unrelaxed.set.samples));
}

// The default placement (table, then relaxation) keeps every border's share
// of points: a band of one mean spacing along each edge of a flat patch,
// against the mean density; measured worst 0.032. (Half a spacing is the
// wrong width here: relaxation sets the outer row inside it, 1.12-1.31.)
TEST(StippleJob, DefaultPlacementKeepsEveryBorderBandsShare) {
  constexpr double kTolerance = 0.05;
  double worst = 0;
  for (auto [w, h] : {std::pair{500, 500}, std::pair{600, 400}}) {
    const std::vector<float> grey(static_cast<size_t>(w) * h, 0.5f);
    const ImportanceView view{grey.data(), w, h, w};
    const MaxPyramid pyramid(view);
    for (size_t count : {8000u, 20000u, 60000u}) {
      const PlacedPoints placed = placePoints(pyramid, view, count, SamplingDomain::forImage(w, h),
                                              &defaultCorrectionTable(), defaultRelaxOptions());
      const std::vector<Vec2> points = positionsOf(placed.set.samples);
      const double band = std::sqrt(static_cast<double>(w) * h / static_cast<double>(count));
      worst = std::max(worst, testing::expectEveryBorderBandNear(points, w, h, band, kTolerance));
    }
  }
  std::printf("worst |band density - 1|: %.3f\n", worst);
}

// Per-pixel noise of importance 0.15-1 (like grass.png): texture at the scale of
// the point spacing, where the default's rule fires at 3000 points.
struct FineTexture {
  static constexpr int kSide = 192;
  std::vector<float> values;
  FineTexture() : values(static_cast<size_t>(kSide) * kSide) {
    uint32_t state = 12345;
    for (float& v : values) {
      state = state * 1664525u + 1013904223u;
      v = 0.15f + 0.85f * static_cast<float>(state >> 8) / 16777216.0f;
    }
  }
  ImportanceView view() const { return {values.data(), kSide, kSide, kSide}; }
};

// Texture at the scale of the point spacing (per-pixel noise, like grass.png)
// converges more slowly: the default runs a fourth iteration there, and it
// closes a good part of what three leave to a long relaxation (CVT energy,
// which Lloyd lowers).
TEST(StippleJob, DefaultRelaxesFineTextureOnceMore) {
  const FineTexture texture;
  const ImportanceView view = texture.view();
  const MaxPyramid pyramid(view);
  const SamplingDomain domain = SamplingDomain::forImage(FineTexture::kSide, FineTexture::kSide);
  const CorrectionTable* table = &defaultCorrectionTable();
  const PlacedPoints placed = placePoints(pyramid, view, 3000, domain, table, defaultRelaxOptions());
  ASSERT_EQ(placed.relax.iterations.size(), static_cast<size_t>(kDefaultRelaxIterations + 1));
  EXPECT_GT(placed.relax.iterations[kDefaultRelaxIterations - 1].rmsMovement, kDefaultRelaxContinueAbove);

  RelaxOptions three;
  three.iterations = kDefaultRelaxIterations;
  three.overRelaxation = kDefaultRelaxStep;
  std::vector<Vec2> before = positionsOf(placePoints(pyramid, view, 3000, domain, table, RelaxOptions{}).set.samples);
  std::vector<Vec2> afterThree = before, reference = before;
  relaxPoints(view, afterThree, three);
  RelaxOptions longRun;
  longRun.iterations = 20;
  longRun.tolerance = 0;
  relaxPoints(view, reference, longRun);
  PixelLloyd lloyd(view, before.size());
  const double eThree = lloyd.energy(afterThree), eDefault = lloyd.energy(positionsOf(placed.set.samples));
  const double eReference = lloyd.energy(reference);
  std::printf("CVT energy: 3 iterations %.1f, default %.1f, 20 plain Lloyd %.1f\n", eThree, eDefault, eReference);
  EXPECT_LT(eDefault - eReference, 0.8 * (eThree - eReference));
}

// The extra iteration is the default's, not the value K = 3's: a job given its K
// (--relax K, relaxExactly) runs exactly K where the default runs one more.
TEST(StippleJob, AGivenIterationCountRunsExactlyThatMany) {
  const FineTexture texture;
  ImportanceMap map;
  map.values = FloatImage(FineTexture::kSide, FineTexture::kSide);
  std::copy(texture.values.begin(), texture.values.end(), map.values.data());
  map.domain = SamplingDomain::forImage(FineTexture::kSide, FineTexture::kSide);
  StippleJob byDefault, given;
  relaxExactly(given, kDefaultRelaxIterations);
  StippleReport defaultReport, givenReport;
  const Layer defaultLayer = sampleLayer(map, 3000, byDefault, defaultReport);
  const Layer givenLayer = sampleLayer(map, 3000, given, givenReport);
  EXPECT_EQ(defaultReport.relaxIterationsRun, kDefaultRelaxIterations + kDefaultRelaxExtraIterations);
  EXPECT_EQ(givenReport.relaxIterationsRun, kDefaultRelaxIterations);
  // And the points are those of exactly K iterations from the same start.
  RelaxOptions three;
  three.iterations = kDefaultRelaxIterations;
  three.overRelaxation = kDefaultRelaxStep;
  const MaxPyramid pyramid(map.view());
  const PlacedPoints placed = placePoints(pyramid, map.view(), 3000, map.domain, &defaultCorrectionTable(), three);
  ASSERT_EQ(givenLayer.points.size(), placed.set.samples.size());
  for (size_t i = 0; i < placed.set.samples.size(); ++i)
    ASSERT_EQ(std::memcmp(&givenLayer.points[i].position, &placed.set.samples[i].position, sizeof(Vec2)), 0) << i;
  EXPECT_NE(std::memcmp(&defaultLayer.points[0].position, &givenLayer.points[0].position, sizeof(Vec2)), 0);
}

TEST(StippleJob, MainJobRelaxesForMagnitudeAsForCount) {
  testing::TempDir dir;
  StippleJob job;
  job.points = 4000;
  const StippleReport byCount = runStippleJob(testing::samplePath("camera.png"), dir / "n.csv", job);
  job.points.reset();
  job.magnitude = byCount.magnitude;
  const StippleReport byMagnitude = runStippleJob(testing::samplePath("camera.png"), dir / "m.csv", job);
  EXPECT_EQ(byCount.relaxIterationsRun, kDefaultRelaxIterations);
  EXPECT_EQ(byMagnitude.relaxIterationsRun, kDefaultRelaxIterations);
  EXPECT_GT(byMagnitude.points, 3500u);
}

// The peak resident memory of `stipple args...` in its own process (wait4's rusage: the
// child alone, whatever this test binary ran before), in bytes; -1 if it failed.
double peakBytesOfRun(const std::vector<std::string>& args) {
  std::vector<char*> argv{const_cast<char*>(STIPPLE_EXE)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execv(STIPPLE_EXE, argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return static_cast<double>(usage.ru_maxrss) * 1024;
}

// Memory does not depend on the machine's load: a CSV run of 10^6 points on a small map
// holds about 34 bytes a point above the same run of 10^3 (the sampler's 32-byte
// candidates); it held 104 when the points, the marks and the writer's copy of the marks
// were resident together. 60 leaves room for the allocator and the tail of the buffers.
TEST(StippleJob, CsvRunHoldsFewBytesAPoint) {
  testing::TempDir dir;
  const int w = 1000, h = 1000;
  std::vector<float> pixels(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) pixels[static_cast<size_t>(y) * w + x] = 0.2f + 0.6f * static_cast<float>(x) / w;
  const std::string image = dir / "ramp.png";
  testing::writeImage(image, w, h, 1, pixels);
  const auto peak = [&](const char* points) {
    return peakBytesOfRun({image, "-n", points, "--relax", "0", "-o", dir / "out.csv"});
  };
  const double few = peak("1000"), many = peak("1000000");
  ASSERT_GT(few, 0);
  ASSERT_GT(many, 0);
  EXPECT_EQ(testing::lineCount(testing::readFile(dir / "out.csv")), 1000001);
  EXPECT_LT((many - few) / 1e6, 60.0) << "peak " << many / 1e6 << " MB against " << few / 1e6 << " MB";
}

// A batch resolves its style once (cli/app.cpp makes one PreparedStyle and hands it to
// every image's runStippleJob): each image is drawn from the preset as first read, so
// a preset removed after that does not stop the second image.
TEST(StippleJob, ImagesOfABatchUseTheStyleResolvedOnceNotThePresetFile) {
  testing::TempDir dir;
  const std::string preset = dir / "look.txt";
  { std::ofstream(preset) << "style=ellipses\naspect=3\n"; }
  StippleJob job;
  job.points = 500;
  job.output.style = preset;
  const PreparedStyle style(job.output);
  ASSERT_TRUE(std::filesystem::remove(preset));
  for (const std::string name : {"a.svg", "b.svg"}) {
    const StippleReport r = runStippleJob(testing::samplePath("camera.png"), dir / name, job, style);
    const std::string svg = testing::readFile(dir / name);
    EXPECT_GT(r.points, 400u) << name;
    EXPECT_GT(testing::occurrences(svg, "<ellipse"), 400u) << name << ": the preset's ellipses";
  }
  // The file is gone: resolving the style again, per image, would have failed.
  EXPECT_THROW(runStippleJob(testing::samplePath("camera.png"), dir / "c.svg", job), UserError);
}

// The one rule of the "importance is zero everywhere" warning: said when points were
// asked for (the default count, -n N > 0 or -m) and the image got none, never for -n 0.
TEST(StippleJob, NoPointsWarningOnlyWhenPointsWereAskedFor) {
  const auto warnings = [](size_t placed, std::optional<size_t> count, std::optional<double> magnitude) {
    StippleJob job;
    job.points = count;
    job.magnitude = magnitude;
    StippleReport report;
    warnIfNoPoints("dark.png", placed, job, report);
    return report.warnings;
  };
  const std::vector<std::string> said{"dark.png: importance is zero everywhere: no points"};
  EXPECT_EQ(warnings(0, std::nullopt, std::nullopt), said) << "the default count";
  EXPECT_EQ(warnings(0, size_t{500}, std::nullopt), said) << "-n 500";
  EXPECT_EQ(warnings(0, std::nullopt, 0.5), said) << "-m 0.5";
  EXPECT_TRUE(warnings(0, size_t{0}, std::nullopt).empty()) << "-n 0 asks for none";
  EXPECT_TRUE(warnings(1, std::nullopt, std::nullopt).empty());
  EXPECT_TRUE(warnings(3, std::nullopt, 0.5).empty());
}

}  // namespace
}  // namespace stipple
