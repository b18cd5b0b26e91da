#include "cli/program.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <mutex>
#include <new>
#include <string>
#include <string_view>

#include "cli/app.hpp"
#include "util/atomic_file.hpp"

namespace stipple {
namespace {

// OpenImageIO 2.4's PNG reader records libpng's errors (stipple reports them, on one
// line with the file name) but lets libpng print them too ("libpng error: ..."), once
// per strip read. C stdio's stderr gets a line filter that drops those lines;
// std::cerr, bound to the original stream at start-up, is not affected.
std::string g_pending;

ssize_t writeFiltered(void*, const char* data, size_t size) {
  // Called from C code (stdio), which an exception must not cross: with no memory for
  // the buffer, the text goes out unfiltered.
  try {
    g_pending.append(data, size);
  } catch (const std::bad_alloc&) {
    return write(STDERR_FILENO, data, size);
  }
  for (size_t end; (end = g_pending.find('\n')) != std::string::npos; g_pending.erase(0, end + 1)) {
    const bool fromLibpng = g_pending.rfind("libpng error: ", 0) == 0 || g_pending.rfind("libpng warning: ", 0) == 0;
    if (!fromLibpng && write(STDERR_FILENO, g_pending.data(), end + 1) < 0) break;
  }
  // A partial line that cannot become libpng's goes out now (it may never be ended).
  const std::string_view tag = "libpng ";
  const size_t n = std::min(tag.size(), g_pending.size());
  if (n > 0 && std::string_view(g_pending).substr(0, n) != tag.substr(0, n)) {
    if (write(STDERR_FILENO, g_pending.data(), g_pending.size()) >= 0) g_pending.clear();
  }
  return static_cast<ssize_t>(size);
}

void filterLibraryStderr() {
  cookie_io_functions_t io{};
  io.write = writeFiltered;
  if (FILE* filtered = fopencookie(nullptr, "w", io)) {
    setvbuf(filtered, nullptr, _IOLBF, 0);
    stderr = filtered;
  }
}

}  // namespace

int runProgram(int argc, char** argv) {
  static std::once_flag installed;
  std::call_once(installed, [] {
    filterLibraryStderr();
    installTemporaryCleanup();
  });
  int status = 1;
  try {
    status = runCommandLine(argc, argv);
  } catch (const std::bad_alloc&) {  // no memory even for the error's line: a fixed one
    const char line[] = "stipple: not enough memory\n";
    if (write(STDERR_FILENO, line, sizeof line - 1) < 0) return 1;
    return 1;
  }
  // What went to standard output must have arrived (a full disk, a closed stdout).
  if (!std::cout.flush() || std::fflush(stdout) != 0) {
    std::cerr << "stipple: cannot write standard output: " << std::strerror(errno) << '\n';
    return status ? status : 1;
  }
  return status;
}

}  // namespace stipple
