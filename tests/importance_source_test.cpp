// File to importance maps end to end (src/io/importance_source.cpp): every input
// format written by OpenImageIO in the test, the chain model, the HDR rule, inks.
#include "pipeline/importance_source.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "core/max_pyramid.hpp"
#include "core/sampler.hpp"
#include "io/image_input.hpp"
#include "model_cv/importance_mat.hpp"
#include "tests/test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {
using testing::TempDir;
using testing::writeImage;

// A 4x2 grey ramp in linear light: the known answer is importance = 1 - value.
const std::vector<float> kLinearRamp{0.0f, 0.1f, 0.25f, 0.5f, 0.6f, 0.75f, 0.9f, 1.0f};

std::vector<float> srgbEncoded(const std::vector<float>& linear) {
  std::vector<float> out;
  for (float v : linear) out.push_back(v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f);
  return out;
}

void expectDarkness(const cv::Mat& values, const std::vector<float>& linear, float tolerance) {
  ASSERT_EQ(values.total(), linear.size());
  for (int i = 0; i < static_cast<int>(linear.size()); ++i)
    EXPECT_NEAR(values.at<float>(i / values.cols, i % values.cols), 1 - linear[i], tolerance) << "pixel " << i;
}

std::vector<ImportanceMap> load(const std::string& path, std::vector<std::string> filters = {},
                                ColorMode mode = ColorMode::Luminance, ImportanceReport* report = nullptr) {
  ImportanceOptions options;
  options.filters = std::move(filters);
  options.colorMode = mode;
  return loadImportance(path, options, report);
}

struct Format {
  const char* file;
  OIIO::TypeDesc type;
  bool encoded;     // integer: stored sRGB-encoded
  float tolerance;  // quantisation of the format
};

// The ramp as grey RGB, encoded as the format stores it.
void writeRamp(const std::string& path, const Format& f) {
  std::vector<float> rgb;
  for (float v : f.encoded ? srgbEncoded(kLinearRamp) : kLinearRamp) rgb.insert(rgb.end(), {v, v, v});
  writeImage(path, 4, 2, 3, rgb, f.type);
}

class EveryFormat : public ::testing::TestWithParam<Format> {};

TEST_P(EveryFormat, GivesTheDarknessOfTheLinearLight) {
  const Format f = GetParam();
  TempDir dir;
  writeRamp(dir / f.file, f);
  ImportanceReport report;
  const std::vector<ImportanceMap> maps = load(dir / f.file, {}, ColorMode::Luminance, &report);
  ASSERT_EQ(maps.size(), 1u);
  expectDarkness(matOf(maps[0]), kLinearRamp, f.tolerance);
  EXPECT_FALSE(report.highDynamicRange);
  EXPECT_EQ(report.steps.size(), 1u) << "nothing but the read may run without filters";
  EXPECT_DOUBLE_EQ(maps[0].domain.referenceSize, 4);
}

// The built binary reads the same file and writes the map it will sample.
TEST_P(EveryFormat, TheBinarySavesTheSameImportance) {
  const Format f = GetParam();
  TempDir dir;
  writeRamp(dir / f.file, f);
  const testing::RunResult run = testing::runStipple("-q " + testing::quoted(dir / f.file) + " -o " +
                                                     testing::quoted(dir / "out.csv") + " -n 10 --save-importance " +
                                                     testing::quoted(dir / "saved.exr"));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const LinearImage saved = readLinearImage(dir / "saved.exr");
  expectDarkness(saved.pixels, kLinearRamp, f.tolerance);
}

INSTANTIATE_TEST_SUITE_P(Importance, EveryFormat,
                         ::testing::Values(Format{"ramp.png", OIIO::TypeDesc::UINT8, true, 4e-3f},
                                           Format{"ramp.tif", OIIO::TypeDesc::UINT16, true, 1e-4f},
                                           Format{"ramp.exr", OIIO::TypeDesc::FLOAT, false, 1e-6f},
                                           Format{"ramp.hdr", OIIO::TypeDesc::FLOAT, false, 8e-3f},
                                           Format{"ramp.bmp", OIIO::TypeDesc::UINT8, true, 4e-3f},
                                           Format{"ramp.jpg", OIIO::TypeDesc::UINT8, true, 3e-2f},
                                           Format{"half.exr", OIIO::TypeDesc::HALF, false, 1e-3f},
                                           Format{"ramp16.png", OIIO::TypeDesc::UINT16, true, 1e-4f},
                                           Format{"float.tif", OIIO::TypeDesc::FLOAT, false, 1e-6f},
                                           // "whatever else the installed OpenImageIO reads"
                                           Format{"ramp.gif", OIIO::TypeDesc::UINT8, true, 4e-3f},
                                           Format{"ramp.tga", OIIO::TypeDesc::UINT8, true, 4e-3f},
                                           Format{"ramp.ppm", OIIO::TypeDesc::UINT8, true, 4e-3f},
                                           Format{"ramp.webp", OIIO::TypeDesc::UINT8, true, 3e-2f},
                                           Format{"ramp.sgi", OIIO::TypeDesc::UINT8, true, 4e-3f}),
                         [](const auto& p) {
                           const std::string file = p.param.file;
                           return file.substr(0, file.find('.')) + "_" + file.substr(file.find('.') + 1);
                         });

// Five decades: a sky from 0.01 to 10 and a bright sun at 1000.
std::string writeHdrScene(const TempDir& dir, const std::string& name) {
  std::vector<float> grey;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 32; ++x) grey.push_back(x >= 28 && y < 4 ? 1000.0f : 0.01f * std::pow(1000.0f, x / 31.0f));
  writeImage(dir / name, 32, 8, 1, grey, OIIO::TypeDesc::FLOAT);
  return (dir / name);
}

TEST(HdrRule, AFloatFileAboveOneIsToneMappedAutomaticallyAndSaysSo) {
  TempDir dir;
  ImportanceReport report;
  const std::vector<ImportanceMap> maps = load(writeHdrScene(dir, "sun.exr"), {}, ColorMode::Luminance, &report);
  EXPECT_TRUE(report.highDynamicRange);
  ASSERT_GE(report.steps.size(), 2u);
  EXPECT_EQ(report.steps[1], "tonemap=reinhard (automatic: HDR input)");
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("tone mapped with tonemap=reinhard"), std::string::npos);
  // Without it the whole sky (>= 1 above x ~ 21) would be white: no dots at all.
  EXPECT_GT(maps[0].values.at(24, 6), 0.05f);
}

TEST(HdrRule, NoneGivesExactlyTheClampedDarkness) {
  TempDir dir;
  const std::string path = writeHdrScene(dir, "sun.exr");
  ImportanceReport report;
  const ImportanceMap map = load(path, {"none"}, ColorMode::Luminance, &report)[0];
  const cv::Mat values = matOf(map);
  EXPECT_EQ(report.steps.size(), 1u);  // only the read
  const LinearImage light = readLinearImage(path);
  for (int y = 0; y < values.rows; ++y)
    for (int x = 0; x < values.cols; ++x)
      EXPECT_FLOAT_EQ(values.at<float>(y, x), 1 - std::clamp(light.pixels.at<float>(y, x), 0.0f, 1.0f));
}

// 1 - (0.2126 R + 0.7152 G + 0.0722 B), clamped: worked out by hand for each pixel.
TEST(HdrRule, NoneGivesExactlyOneMinusLinearLuminance) {
  TempDir dir;
  writeImage(dir / "c.exr", 4, 1, 3, {0.2f, 0.5f, 0.9f, 1, 0, 0, 0, 0, 1, 3000, 2, 5}, OIIO::TypeDesc::FLOAT);
  ImportanceReport report;
  const ImportanceMap map = load(dir / "c.exr", {"none"}, ColorMode::Luminance, &report)[0];
  const cv::Mat values = matOf(map);
  EXPECT_TRUE(report.highDynamicRange);
  EXPECT_TRUE(report.warnings.empty()) << "none: no automatic tone mapping";
  EXPECT_NEAR(values.at<float>(0, 0), 1 - 0.4651f, 1e-6f);
  EXPECT_NEAR(values.at<float>(0, 1), 1 - 0.2126f, 1e-6f);
  EXPECT_NEAR(values.at<float>(0, 2), 1 - 0.0722f, 1e-6f);
  EXPECT_EQ(values.at<float>(0, 3), 0.0f);  // brighter than white: no dots
}

TEST(InputTransfer, ALinearScanGivesOneMinusItsNumbers) {
  TempDir dir;
  writeImage(dir / "scan.tif", 2, 1, 1, {0.25f, 0.75f}, OIIO::TypeDesc::UINT16);
  ImportanceOptions options;
  options.filters = {"none"};
  options.transfer = parseInputTransfer("linear");
  ImportanceReport report;
  const ImportanceMap map = loadImportance(dir / "scan.tif", options, &report)[0];
  const cv::Mat values = matOf(map);
  EXPECT_NEAR(values.at<float>(0, 0), 0.75f, 1e-4f);
  EXPECT_NEAR(values.at<float>(0, 1), 0.25f, 1e-4f);
  EXPECT_NE(report.steps[0].find("decoded linear"), std::string::npos) << report.steps[0];
  // Without it the same file is sRGB: much darker midtones, so more importance.
  EXPECT_GT(load(dir / "scan.tif", {"none"})[0].values.at(0, 0), 0.9f);
}

TEST(HdrRule, NoneCombinesWithOtherFilters) {
  TempDir dir;
  const std::string path = writeHdrScene(dir, "sun.exr");
  ImportanceReport report;
  const ImportanceMap rawMap = load(path, {"none"})[0];
  const ImportanceMap squaredMap = load(path, {"none", "gamma=2"}, ColorMode::Luminance, &report)[0];
  const cv::Mat raw = matOf(rawMap), squared = matOf(squaredMap);
  EXPECT_EQ(report.steps.size(), 2u);  // the read and gamma: no tone mapping
  EXPECT_LT(cv::norm(squared, raw.mul(raw), cv::NORM_INF), 1e-6);
}

TEST(HdrRule, ANamedExposureReplacesTheDefault) {
  TempDir dir;
  ImportanceReport report;
  load(writeHdrScene(dir, "sun.exr"), {"exposure=-10"}, ColorMode::Luminance, &report);
  EXPECT_EQ(report.steps, (std::vector<std::string>{report.steps[0], "exposure=-10"}));
  EXPECT_TRUE(report.warnings.empty());
}

// Tone mapping shows in the steps a run reports and in the map it makes, each
// against the same chain with defaults off ("none"): an 8-bit, 16-bit or
// [0, 1] float file gets neither, an HDR file both.
bool toneMapped(const std::string& path, const std::vector<std::string>& filters, ColorMode mode) {
  ImportanceReport report;
  const std::vector<ImportanceMap> maps = load(path, filters, mode, &report);
  std::vector<std::string> defaultsOff{"none"};
  defaultsOff.insert(defaultsOff.end(), filters.begin(), filters.end());
  const std::vector<ImportanceMap> plain = load(path, defaultsOff, mode);
  const bool logged = std::any_of(report.steps.begin(), report.steps.end(),
                                  [](const std::string& step) { return step.find("tonemap") != std::string::npos; });
  double change = 0;
  for (size_t i = 0; i < maps.size(); ++i) change = std::max(change, cv::norm(matOf(maps[i]), matOf(plain[i]), cv::NORM_INF));
  EXPECT_EQ(logged, change > 1e-6) << path << ": a tone-mapping step is logged iff the map changes";
  return logged;
}

TEST(HdrRule, EightBitFilesNeverReachToneMapping) {
  TempDir dir;
  const std::vector<float> ramp{0.05f, 0.2f, 0.35f, 0.5f, 0.65f, 0.8f, 0.95f, 1.0f, 0.1f, 0.4f, 0.7f, 0.9f};
  writeImage(dir / "w.png", 2, 2, 3, ramp, OIIO::TypeDesc::UINT8);
  ImportanceReport report;
  load(dir / "w.png", {"gamma=2", "blur=1"}, ColorMode::Luminance, &report);
  EXPECT_EQ(report.steps, (std::vector<std::string>{"read 8-bit integer, decoded sRGB", "gamma=2", "blur=1"}));
  EXPECT_FALSE(toneMapped(dir / "w.png", {"gamma=2", "blur=1"}, ColorMode::Luminance));
  EXPECT_FALSE(toneMapped(dir / "w.png", {}, ColorMode::Rgb));
  // Nor 16-bit files, nor float files within [0, 1]; an HDR file does, which shows the check can see it.
  writeImage(dir / "w.tif", 2, 2, 1, {0.1f, 0.4f, 0.7f, 1.0f}, OIIO::TypeDesc::UINT16);
  writeImage(dir / "w.exr", 2, 2, 1, {0.0f, 0.5f, 1.0f, 1.0f}, OIIO::TypeDesc::FLOAT);
  EXPECT_FALSE(toneMapped(dir / "w.tif", {}, ColorMode::Luminance));
  EXPECT_FALSE(toneMapped(dir / "w.exr", {}, ColorMode::Luminance));
  EXPECT_TRUE(toneMapped(writeHdrScene(dir, "sun.exr"), {}, ColorMode::Luminance));
}

// The chain planner reads what each filter declares (FilterRole), not its name: over the
// whole catalogue, an HDR file gets the automatic tone mapping exactly when no named
// step declares that it maps the tone or turns the defaults off.
TEST(HdrRule, EveryFilterIsPlannedByTheRoleItDeclares) {
  TempDir dir;
  const std::string path = writeHdrScene(dir, "sun.exr");
  size_t mapsTone = 0, turnsOff = 0;
  for (const FilterInfo& f : filterCatalogue()) {
    if (f.stage == FilterStage::Importance) continue;  // cannot come before the tone mapping it would replace
    ImportanceReport report;
    load(path, {f.name}, ColorMode::Luminance, &report);
    const bool automatic = std::any_of(report.steps.begin(), report.steps.end(), [](const std::string& step) {
      return step.find("(automatic: HDR input)") != std::string::npos;
    });
    EXPECT_EQ(automatic, !f.role.mapsTone && !f.role.turnsDefaultsOff) << f.name;
    mapsTone += f.role.mapsTone;
    turnsOff += f.role.turnsDefaultsOff;
  }
  EXPECT_EQ(mapsTone, 2u) << "tonemap and exposure";
  EXPECT_EQ(turnsOff, 1u) << "none";
}

// The automatic HDR step is the one filter that declares itself the default, and the
// streamed job asks the chain, not the names, whether light above 1 needs it and which
// rows around a band its steps read.
TEST(HdrRule, TheDefaultStepAndTheStepsThatRunComeFromTheRoles) {
  size_t defaults = 0;
  for (const FilterInfo& f : filterCatalogue())
    if (f.role.hdrDefault) {
      ++defaults;
      EXPECT_TRUE(f.role.mapsTone) << f.name << ": the default must be a tone mapping";
      EXPECT_EQ(f.stage, FilterStage::Light) << f.name;
    }
  EXPECT_EQ(defaults, 1u);
  EXPECT_EQ(BandChain({}).rowsAround(), 0);
  EXPECT_FALSE(BandChain({}).takesHighDynamicRange());
  EXPECT_EQ(BandChain({"none"}).rowsAround(), 0);
  EXPECT_TRUE(BandChain({"none"}).takesHighDynamicRange());
  EXPECT_TRUE(BandChain({"exposure=-3"}).takesHighDynamicRange()) << "a step that maps the tone";
  EXPECT_FALSE(BandChain({"gamma=2", "invert"}).takesHighDynamicRange());
  EXPECT_EQ(BandChain({"none", "none"}).rowsAround(), 0);
  EXPECT_EQ(BandChain({"none", "blur=2"}).rowsAround(), 8);
  EXPECT_TRUE(BandChain({"none", "blur=2"}).takesHighDynamicRange());
  EXPECT_EQ(BandChain({"gamma=2"}).rowsAround(), 0);
  EXPECT_EQ(BandChain({"blur=1", "gamma=2", "unsharp=sigma:0.5"}).rowsAround(), 4 + 2) << "the steps' rows add up";
  EXPECT_EQ(BandChain({"luminance=r:1,g:0,b:0"}).readerWeights()[0], 1.0f);
  EXPECT_THROW(BandChain({"tonemap"}), UserError) << "it needs the whole picture";
  EXPECT_THROW(BandChain({"sharpen"}), UserError) << "an unknown filter is the user's error";
}

TEST(Orientation, TheMapAndItsDomainAreThePictureAsShown) {
  TempDir dir;
  writeImage(dir / "r.tif", 6, 2, 1, std::vector<float>(12, 0.5f), OIIO::TypeDesc::FLOAT, {{"Orientation", 8}});
  ImportanceReport report;
  const ImportanceMap map = load(dir / "r.tif", {}, ColorMode::Luminance, &report)[0];
  EXPECT_EQ(map.width(), 2);
  EXPECT_EQ(map.height(), 6);
  EXPECT_EQ(report.sourceHeight, 6);
  EXPECT_DOUBLE_EQ(map.domain.referenceSize, 6);
}

TEST(Chain, RunsOnlyWhatItNamesInTheGivenOrder) {
  TempDir dir;
  writeImage(dir / "g.exr", 1, 1, 1, {0.5f}, OIIO::TypeDesc::FLOAT);
  // darkness 0.5 -> gamma 2 -> 0.25 -> invert -> 0.75; the other order: 0.5 -> 0.5 -> 0.25.
  EXPECT_NEAR(load(dir / "g.exr", {"gamma=2", "invert"})[0].values.at(0, 0), 0.75f, 1e-6f);
  EXPECT_NEAR(load(dir / "g.exr", {"invert", "gamma=2"})[0].values.at(0, 0), 0.25f, 1e-6f);
}

TEST(Chain, AFilterThatDoesNotFitTheImageNamesTheFile) {
  TempDir dir;
  writeImage(dir / "g.exr", 4, 4, 1, std::vector<float>(16, 0.5f), OIIO::TypeDesc::FLOAT);
  try {
    load(dir / "g.exr", {"crop=x:9"});
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "g.exr") + ": filter crop:", 0), 0u) << e.what();
  }
}

TEST(Chain, ALightFilterAfterAnImportanceFilterIsAUserError) {
  TempDir dir;
  writeImage(dir / "g.exr", 1, 1, 1, {0.5f}, OIIO::TypeDesc::FLOAT);
  EXPECT_THROW(load(dir / "g.exr", {"gamma=2", "exposure=1"}), UserError);
  EXPECT_THROW(load(dir / "g.exr", {"blurr"}), UserError);
}

TEST(Inks, RgbGivesCyanMagentaYellowFromTheChannels) {
  TempDir dir;
  writeImage(dir / "c.exr", 1, 1, 3, {0.2f, 0.5f, 0.9f}, OIIO::TypeDesc::FLOAT);
  const std::vector<ImportanceMap> maps = load(dir / "c.exr", {"gamma=1"}, ColorMode::Rgb);
  ASSERT_EQ(maps.size(), 3u);
  EXPECT_EQ(maps[0].name, "cyan");
  EXPECT_EQ(maps[2].name, "yellow");
  EXPECT_NEAR(maps[0].values.at(0, 0), 0.8f, 1e-6f);
  EXPECT_NEAR(maps[1].values.at(0, 0), 0.5f, 1e-6f);
  EXPECT_NEAR(maps[2].values.at(0, 0), 0.1f, 1e-6f);
  EXPECT_EQ(maps[1].inkRgb[0], 1);
  EXPECT_EQ(maps[1].inkRgb[1], 0);
}

// The maps carry the names and colours of the one list of inks (inksOf),
// which the main command also names the --save-importance files by.
TEST(Inks, MapsAreNamedAndColouredByTheModesInks) {
  TempDir dir;
  writeImage(dir / "c.exr", 1, 1, 3, {0.2f, 0.5f, 0.9f}, OIIO::TypeDesc::FLOAT);
  for (ColorMode mode : {ColorMode::Luminance, ColorMode::Rgb, ColorMode::Cmyk}) {
    const std::vector<ImportanceMap> maps = load(dir / "c.exr", {}, mode);
    const std::vector<Ink> inks = inksOf(mode);
    const std::vector<std::string> names = inkNames(mode);
    ASSERT_EQ(maps.size(), inks.size());
    ASSERT_EQ(names.size(), inks.size());
    for (size_t i = 0; i < maps.size(); ++i) {
      EXPECT_EQ(maps[i].name, names[i]);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(maps[i].inkRgb[c], inks[i].rgb[c]) << names[i];
    }
  }
  EXPECT_EQ(inkNames(ColorMode::Cmyk), (std::vector<std::string>{"cyan", "magenta", "yellow", "black"}));
  EXPECT_EQ(inkNames(ColorMode::Luminance), std::vector<std::string>{"ink"});
}

// Full grey-component replacement for inks that overlap independently: black
// 1 - max(R, G, B), each colour ink 1 - channel / max, so that the product
// (1 - c)(1 - k) of the inks' light is the channel again.
TEST(Inks, CmykPutsTheGreyPartIntoBlack) {
  TempDir dir;
  const float light[3] = {0.2f, 0.5f, 0.9f};
  writeImage(dir / "c.exr", 1, 1, 3, {light[0], light[1], light[2]}, OIIO::TypeDesc::FLOAT);
  const std::vector<ImportanceMap> maps = load(dir / "c.exr", {}, ColorMode::Cmyk);
  ASSERT_EQ(maps.size(), 4u);
  EXPECT_EQ(maps[3].name, "black");
  const float black = maps[3].values.at(0, 0);
  EXPECT_NEAR(black, 0.1f, 1e-6f);  // 1 - max(0.2, 0.5, 0.9)
  EXPECT_NEAR(maps[0].values.at(0, 0), 1 - 0.2f / 0.9f, 1e-6f);
  EXPECT_NEAR(maps[1].values.at(0, 0), 1 - 0.5f / 0.9f, 1e-6f);
  EXPECT_NEAR(maps[2].values.at(0, 0), 0.0f, 1e-6f);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR((1 - maps[static_cast<size_t>(c)].values.at(0, 0)) * (1 - black), light[c], 1e-6f) << c;
  for (size_t i = 1; i < maps.size(); ++i)  // each ink on its own part of the tiling
    EXPECT_NE(maps[i].domain.origin.x, maps[i - 1].domain.origin.x) << maps[i].name;
}

TEST(ZeroImportance, AWhiteImageGivesAZeroMapNotACrash) {
  TempDir dir;
  writeImage(dir / "w.png", 8, 8, 1, std::vector<float>(64, 1.0f), OIIO::TypeDesc::UINT8);
  const std::vector<ImportanceMap> maps = load(dir / "w.png", {"blur=2", "unsharp=1", "gamma=2", "dog"});
  EXPECT_EQ(cv::countNonZero(matOf(maps[0])), 0);
  saveImportance(maps[0], dir / "zero.png");
  EXPECT_EQ(cv::norm(readLinearImage(dir / "zero.png").pixels, cv::NORM_INF), 0);
  saveImportance(maps[0], dir / "zero.exr");
  EXPECT_EQ(cv::norm(readLinearImage(dir / "zero.exr").pixels, cv::NORM_INF), 0);
  const std::string message =
      testing::runStipple(testing::quoted(dir / "w.png") + " -o " + testing::quoted(dir / "w.csv")).err;
  EXPECT_NE(message.find("importance is zero everywhere"), std::string::npos) << message;
}

ImportanceMap knownMap(std::vector<float> values, int width) {
  ImportanceMap map;
  map.values = floatImageOf(cv::Mat(static_cast<int>(values.size()) / width, width, CV_32FC1, values.data()).clone());
  map.domain = SamplingDomain::forImage(map.width(), map.height());
  return map;
}

// The file read back as OpenImageIO gives it (floats, no decoding of ours).
cv::Mat readBack(const std::string& path, std::string* description = nullptr) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  cv::Mat values(spec.height, spec.width, CV_32FC1);
  EXPECT_EQ(spec.nchannels, 1);
  EXPECT_TRUE(in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, values.data));
  if (description) *description = spec.get_string_attribute("ImageDescription");
  return values;
}

TEST(SaveImportance, ExrKeepsTheFloatsExactly) {
  TempDir dir;
  const ImportanceMap map = knownMap({0.0f, 0.123456789f, 0.5f, 1.0f, 2.75f, 1e-7f}, 3);
  saveImportance(map, dir / "m.exr");
  EXPECT_EQ(cv::norm(readBack(dir / "m.exr"), matOf(map), cv::NORM_INF), 0);
}

// 16-bit linear: every value within half a step of 1/65535, and tagged linear so that
// stipple (and viewers) read it back as those numbers.
TEST(SaveImportance, PngIsSixteenBitLinear) {
  TempDir dir;
  const ImportanceMap map = knownMap({0.0f, 0.123456789f, 0.5f, 1.0f, 0.75f, 1e-3f}, 3);
  saveImportance(map, dir / "m.png");
  std::string description;
  EXPECT_LE(cv::norm(readBack(dir / "m.png", &description), matOf(map), cv::NORM_INF), 0.5 / 65535 + 1e-7);
  EXPECT_EQ(description, "stipple importance map: value = importance * 1");
  const LinearImage again = readLinearImage(dir / "m.png");
  EXPECT_EQ(again.decoding, "linear");
  EXPECT_EQ(again.bitsPerSample, 16);
}

TEST(SaveImportance, PngScalesAMapAboveOneAndSaysBy) {
  TempDir dir;
  const ImportanceMap map = knownMap({0.0f, 1.0f, 4.0f, 2.0f}, 2);
  saveImportance(map, dir / "m.png");
  std::string description;
  const cv::Mat saved = readBack(dir / "m.png", &description);
  EXPECT_LE(cv::norm(saved, matOf(map) / 4, cv::NORM_INF), 0.5 / 65535 + 1e-7);
  EXPECT_EQ(description, "stipple importance map: value = importance * 0.25");
  EXPECT_EQ(map.values.at(0, 1), 4.0f) << "the map itself, which is then sampled, stays as it was";
}

TEST(SaveImportance, OtherExtensionsAreRefusedAndNothingIsLeft) {
  TempDir dir;
  const ImportanceMap map = knownMap({0.5f}, 1);
  for (const std::string name : {"m.tif", "m.jpg", "m", "m.exr.txt"}) {
    EXPECT_THROW(saveImportance(map, dir / name), UserError) << name;
    EXPECT_THROW(importanceFileType(dir / name), UserError) << name;
  }
  EXPECT_EQ(importanceFileType(dir / "M.EXR"), ImportanceFileType::Exr);
  EXPECT_EQ(importanceFileType(dir / "m.Png"), ImportanceFileType::Png);
  EXPECT_TRUE(std::filesystem::is_empty(dir / ""));
}

// A crop first in the chain is done by the reader (no full-size buffer); it must give
// what the crop filter gives later in the chain ("luminance" first: a no-op on grey),
// in every orientation, for integer files and float files without the HDR default.
TEST(Chain, ALeadingCropReadDirectlyEqualsTheCropFilter) {
  TempDir dir;
  std::vector<float> noise(70 * 150);
  cv::Mat(150, 70, CV_32FC1, noise.data()) = testing::randomMap(70, 150, 3);
  const std::string crop = "crop=x:7,y:20,width:40,height:45";
  for (int orientation = 1; orientation <= 8; ++orientation) {
    for (const OIIO::TypeDesc type : {OIIO::TypeDesc::UINT8, OIIO::TypeDesc::FLOAT}) {
      const std::string path = (dir / std::to_string(orientation) + (type == OIIO::TypeDesc::FLOAT ? ".exr" : ".tif"));
      writeImage(path, 70, 150, 1, noise, type, {{"Orientation", orientation}});
      ImportanceReport direct, filtered;
      const ImportanceMap a = load(path, {"none", crop}, ColorMode::Luminance, &direct)[0];
      const ImportanceMap b = load(path, {"none", "luminance", crop}, ColorMode::Luminance, &filtered)[0];
      EXPECT_EQ(direct.steps.back(), crop + " (while reading)");
      EXPECT_EQ(filtered.steps.back(), crop);
      ASSERT_EQ(matOf(a).size(), matOf(b).size()) << path;
      EXPECT_EQ(cv::norm(matOf(a), matOf(b), cv::NORM_INF), 0) << path;
      EXPECT_EQ(a.domain.origin.x, b.domain.origin.x);
      EXPECT_EQ(a.domain.origin.y, b.domain.origin.y);
      EXPECT_EQ(a.domain.referenceSize, 150);
      EXPECT_EQ(direct.sourceWidth, filtered.sourceWidth);
    }
  }
  try {
    load(dir / "1.tif", {"crop=x:70"});
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "1.tif") + ": filter crop:", 0), 0u) << e.what();
  }
}

// A crop through the chain samples exactly the full image's points inside it,
// also after a resize has scaled the domain.
struct CropCase {
  std::vector<std::string> before;  // filters ahead of the crop
  double x, y, width, height;       // the crop, in the pixels it sees
};

class CropInvariance : public ::testing::TestWithParam<CropCase> {};

std::string cropSpec(const CropCase& c) {
  const auto whole = [](double v) { return std::to_string(static_cast<int>(v)); };
  return "crop=x:" + whole(c.x) + ",y:" + whole(c.y) + ",width:" + whole(c.width) + ",height:" + whole(c.height);
}

TEST_P(CropInvariance, TheCropSeesTheFullImagesPoints) {
  const CropCase c = GetParam();
  TempDir dir;
  std::vector<float> noise(64 * 48);
  cv::Mat(48, 64, CV_32FC1, noise.data()) = testing::randomMap(64, 48, 7);
  writeImage(dir / "n.exr", 64, 48, 1, noise, OIIO::TypeDesc::FLOAT);
  std::vector<std::string> cropped = c.before;
  cropped.push_back(cropSpec(c));
  const ImportanceMap full = load(dir / "n.exr", c.before)[0];
  const ImportanceMap crop = load(dir / "n.exr", cropped)[0];
  EXPECT_DOUBLE_EQ(crop.domain.origin.x, full.domain.origin.x + c.x);
  const SampleSet all = sampleByMagnitude(MaxPyramid(full.view()), 20000, full.domain);
  const SampleSet part = sampleByMagnitude(MaxPyramid(crop.view()), 20000, crop.domain);
  size_t inside = 0;
  for (const Sample& s : all.samples)
    inside += s.position.x >= c.x && s.position.x < c.x + c.width && s.position.y >= c.y &&
              s.position.y < c.y + c.height;
  EXPECT_GT(inside, 30u);
  EXPECT_EQ(part.samples.size(), inside);
}

INSTANTIATE_TEST_SUITE_P(Importance, CropInvariance,
                         ::testing::Values(CropCase{{}, 16, 8, 32, 24}, CropCase{{"resize=0.5"}, 8, 4, 16, 12},
                                           CropCase{{"resize=2", "blur=1"}, 40, 20, 50, 40}));

// --tone perceptual takes the pixel values as they are: a mid-grey photo (sRGB
// 0.45) gets 55 % ink instead of 1 - its linear light (83 %); colour channels too.
TEST(ImportanceSource, PerceptualToneIsOneMinusTheSrgbValue) {
  TempDir dir;
  const std::vector<float> encoded{0.0f, 0.2f, 0.45f, 0.7f, 1.0f, 0.45f, 0.3f, 0.9f};
  std::vector<float> rgb;
  for (float v : encoded) rgb.insert(rgb.end(), {v, v, v});
  writeImage(dir / "grey.png", 4, 2, 3, rgb, OIIO::TypeDesc::UINT16);
  ImportanceOptions options;
  options.tone = Tone::Perceptual;
  const ImportanceMap perceptualMap = loadImportance(dir / "grey.png", options).front();
  const ImportanceMap linearMap = load(dir / "grey.png").front();
  const cv::Mat perceptual = matOf(perceptualMap), linear = matOf(linearMap);
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(perceptual.at<float>(i / 4, i % 4), 1 - encoded[i], 1e-3) << "pixel " << i;
    EXPECT_NEAR(linear.at<float>(i / 4, i % 4), 1 - srgbToLinear(encoded[i]), 1e-3) << "pixel " << i;
  }
  EXPECT_NEAR(linear.at<float>(0, 2), 0.83, 0.01);
  options.colorMode = ColorMode::Rgb;
  const std::vector<ImportanceMap> inks = loadImportance(dir / "grey.png", options);
  ASSERT_EQ(inks.size(), 3u);
  for (const ImportanceMap& ink : inks) EXPECT_NEAR(ink.values.at(2, 0), 0.55, 1e-3) << ink.name;
}

}  // namespace
}  // namespace stipple
