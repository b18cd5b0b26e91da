#pragma once
// Shared helpers of the tests: temporary folders, running the built binary,
// writing synthetic images with OpenImageIO.
#include <OpenImageIO/imageio.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace stipple::testing {

namespace fs = std::filesystem;

// A fresh folder, removed with its contents at the end of the scope.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = fs::temp_directory_path() / ("stipple-test-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path_);
  }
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

struct RunResult {
  int exitCode = -1;
  std::string out, err;
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command line, capturing its output and errors.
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

// Runs the built stipple binary with `args` (a shell-quoted string).
inline RunResult runStipple(const std::string& args) {
  return runCommand(std::string("'") + STIPPLE_EXE + "' " + args);
}

// A path as one shell word. (Built by appending: GCC 12 warns falsely on "'" + s.)
inline std::string quoted(const std::string& s) {
  std::string q = "'";
  q += s;
  q += "'";
  return q;
}

inline int lineCount(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// Writes pixels (row-major, `channels` interleaved floats) in the file's own format.
inline void writeImage(const std::string& path, int w, int h, int channels, const std::vector<float>& pixels,
                       OIIO::TypeDesc format = OIIO::TypeDesc::UINT8) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error("cannot create " + path);
  OIIO::ImageSpec spec(w, h, channels, format);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close())
    throw std::runtime_error("cannot write " + path + ": " + out->geterror());
}

inline std::string samplePath(const std::string& name) { return std::string(STIPPLE_SOURCE_DIR) + "/samples/" + name; }

}  // namespace stipple::testing
