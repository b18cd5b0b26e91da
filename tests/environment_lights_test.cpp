// The environment-map case study: lights follow solid-angle-weighted radiance
// and carry exactly the map's power.
#include "lights/environment_lights.hpp"

#include "cli/lights_command.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/max_pyramid.hpp"
#include "model_cv/importance_mat.hpp"
#include "pipeline/stipple_job.hpp"
#include "test_support.hpp"

namespace stipple {
namespace {

// A dim blue sky over a dark ground, and a sun of 10^5 times the sky's radiance.
cv::Mat skyWithSun(int w, int h, cv::Point sun) {
  cv::Mat m(h, w, CV_32FC3);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      m.at<cv::Vec3f>(v, u) = v < h / 2 ? cv::Vec3f(0.3f, 0.5f, 1.0f) : cv::Vec3f(0.05f, 0.04f, 0.03f);
  cv::circle(m, sun, 2, cv::Scalar(1e5, 9e4, 8e4), cv::FILLED);
  return m;
}

// The same sky as a float EXR file, for the command.
void writeSky(const std::string& path, int w, int h, cv::Point sun) {
  const cv::Mat map = skyWithSun(w, h, sun);
  std::vector<float> pixels(map.ptr<float>(0), map.ptr<float>(0) + map.total() * 3);
  testing::writeImage(path, w, h, 3, pixels, OIIO::TypeDesc::FLOAT);
}

TEST(EnvironmentLights, PowersAddUpToTheMapsPower) {
  const cv::Mat map = skyWithSun(256, 128, {60, 30});
  LightsOptions options;
  options.count = 300;
  const LightsResult r = environmentLights(map, options);
  ASSERT_EQ(r.lights.size(), 300u);
  double sum[3] = {0, 0, 0}, omega = 0;
  for (const EnvironmentLight& l : r.lights) {
    for (int c = 0; c < 3; ++c) sum[c] += l.rgb[c];
    omega += l.solidAngle;
  }
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c] / r.totalRgb[c], 1.0, 1e-9);
  EXPECT_NEAR(omega, 4 * kPi, 4 * kPi * 1e-3) << "the cells cover the sphere";
}

TEST(EnvironmentLights, TheSunGetsMostLightsAndTheirPower) {
  const cv::Point sun{200, 40};
  const cv::Mat map = skyWithSun(512, 256, sun);
  LightsOptions options;
  options.count = 300;
  const LightsResult r = environmentLights(map, options);
  double sunPower = 0;
  size_t nearSun = 0;
  for (const EnvironmentLight& l : r.lights)
    if (std::hypot(l.pixel.x - sun.x - 0.5, l.pixel.y - sun.y - 0.5) < 4) {
      ++nearSun;
      sunPower += l.rgb[0];
    }
  EXPECT_GT(nearSun, 200u);
  EXPECT_GT(sunPower / r.totalRgb[0], 0.9);
}

TEST(EnvironmentLights, UniformRadianceGivesLightsUniformOnTheSphere) {
  // Equal counts in equal solid angles, though the poles' rows hold as many pixels as the equator's.
  const cv::Mat map(200, 400, CV_32FC3, cv::Scalar(1, 1, 1));
  LightsOptions options;
  options.count = 4000;
  const LightsResult r = environmentLights(map, options);
  size_t polarCap = 0;  // |y| > 0.5: a third of the sphere's area on each side... together one half
  for (const EnvironmentLight& l : r.lights) polarCap += std::abs(l.direction.y) > 0.5;
  EXPECT_NEAR(static_cast<double>(polarCap) / 4000.0, 0.5, 0.03);
  std::vector<double> cells;
  for (const EnvironmentLight& l : r.lights) {
    EXPECT_NEAR(std::hypot(l.direction.x, l.direction.y, l.direction.z), 1.0, 1e-12);
    cells.push_back(l.solidAngle);
  }
  // Blue noise in the lat-long plane is stretched on the sphere, so cells vary;
  // the typical one still holds its share.
  std::nth_element(cells.begin(), cells.begin() + 2000, cells.end());
  EXPECT_NEAR(cells[2000], 4 * kPi / 4000, 4 * kPi / 4000 * 0.2);
}

TEST(EnvironmentLights, NearestCellIsExact) {
  // FLANN with unlimited checks must agree with brute force on every pixel's cell.
  const cv::Mat map = skyWithSun(64, 32, {10, 8});
  LightsOptions options;
  options.count = 40;
  const LightsResult r = environmentLights(map, options);
  std::vector<double> omega(r.lights.size(), 0.0);
  for (int v = 0; v < 32; ++v)
    for (int u = 0; u < 64; ++u) {
      const Direction d = latLongDirection(u + 0.5, v + 0.5, 64, 32);
      size_t best = 0;
      double bestDot = -2;
      for (size_t i = 0; i < r.lights.size(); ++i) {
        const Direction& c = r.lights[i].direction;
        const double dotp = d.x * c.x + d.y * c.y + d.z * c.z;
        if (dotp > bestDot) bestDot = dotp, best = i;
      }
      omega[best] += (2 * kPi / 64) * (kPi / 32) * std::sin(kPi * (v + 0.5) / 32);
    }
  for (size_t i = 0; i < r.lights.size(); ++i) EXPECT_NEAR(r.lights[i].solidAngle, omega[i], 1e-9) << i;
}

// The lights are the points of the main job's sample stage (exactly N, the table, no
// Lloyd stage) on the solid-angle-weighted map: each light's pixel is that stage's
// point, bit for bit, with and without the table.
TEST(EnvironmentLights, PointsAreTheSampleStagesPoints) {
  const cv::Mat radiance = skyWithSun(256, 128, {60, 30});
  const ImportanceMap map = lightImportance(radiance);
  ASSERT_EQ(matOf(map).size(), radiance.size());
  EXPECT_EQ(map.domain.referenceSize, SamplingDomain::forImage(256, 128).referenceSize);
  for (const CorrectionTable* table : {&defaultCorrectionTable(), static_cast<const CorrectionTable*>(nullptr)}) {
    LightsOptions options;
    options.count = 300;
    options.correction = table;
    const LightsResult r = environmentLights(radiance, options);
    StippleJob job;
    job.correction = table;
    job.relaxIterations = 0;
    StippleReport report;
    const Layer layer = sampleLayer(map, 300, job, report);
    const MaxPyramid pyramid(map.view());
    const PlacedPoints placed = placePoints(pyramid, map.view(), 300, map.domain, table, RelaxOptions{});
    ASSERT_EQ(r.lights.size(), layer.points.size());
    ASSERT_EQ(r.lights.size(), placed.set.samples.size());
    for (size_t i = 0; i < r.lights.size(); ++i) {
      EXPECT_EQ(r.lights[i].pixel.x, layer.points[i].position.x) << i;
      EXPECT_EQ(r.lights[i].pixel.y, layer.points[i].position.y) << i;
      EXPECT_EQ(r.lights[i].pixel.x, placed.set.samples[i].position.x) << i;
      EXPECT_EQ(r.lights[i].pixel.y, placed.set.samples[i].position.y) << i;
    }
  }
}

// Its options come from the parameter model: -n out of range, an unknown --format
// and a bad --threads are refused with one line naming the value.
TEST(EnvironmentLights, CommandChecksItsDeclaredOptions) {
  using namespace stipple::testing;
  TempDir dir;
  writeSky(dir / "sky.exr", 64, 32, {10, 8});
  for (const std::string bad : {"-n 0", "-n 2000000", "--format xml", "-j 0", "-n 1.5"}) {
    const RunResult r = runStipple("lights " + quoted(dir / "sky.exr") + " " + bad + " -o " + quoted(dir / "l.json"));
    EXPECT_NE(r.exitCode, 0) << bad;
    EXPECT_EQ(lineCount(r.err), 1) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "l.json")) << bad;
  }
  const RunResult help = runStipple("lights --help");
  for (const Param& p : lightsOptionParams())
    for (const std::string& flag : p.flags) EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
  const RunResult ok = runStipple("lights " + quoted(dir / "sky.exr") + " -n 20 --format csv -o " + quoted(dir / "l.txt"));
  ASSERT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_EQ(lineCount(readFile(dir / "l.txt")), 21);
}

TEST(EnvironmentLights, CommandWritesJsonCsvAndPbrt) {
  using namespace stipple::testing;
  TempDir dir;
  writeSky(dir / "sky.exr", 128, 64, {30, 20});
  const RunResult json = runStipple("lights " + quoted(dir / "sky.exr") + " -n 50 -o " + quoted(dir / "l.json") +
                                    " --preview " + quoted(dir / "preview.png"));
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const auto j = nlohmann::json::parse(readFile(dir / "l.json"));
  EXPECT_EQ(j["lights"].size(), 50u);
  ASSERT_EQ(runStipple("lights " + quoted(dir / "sky.exr") + " -n 50 -o " + quoted(dir / "l.csv")).exitCode, 0);
  EXPECT_EQ(lineCount(readFile(dir / "l.csv")), 51);
  ASSERT_EQ(runStipple("lights " + quoted(dir / "sky.exr") + " -n 50 -o " + quoted(dir / "l.pbrt")).exitCode, 0);
  EXPECT_EQ(lineCount(readFile(dir / "l.pbrt")), 50);
  EXPECT_TRUE(fs::exists(dir / "preview.png"));
  const RunResult missing = runStipple("lights " + quoted(dir / "none.exr") + " -o " + quoted(dir / "x.json"));
  EXPECT_NE(missing.exitCode, 0);
  EXPECT_NE(missing.err.find("none.exr"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "x.json"));
}

}  // namespace
}  // namespace stipple
