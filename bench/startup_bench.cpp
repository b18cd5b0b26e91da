// Start-up as a user meets it: a fresh process running `stipple --version` (and `list`),
// spawned and waited for in the loop; and an image run that reads the sample PNG, or the
// same picture as a JPEG, and writes 10 points as CSV (BM_StartupPng, BM_StartupJpeg). Counters: "child_cpu_ms", the child's user + system
// time a run (what the wall time is on an idle machine, less the waits for the disk);
// "libraries", what the dynamic loader initialised in one run (LD_DEBUG=files).
//
// To compare with another build side by side in the same run, name its binary in
// STIPPLE_STARTUP_OTHER (e.g. STIPPLE_STARTUP_OTHER=/tmp/old/stipple): it is measured too,
// as BM_Startup*/other.
#include <OpenImageIO/imageio.h>
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

extern char** environ;

namespace {

// Runs `exe args...` with output to /dev/null and `extraEnv` added; its exit status.
int runQuietly(const std::string& exe, const std::vector<std::string>& args, const std::vector<std::string>& extraEnv = {}) {
  std::vector<char*> argv{const_cast<char*>(exe.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (char** e = environ; *e != nullptr; ++e) envp.push_back(*e);
  for (const std::string& e : extraEnv) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (failed != 0 || waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The objects the loader initialised in one run (its "calling init:" lines).
int librariesLoaded(const std::string& exe, const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("stipple-startup-" + std::to_string(std::random_device{}()));
  fs::create_directories(dir);
  if (runQuietly(exe, args, {"LD_DEBUG=files", "LD_DEBUG_OUTPUT=" + (dir / "ld").string()}) != 0) return -1;
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line);) count += line.find("calling init: ") != std::string::npos;
  }
  fs::remove_all(dir);
  return count;
}

double childrenCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

void startup(benchmark::State& state, const std::string& exe, const std::vector<std::string>& args) {
  const double cpuBefore = childrenCpuSeconds();
  for (auto _ : state)
    if (runQuietly(exe, args) != 0) return state.SkipWithError((exe + " failed").c_str());
  state.counters["child_cpu_ms"] = benchmark::Counter((childrenCpuSeconds() - cpuBefore) * 1e3,
                                                      benchmark::Counter::kAvgIterations);
  state.counters["libraries"] = librariesLoaded(exe, args);
}

// The sample as a JPEG (quality 90) and a place for the points, in a folder of this process.
struct ImageRunFiles {
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("stipple-startup-images-" + std::to_string(getpid()));
  std::string png = std::string(STIPPLE_SOURCE_DIR) + "/samples/camera.png";
  std::string jpeg = (dir / "camera.jpg").string(), points = (dir / "points.csv").string();
  ImageRunFiles() {
    std::filesystem::create_directories(dir);
    auto in = OIIO::ImageInput::open(png);
    std::vector<unsigned char> pixels;
    if (in) pixels.resize(static_cast<size_t>(in->spec().width) * in->spec().height * in->spec().nchannels);
    // A bare header: no Exif (which the binary's JPEG reader leaves to the module).
    OIIO::ImageSpec spec = in ? OIIO::ImageSpec(in->spec().width, in->spec().height, in->spec().nchannels,
                                                OIIO::TypeDesc::UINT8)
                              : OIIO::ImageSpec();
    spec.attribute("Compression", "jpeg:90");
    auto out = OIIO::ImageOutput::create(jpeg);
    if (!in || !in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data()) || !out ||
        !out->open(jpeg, spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) || !out->close())
      jpeg.clear();
  }
  ~ImageRunFiles() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
};

const ImageRunFiles& imageRunFiles() {
  static const ImageRunFiles files;
  return files;
}

void registerFor(const std::string& label, const std::string& exe) {
  benchmark::RegisterBenchmark(("BM_StartupVersion/" + label).c_str(), startup, exe, std::vector<std::string>{"--version"})
      ->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark(("BM_StartupList/" + label).c_str(), startup, exe, std::vector<std::string>{"list"})
      ->Unit(benchmark::kMillisecond)->UseRealTime();
  const ImageRunFiles& files = imageRunFiles();
  for (const auto& [name, input] : {std::pair{"BM_StartupPng/", files.png}, std::pair{"BM_StartupJpeg/", files.jpeg}})
    benchmark::RegisterBenchmark((name + label).c_str(), startup, exe,
                                 std::vector<std::string>{input, "-n", "10", "-o", files.points})
        ->Unit(benchmark::kMillisecond)->UseRealTime();
}

const bool registered = [] {
  registerFor("built", STIPPLE_EXE);
  if (const char* other = std::getenv("STIPPLE_STARTUP_OTHER"); other != nullptr && *other != '\0')
    registerFor("other", other);
  return true;
}();

}  // namespace
