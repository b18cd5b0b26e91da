#include "util/memory_file.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>

#include "util/error.hpp"

namespace stipple {

MemoryFile::MemoryFile() : fd_(memfd_create("stipple-input", MFD_CLOEXEC)) {
  if (fd_ < 0) throw UserError(withReason("cannot make a file in memory", errno));
}

MemoryFile::~MemoryFile() { close(fd_); }

void MemoryFile::append(const void* data, size_t size) {
  const char* bytes = static_cast<const char*>(data);
  for (size_t done = 0; done < size;) {
    const ssize_t n = write(fd_, bytes + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw UserError(withReason("cannot keep the input in memory", n < 0 ? errno : ENOSPC));
    done += static_cast<size_t>(n);
  }
  size_ += size;
}

std::string MemoryFile::path() const { return "/proc/self/fd/" + std::to_string(fd_); }

}  // namespace stipple
