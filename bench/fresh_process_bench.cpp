// Speed as a user meets it, each run a fresh process: the sampler's first call
// at 10^6 and 10^7 points (the first touch of its memory included: the child
// is `stipple_bench --fresh-sample N`, see sampler_bench.cpp), and a 12 MP JPEG
// end to end (`stipple photo.jpg -n N -o out.{png,svg,csv}`, one thread, at the default
// --relax 3 and at --relax 0), with the child's CPU time beside the wall time.
//
// To compare with another build side by side in the same run, name its binaries in
// STIPPLE_FRESH_OTHER_BENCH (a stipple_bench, or any program taking --fresh-sample N
// and printing the call's seconds) and STIPPLE_FRESH_OTHER_EXE (a stipple): they
// are measured too, as .../other.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

// Runs `exe args...` and returns its standard output; `ok` is false unless it exits with 0.
// `cpuSeconds`, when given, receives the child's user + system time (wait4): on a shared
// machine the wall time of a child includes the other processes' share of the cores.
std::string runForOutput(const std::string& exe, const std::vector<std::string>& args, bool& ok,
                         double* cpuSeconds = nullptr) {
  std::vector<char*> argv{const_cast<char*>(exe.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int out[2];
  ok = false;
  if (pipe(out) != 0) return {};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(out[0], buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<size_t>(n));
  close(out[0]);
  int status = 0;
  rusage usage{};
  ok = failed == 0 && wait4(pid, &status, 0, &usage) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (cpuSeconds)
    *cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                  1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return text;
}

std::string thisExecutable() { return fs::read_symlink("/proc/self/exe").string(); }

// The sampler's first call in a fresh process: the child's own timing of that call,
// wall seconds and then (where the child prints them) its CPU seconds.
void freshSampler(benchmark::State& state, const std::string& exe) {
  const auto count = static_cast<size_t>(state.range(0));
  double total = 0, totalCpu = 0;
  for (auto _ : state) {
    bool ok = false;
    std::istringstream printed(runForOutput(exe, {"--fresh-sample", std::to_string(count)}, ok));
    double seconds = 0, cpu = 0;
    if (!ok || !(printed >> seconds)) return state.SkipWithError((exe + " --fresh-sample failed").c_str());
    state.SetIterationTime(seconds);
    total += seconds;
    totalCpu += printed >> cpu ? cpu : 0;
  }
  const double points = static_cast<double>(count) * static_cast<double>(state.iterations());
  state.counters["points_per_s"] = points / total;
  if (totalCpu > 0) state.counters["points_per_cpu_s"] = points / totalCpu;
}

// A 12 MP JPEG (4000 x 3000) made once in the temporary folder from a photo of
// scikit-image's data (Debian's python3-skimage), upscaled; empty if there is none.
const std::string& twelveMegapixelJpeg() {
  static const std::string path = [] {
    const fs::path out = fs::temp_directory_path() / "stipple-bench-12mp.jpg";
    if (fs::exists(out)) return out.string();
    for (const char* source : {"/usr/lib/python3/dist-packages/skimage/data/coffee.png",
                               "/usr/lib/python3/dist-packages/skimage/data/astronaut.png"}) {
      if (!fs::exists(source)) continue;
      const OIIO::ImageBuf photo(source);
      OIIO::ImageSpec spec(4000, 3000, 3, OIIO::TypeDesc::UINT8);
      OIIO::ImageBuf large(spec);
      if (OIIO::ImageBufAlgo::resize(large, photo) && large.write(out.string())) return out.string();
    }
    return std::string();
  }();
  return path;
}

// `relax`: the default 3 (the cost a user meets), or 0 (everything but the relaxation).
void endToEnd(benchmark::State& state, const std::string& exe, const std::string& extension, unsigned relax) {
  const std::string& input = twelveMegapixelJpeg();
  if (input.empty()) return state.SkipWithError("no 12 MP photo: python3-skimage's data is missing");
  const std::string output = (fs::temp_directory_path() / ("stipple-bench-e2e" + extension)).string();
  const std::string points = std::to_string(state.range(0));
  double cpu = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    bool ok = false;
    double childCpu = 0;
    runForOutput(exe, {input, "-n", points, "-j", "1", "--relax", std::to_string(relax), "-o", output}, ok, &childCpu);
    if (!ok) return state.SkipWithError((exe + " failed on the 12 MP photo").c_str());
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    cpu += childCpu;
  }
  state.counters["bytes"] = static_cast<double>(fs::file_size(output));
  state.counters["cpu_ms"] = 1e3 * cpu / static_cast<double>(state.iterations());
}

void registerFor(const std::string& label, const std::string& bench, const std::string& exe) {
  if (!bench.empty())
    benchmark::RegisterBenchmark(("BM_FreshSampler/" + label).c_str(), freshSampler, bench)
        ->Arg(1'000'000)->Arg(10'000'000)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
  if (exe.empty()) return;
  for (const unsigned relax : {3u, 0u})
    for (const char* extension : {".png", ".svg", ".csv"}) {
      const std::string name = "BM_EndToEnd12MP/" + label + "/" + (extension + 1) + (relax == 3 ? "" : "/relax0");
      benchmark::RegisterBenchmark(name.c_str(), endToEnd, exe, std::string(extension), relax)
          ->Arg(100)->Arg(100'000)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
    }
}

const bool registered = [] {
  registerFor("built", thisExecutable(), STIPPLE_EXE);
  const char* bench = std::getenv("STIPPLE_FRESH_OTHER_BENCH");
  const char* exe = std::getenv("STIPPLE_FRESH_OTHER_EXE");
  if ((bench && *bench) || (exe && *exe)) registerFor("other", bench ? bench : "", exe ? exe : "");
  return true;
}();

}  // namespace
