#pragma once
// The tests' one helper header: temporary folders, running the command line (in this
// process, or as the built binary in a shell where the process is the point), writing
// synthetic images with OpenImageIO, small maps for the filter tests, random points.
// (tests/drawing_fixtures.hpp holds the drawings the render tests and benchmarks share.)
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "cli/program.hpp"
#include "core/geometry.hpp"
#include "core/metrics.hpp"
#include "filters/filter.hpp"
#include "util/pixel_limit.hpp"
#include "util/read_file.hpp"

namespace stipple::testing {

namespace fs = std::filesystem;

// A fresh folder, removed with its contents at the end of the scope. Its name holds the
// process id and a counter: ctest runs suites in parallel processes.
class TempDir {
 public:
  TempDir() {
    static std::atomic<unsigned> count{0};
    std::random_device rd;
    path_ = fs::temp_directory_path() / ("stipple-test-" + std::to_string(getpid()) + "-" + std::to_string(count++) +
                                         "-" + std::to_string(rd()));
    fs::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename().string());
    return names;
  }

 private:
  fs::path path_;
};

// A path in a folder of this process, removed when the test or benchmark binary exits.
inline std::string temporaryPath(const std::string& name) {
  static const TempDir folder;
  return folder / name;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline int lineCount(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// How often `what` occurs in `text` (marks of one kind in an SVG: "<ellipse").
inline size_t occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A path as one shell word. (Built by appending: GCC 12 warns falsely on "'" + s.)
inline std::string quoted(const std::string& s) {
  std::string q = "'";
  q += s;
  q += "'";
  return q;
}

struct RunResult {
  int exitCode = -1;
  std::string out, err;
};

// A shell command line run by /bin/sh, its output and errors captured, stdin /dev/null.
// For what only a process shows: signals, a closed or full stdout, the working folder,
// environment variables, the loaded libraries, pipes with a writer.
inline RunResult runCommand(const std::string& commandLine) {
  TempDir capture;
  const std::string command = commandLine + " >'" + (capture / "out") + "' 2>'" + (capture / "err") + "' </dev/null";
  const int status = std::system(command.c_str());
  RunResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(capture / "out");
  r.err = readFile(capture / "err");
  return r;
}

// The built stipple binary with `args` (shell words), as a user runs it.
inline RunResult runStippleProcess(const std::string& args) {
  return runCommand(std::string("'") + STIPPLE_EXE + "' " + args);
}

// The built binary with `args` under a file size limit of `blocks` (`ulimit -f`, SIGXFSZ
// ignored), so that its writes fail part way.
inline RunResult runStippleUnderFileLimit(const std::string& args, int blocks) {
  return runCommand("trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; '" + STIPPLE_EXE + "' " + args);
}

// `text` split into words as /bin/sh splits them: blanks, '...' and "..." quoting,
// backslash escapes. Anything else the shell would interpret is refused (the command
// then belongs in runStippleProcess).
inline std::vector<std::string> shellWords(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  bool inWord = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool wordStart = !inWord;
    if (c == ' ' || c == '\t') {
      if (inWord) words.push_back(word), word.clear(), inWord = false;
      continue;
    }
    inWord = true;
    if (c == '\'') {
      const size_t end = text.find('\'', i + 1);
      if (end == std::string::npos) throw std::invalid_argument("unterminated ' in: " + text);
      word += text.substr(i + 1, end - i - 1);
      i = end;
    } else if (c == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\' && i + 1 < text.size() && std::string("\"\\$`").find(text[i + 1]) != std::string::npos) ++i;
        else if (text[i] == '$' || text[i] == '`') throw std::invalid_argument("expansion in: " + text);
        word += text[i];
      }
      if (i >= text.size()) throw std::invalid_argument("unterminated \" in: " + text);
    } else if (c == '\\' && i + 1 < text.size()) {
      word += text[++i];
    } else if (std::string("|&;<>()$`*?[\n").find(c) != std::string::npos || (wordStart && (c == '#' || c == '~'))) {
      throw std::invalid_argument(std::string("shell syntax '") + c + "' in: " + text + " (use runStippleProcess)");
    } else {
      word += c;
    }
  }
  if (inWord) words.push_back(word);
  return words;
}

// Points file descriptor `fd` at `path` until the end of the scope.
class RedirectedFd {
 public:
  RedirectedFd(int fd, const std::string& path, int flags) : fd_(fd), saved_(dup(fd)) {
    const int file = open(path.c_str(), flags, 0600);
    if (saved_ < 0 || file < 0 || dup2(file, fd) < 0) throw std::runtime_error("cannot redirect to " + path);
    close(file);
  }
  RedirectedFd(const RedirectedFd&) = delete;
  RedirectedFd& operator=(const RedirectedFd&) = delete;
  ~RedirectedFd() {
    dup2(saved_, fd_);
    close(saved_);
  }

 private:
  int fd_, saved_;
};

// How long a named pipe is waited for, for one scope (the default is 10 s; a
// test of the wait need not spend it).
struct PipeWait {
  explicit PipeWait(double seconds) { setPipeWaitSeconds(seconds); }
  ~PipeWait() { setPipeWaitSeconds(kDefaultPipeWaitSeconds); }
};

// The command line `args` (shell words) run in this process, as main() runs it
// (cli/program.hpp): standard output and errors captured, stdin /dev/null, the exit code
// as the shell would see it. The settings a run leaves in globals are restored after.
inline RunResult runStipple(const std::string& args) {
  std::vector<std::string> words = shellWords(args);
  words.insert(words.begin(), "stipple");
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const double limit = pixelLimit(), wait = pipeWaitSeconds();
  TempDir capture;
  RunResult r;
  std::cout.flush(), std::fflush(stdout), std::fflush(stderr);
  {
    const RedirectedFd in(STDIN_FILENO, "/dev/null", O_RDONLY);
    const RedirectedFd out(STDOUT_FILENO, capture / "out", O_WRONLY | O_CREAT | O_TRUNC);
    const RedirectedFd err(STDERR_FILENO, capture / "err", O_WRONLY | O_CREAT | O_TRUNC);
    r.exitCode = runProgram(static_cast<int>(words.size()), argv.data()) & 0xff;
    std::cout.flush(), std::cerr.flush(), std::fflush(stdout), std::fflush(stderr);
  }
  std::cout.clear(), std::cerr.clear(), std::clearerr(stdout), std::clearerr(stdin);
  setPixelLimit(limit), setPipeWaitSeconds(wait);
  r.out = readFile(capture / "out");
  r.err = readFile(capture / "err");
  return r;
}

// Writes samples (row-major, `channels` interleaved, given as floats) with OpenImageIO,
// in the format the extension names, stored as `format`, with integer attributes.
inline void writeImage(const std::string& path, int w, int h, int channels, const std::vector<float>& pixels,
                       OIIO::TypeDesc format = OIIO::TypeDesc::UINT8,
                       const std::vector<std::pair<std::string, int>>& intAttributes = {}) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error("cannot create " + path + ": " + OIIO::geterror());
  OIIO::ImageSpec spec(w, h, channels, format);
  for (const auto& [name, value] : intAttributes) spec.attribute(name, value);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close())
    throw std::runtime_error("cannot write " + path + ": " + out->geterror());
}

inline std::string samplePath(const std::string& name) { return std::string(STIPPLE_SOURCE_DIR) + "/samples/" + name; }

// Small maps for the filter and importance tests.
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

// Rows [y0, y1) of `spec` run on `whole`, computed as a streamed run does: the step
// run on those rows alone with `around` more on each side (as far as `whole` has them),
// which are cut away after.
inline cv::Mat filteredRows(const std::string& spec, const cv::Mat& whole, int y0, int y1, int around) {
  const int top = std::max(0, y0 - around), bottom = std::min(whole.rows, y1 + around);
  const cv::Mat window = filtered(spec, whole.rowRange(top, bottom).clone()).pixels;
  return window.rowRange(y0 - top, window.rows - (bottom - y1));
}

// What the filter declares of itself for streamed runs holds on `whole`: every band of
// 1, 7 and (its rows around + 5) rows, run with its declared rows around, is the same
// rows of the whole run bit for bit; and the declared rows are all needed: a row fewer
// changes a band in the middle.
inline void expectStreamsAsDeclared(const std::string& spec, const cv::Mat& whole) {
  const FilterStep step = parseFilterSpec(spec);
  const BandStreaming& streaming = step.info->role.streaming;
  ASSERT_NE(streaming.kind, BandStreaming::Kind::WholePicture) << spec;
  const int around = streaming.kind == BandStreaming::Kind::RowsAround ? streaming.rowsAround(step.args) : 0;
  const cv::Mat all = filtered(spec, whole.clone()).pixels;
  for (const int rows : {1, 7, around + 5})
    for (int y0 = 0; y0 < whole.rows; y0 += rows) {
      const int y1 = std::min(whole.rows, y0 + rows);
      const cv::Mat band = filteredRows(spec, whole, y0, y1, around);
      ASSERT_EQ(band.size(), cv::Size(whole.cols, y1 - y0)) << spec;
      EXPECT_EQ(cv::norm(band, all.rowRange(y0, y1), cv::NORM_INF), 0) << spec << ", rows " << y0 << " to " << y1;
    }
  if (around == 0) return;
  const int middle = whole.rows / 2;
  ASSERT_GT(middle - around, 0) << "a map taller than the rows around a band on both sides";
  const cv::Mat fewer = filteredRows(spec, whole, middle, middle + 1, around - 1);
  EXPECT_GT(cv::norm(fewer, all.rowRange(middle, middle + 1), cv::NORM_INF), 0) << spec << ": a row fewer is enough";
}

// Uniform random (white-noise) points, reproducible by seed.
inline std::vector<Vec2> whiteNoise(size_t n, Rect r, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(r.x0, r.x1), uy(r.y0, r.y1);
  std::vector<Vec2> points(n);
  for (Vec2& p : points) p = {ux(rng), uy(rng)};
  return points;
}

// Expects the density of `points` in a band `band` px wide along each edge of a w x h
// image within `tolerance` of the image's mean (edgeBandDensity: 1 = its share); prints
// the four and returns the worst abs(d - 1).
inline double expectEveryBorderBandNear(const std::vector<Vec2>& points, int w, int h, double band, double tolerance) {
  const auto d = edgeBandDensity(points, {0, 0, static_cast<double>(w), static_cast<double>(h)}, band);
  std::printf("%d x %d, %zu points: band density top %.3f bottom %.3f left %.3f right %.3f\n", w, h, points.size(), d[0],
              d[1], d[2], d[3]);
  double worst = 0;
  for (const double e : d) {
    worst = std::max(worst, std::abs(e - 1));
    EXPECT_NEAR(e, 1, tolerance) << w << " x " << h << ", " << points.size() << " points";
  }
  return worst;
}

}  // namespace stipple::testing
