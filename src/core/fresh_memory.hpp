#pragma once
// Large buffers that are written once, right after they are allocated (the
// sampler's output, a layer's points, a drawing's marks). Fresh memory costs
// a page fault per 4 KB page on first touch, which on a virtual machine made
// the first touch of a 35 MB output cost more than the sampling itself; with
// transparent huge pages (Linux's "madvise" mode, the usual default) one
// fault maps 2 MB. Elsewhere the advice is a no-op.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace stipple {

// Advises the whole 2 MB pages inside [data, data + bytes); below 4 MB, nothing.
void adviseHugePages(const void* data, size_t bytes);

// Gives back the memory of a large buffer as it is read, front to back, while it
// stays allocated: a buffer copied into another (samples into points, points into
// marks) is then never resident twice. Only whole 2 MB units are given back, so a
// huge page is not split; the released part reads as zeros and must not be read.
class ReadPages {
 public:
  explicit ReadPages(const void* data) : next_(reinterpret_cast<uintptr_t>(data)) {}
  // Everything before `end` has been read for the last time.
  void releaseBefore(const void* end);

 private:
  uintptr_t next_;  // the first byte not yet released, or not yet aligned
};

// v.reserve(n), with the new storage advised for huge pages.
template <class T>
void reserveFresh(std::vector<T>& v, size_t n) {
  const bool fresh = n > v.capacity();
  v.reserve(n);
  if (fresh) adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace stipple
