#include "util/read_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "util/error.hpp"

namespace stipple {

std::string readSmallFile(const std::string& path, const std::string& what, size_t maxBytes) {
  struct stat s {};
  if (stat(path.c_str(), &s) != 0) throw UserError(withReason("cannot read " + what + " " + path, errno));
  if (S_ISDIR(s.st_mode)) throw UserError(path + ": is a folder, not a " + what);
  if (!S_ISREG(s.st_mode) && !S_ISFIFO(s.st_mode)) throw UserError(path + ": not a regular file, not a " + what);
  const std::string tooLarge = path + ": more than " + std::to_string(maxBytes >> 20) + " MiB, too large for a " + what;
  if (S_ISREG(s.st_mode) && static_cast<size_t>(s.st_size) > maxBytes) throw UserError(tooLarge);
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw UserError(withReason("cannot read " + what + " " + path, errno));
  std::string bytes;
  char buffer[1 << 16];
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 || bytes.size() + static_cast<size_t>(n) > maxBytes) {
      const int error = errno;
      close(fd);
      if (n < 0) throw UserError(withReason("cannot read " + what + " " + path, error));
      throw UserError(tooLarge);
    }
    bytes.append(buffer, static_cast<size_t>(n));
  }
  close(fd);
  return bytes;
}

}  // namespace stipple
