#include "util/read_file.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>

#include "util/error.hpp"

namespace stipple {

namespace {

std::atomic<double> g_pipeWaitSeconds{kDefaultPipeWaitSeconds};

// Closes the descriptor on every way out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) close(fd);
  }
};

// Waits for bytes or the writer's end; false when nothing came in time.
bool waitForPipe(int fd) {
  pollfd p{fd, POLLIN, 0};
  const int milliseconds = static_cast<int>(std::lround(pipeWaitSeconds() * 1000));
  for (;;) {
    const int ready = poll(&p, 1, milliseconds);
    if (ready < 0 && errno == EINTR) continue;
    return ready > 0;
  }
}

}  // namespace

void setPipeWaitSeconds(double seconds) { g_pipeWaitSeconds.store(seconds); }
double pipeWaitSeconds() { return g_pipeWaitSeconds.load(); }

void readNamedPipe(const std::string& path, const std::string& what, size_t maxBytes, const std::string& tooLarge,
                   const std::function<void(const char*, size_t)>& consume) {
  // Non-blocking: open(2) of a pipe without a writer would wait for one for ever.
  const Descriptor pipe{open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (pipe.fd < 0) throw UserError(withReason("cannot read " + what + " " + path, errno));
  const std::string silent = path + ": named pipe gave no data for " + shortNumber(pipeWaitSeconds()) + " s (no writer?)";
  size_t total = 0;
  char buffer[1 << 16];
  // Before the first writer, read(2) gives 0 as at the end: wait until poll(2) says so.
  if (!waitForPipe(pipe.fd)) throw UserError(silent);
  for (;;) {
    const ssize_t n = read(pipe.fd, buffer, sizeof buffer);
    if (n == 0) return;  // every writer has closed it
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) {
      if (!waitForPipe(pipe.fd)) throw UserError(silent);
      continue;
    }
    if (n < 0) throw UserError(withReason("cannot read " + what + " " + path, errno));
    total += static_cast<size_t>(n);
    if (total > maxBytes) throw UserError(tooLarge);
    consume(buffer, static_cast<size_t>(n));
  }
}

std::string readSmallFile(const std::string& path, const std::string& what, size_t maxBytes) {
  struct stat s {};
  if (stat(path.c_str(), &s) != 0) throw UserError(withReason("cannot read " + what + " " + path, errno));
  if (S_ISDIR(s.st_mode)) throw UserError(path + ": is a folder, not a " + what);
  if (!S_ISREG(s.st_mode) && !S_ISFIFO(s.st_mode)) throw UserError(path + ": not a regular file, not a " + what);
  const std::string tooLarge = path + ": more than " + std::to_string(maxBytes >> 20) + " MiB, too large for a " + what;
  if (S_ISREG(s.st_mode) && static_cast<size_t>(s.st_size) > maxBytes) throw UserError(tooLarge);
  std::string bytes;
  if (S_ISFIFO(s.st_mode)) {
    readNamedPipe(path, what, maxBytes, tooLarge, [&](const char* data, size_t n) { bytes.append(data, n); });
    return bytes;
  }
  const Descriptor file{open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) throw UserError(withReason("cannot read " + what + " " + path, errno));
  char buffer[1 << 16];
  for (ssize_t n; (n = read(file.fd, buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw UserError(withReason("cannot read " + what + " " + path, errno));
    if (bytes.size() + static_cast<size_t>(n) > maxBytes) throw UserError(tooLarge);
    bytes.append(buffer, static_cast<size_t>(n));
  }
  return bytes;
}

}  // namespace stipple
