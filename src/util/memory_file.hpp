#pragma once
// A file in memory (Linux memfd): bytes that did not come from a regular file (a named
// pipe, a fuzzer's input) given to a reader that wants a path, such as OpenImageIO's
// format probe. Nothing on disk, so nothing is left behind by a signal or a crash.
#include <cstddef>
#include <string>

namespace stipple {

class MemoryFile {
 public:
  MemoryFile();  // throws UserError when the kernel refuses one
  ~MemoryFile();
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  void append(const void* data, size_t size);  // throws UserError (out of memory)
  size_t size() const { return size_; }
  // A path that opens the bytes (/proc/self/fd/N), valid while this object lives.
  std::string path() const;

 private:
  int fd_ = -1;
  size_t size_ = 0;
};

}  // namespace stipple
