// Filters in streamed runs (--band-rows): each band's importance is computed from its
// rows and the rows its filters read around them (BandChain), and equals the same rows
// of the in-memory map bit for bit, so the streamed run's points are the in-memory run's.
// Filters that need the whole picture are refused in one line, naming them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "io/image_input.hpp"
#include "model_cv/importance_mat.hpp"
#include "pipeline/importance_source.hpp"
#include "test_support.hpp"

namespace stipple {
namespace {

using testing::quoted;
using testing::readFile;
using testing::runStipple;
using testing::TempDir;

constexpr int kWidth = 150, kHeight = 110;

// 16-bit RGB: waves in red and green, a sharp disc in blue (edges for dog and unsharp).
std::string writeWaves(const TempDir& dir) {
  std::vector<float> pixels(static_cast<size_t>(kWidth) * kHeight * 3);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      float* p = &pixels[(static_cast<size_t>(y) * kWidth + x) * 3];
      p[0] = static_cast<float>(0.5 + 0.4 * std::sin(x / 7.0 + y / 11.0));
      p[1] = static_cast<float>(0.5 + 0.4 * std::cos(x / 5.0 - y / 9.0));
      p[2] = std::hypot(x - 90, y - 50) < 30 ? 0.1f : 0.9f;
    }
  const std::string path = dir / "waves.png";
  testing::writeImage(path, kWidth, kHeight, 3, pixels, OIIO::TypeDesc::UINT16);
  return path;
}

// Every filter that declares itself streamable, with parameters that change the map;
// a chain of a halo step and a pointwise one; --tone perceptual under a halo step.
const std::vector<std::vector<std::string>>& streamedChains() {
  static const std::vector<std::vector<std::string>> chains{
      {"none"}, {"luminance=r:1,g:0,b:0"}, {"exposure=0.7"}, {"gamma=1.7"}, {"brightness=0.1"},
      {"contrast=factor:1.6,pivot:0.4"}, {"levels=black:0.1,white:0.8"}, {"invert"}, {"blur=2.5"},
      {"unsharp=sigma:1.5,amount:2"}, {"dog=sigma:1,ratio:2"}, {"blur=1.5", "gamma=2"},
      {"luminance=r:0,g:1,b:0", "unsharp=1", "blur=0.8", "invert"}};
  return chains;
}

std::string filterArgs(const std::vector<std::string>& chain) {
  std::string args;
  for (const std::string& spec : chain) args += " --filter " + spec;
  return args;
}

// Band heights 1, 7, and one larger than the rows the chain reads around a band.
std::vector<int> bandHeights(const std::vector<std::string>& chain) {
  return {1, 7, BandChain(chain).rowsAround() + 13};
}

// The CSV's lines after the header, sorted: a streamed run writes them band by band.
std::vector<std::string> sortedLines(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  std::sort(lines.begin(), lines.end());
  return lines;
}

TEST(StreamedFilters, EveryStreamableFilterIsTestedAndEveryOtherRefused) {
  for (const FilterInfo& f : filterCatalogue()) {
    const bool streams = f.role.streaming.kind != BandStreaming::Kind::WholePicture;
    size_t chains = 0;
    for (const auto& chain : streamedChains())
      chains += std::any_of(chain.begin(), chain.end(), [&](const std::string& s) { return s.rfind(f.name, 0) == 0; });
    if (streams) {
      EXPECT_GT(chains, 0u) << f.name << " streams but no chain here runs it";
    }
    EXPECT_EQ(streams, f.name != "tonemap" && f.name != "resize" && f.name != "crop") << f.name;
  }
}

// The chain on every band, read as BandSource reads it, is the in-memory map's rows.
TEST(StreamedFilters, EveryBandsImportanceIsTheWholeMapsRowsBitForBit) {
  TempDir dir;
  const std::string path = writeWaves(dir);
  for (const auto& chain : streamedChains())
    for (const Tone tone : {Tone::Linear, Tone::Perceptual}) {
      ImportanceOptions options;
      options.filters = chain;
      options.tone = tone;
      const std::vector<ImportanceMap> whole = loadImportance(path, options);
      const cv::Mat map = matOf(whole.front());
      const BandChain bandChain(chain);
      const int around = bandChain.rowsAround();
      ReadOptions read;
      read.luminanceWeights = bandChain.readerWeights();
      const auto bands = openImageBands(path, read, kHeight);
      for (const int rows : bandHeights(chain))
        for (int y0 = 0; y0 < kHeight; y0 += rows) {
          const int y1 = std::min(kHeight, y0 + rows);
          const int top = std::max(0, y0 - around), bottom = std::min(kHeight, y1 + around);
          const cv::Mat band = bandChain.importance(bands->rows(top, bottom).pixels, tone, y0 - top, bottom - y1, path);
          ASSERT_EQ(band.size(), cv::Size(kWidth, y1 - y0));
          EXPECT_EQ(cv::norm(band, map.rowRange(y0, y1), cv::NORM_INF), 0)
              << filterArgs(chain) << ", bands of " << rows << ", rows " << y0 << " to " << y1;
        }
    }
}

// The streamed CSV has the in-memory CSV's lines (in band order), with the table's
// look around each point (-n with the LUT) and without it (-m, --no-lut).
TEST(StreamedFilters, StreamedRunsEqualTheInMemoryRun) {
  TempDir dir;
  const std::string image = quoted(writeWaves(dir));
  std::vector<std::string> cases;
  for (const auto& chain : streamedChains()) cases.push_back(filterArgs(chain));
  cases.push_back(" --gamma 1.8 --invert");  // the shorthands: filters appended to the chain
  cases.push_back(" --filter blur=2 --no-lut -m 45000");
  for (const std::string& args : cases) {
    const std::string run = image + args + (args.find(" -m ") == std::string::npos ? " -n 2000" : "") + " --relax 0 -o ";
    ASSERT_EQ(runStipple(run + quoted(dir / "memory.csv")).exitCode, 0) << args;
    const std::vector<std::string> memory = sortedLines(readFile(dir / "memory.csv"));
    ASSERT_GT(memory.size(), 1000u) << args;
    std::vector<std::string> chain;
    for (size_t at = args.find("--filter "); at != std::string::npos; at = args.find("--filter ", at + 1))
      chain.push_back(args.substr(at + 9, args.find(' ', at + 9) - at - 9));
    for (const int rows : bandHeights(chain)) {
      const auto r = runStipple(run + quoted(dir / "streamed.csv") + " --band-rows " + std::to_string(rows));
      ASSERT_EQ(r.exitCode, 0) << args << ": " << r.err;
      EXPECT_TRUE(sortedLines(readFile(dir / "streamed.csv")) == memory) << args << ", bands of " << rows << " rows";
    }
  }
}

// HDR light streams when a step maps its tone (exposure) or turns the defaults off, as
// in memory, where no automatic tone mapping then runs; otherwise it is refused.
TEST(StreamedFilters, HdrLightStreamsWithExposure) {
  TempDir dir;
  std::vector<float> pixels(static_cast<size_t>(kWidth) * kHeight);
  for (size_t i = 0; i < pixels.size(); ++i)
    pixels[i] = static_cast<float>(4 + 3.5 * std::sin(static_cast<double>(i % kWidth) / 6 + static_cast<double>(i / kWidth) / 8));
  const std::string image = dir / "bright.exr";
  testing::writeImage(image, kWidth, kHeight, 1, pixels, OIIO::TypeDesc::FLOAT);
  const std::string run = quoted(image) + " --filter exposure=-3 --filter blur=1.2 -n 2000 --relax 0 -o ";
  ASSERT_EQ(runStipple(run + quoted(dir / "memory.csv")).exitCode, 0);
  const auto r = runStipple(run + quoted(dir / "streamed.csv") + " --band-rows 9");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(sortedLines(readFile(dir / "streamed.csv")) == sortedLines(readFile(dir / "memory.csv")));
  const auto refused = runStipple(quoted(image) + " --filter blur=1.2 -n 2000 --relax 0 --band-rows 9 -o " +
                                  quoted(dir / "refused.csv"));
  EXPECT_NE(refused.exitCode, 0);
  EXPECT_NE(refused.err.find("cannot tone map the whole picture"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "refused.csv"));
}

// A filter that needs the whole picture is named, with its reason, in one line, and
// nothing is written; also after streamable steps.
TEST(StreamedFilters, FiltersThatNeedTheWholePictureAreRefusedInOneLine) {
  TempDir dir;
  const std::string image = quoted(writeWaves(dir));
  for (const auto& [args, spec, says] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"--filter tonemap=log", "tonemap=log", "peak"},
           {"--filter exposure=1 --filter tonemap=reinhard", "tonemap=reinhard", "peak"},
           {"--filter resize=0.5", "resize=0.5", "size"},
           {"--filter blur=2 --filter crop=x:0,y:10", "crop=x:0,y:10", "frame"}}) {
    const auto r = runStipple(image + " " + args + " -n 2000 --relax 0 --band-rows 16 -o " + quoted(dir / "a.csv"));
    EXPECT_NE(r.exitCode, 0) << args;
    EXPECT_NE(r.err.find("a streamed run (--band-rows) cannot run --filter " + spec + ": "), std::string::npos)
        << args << ": " << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
  }
  EXPECT_EQ(dir.files(), std::vector<std::string>{"waves.png"});
}

}  // namespace
}  // namespace stipple
