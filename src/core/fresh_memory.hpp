#pragma once
// Large buffers that are written once, right after they are allocated (the
// sampler's output, a layer's points, a drawing's marks). Fresh memory costs
// a page fault per 4 KB page on first touch, which on a virtual machine made
// the first touch of a 35 MB output cost more than the sampling itself; with
// transparent huge pages (Linux's "madvise" mode, the usual default) one
// fault maps 2 MB. Elsewhere the advice is a no-op.
#include <cstddef>
#include <vector>

namespace stipple {

// Advises the whole 2 MB pages inside [data, data + bytes); below 4 MB, nothing.
void adviseHugePages(const void* data, size_t bytes);

// v.reserve(n), with the new storage advised for huge pages.
template <class T>
void reserveFresh(std::vector<T>& v, size_t n) {
  const bool fresh = n > v.capacity();
  v.reserve(n);
  if (fresh) adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace stipple
