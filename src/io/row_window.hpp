#pragma once
// The last rows a decoder gave, for a band reader whose bands overlap (io/image_input.hpp,
// ImageBands). A PNG or JPEG cannot go back: asked for a row above the last one it gave,
// OpenImageIO decodes the file again from its first row. So the rows are asked of the
// decoder in order only, each once, and the last `capacity` of them are kept as the file
// stores them, to be copied out again when a later band starts above where the last one
// ended. What is kept is copied out: the rows given are the caller's own.
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <vector>

#include "io/image_input.hpp"

namespace stipple {

class RowWindow {
 public:
  // `capacity`: rows kept (0: none, every read goes to the decoder).
  explicit RowWindow(int capacity) : capacity_(std::max(0, capacity)) {}

  // File rows [y0, y1) into `data`, `rowBytes` each (as the decoder writes a row), in
  // order. decode(from, to, out) must decode rows [from, to) into `out` and return false
  // on failure (then so does this).
  template <typename Decode>
  bool read(int y0, int y1, size_t rowBytes, unsigned char* data, Decode decode) {
    if (rowBytes != rowBytes_) start_ = next_, rowBytes_ = rowBytes, ring_.clear();  // rows of another kind
    if (y0 < start_ || capacity_ == 0) {  // not kept: asked of the decoder, which may go back
      counts_.restarts += y0 < next_;
      counts_.rows += y1 - (y0 < next_ ? 0 : next_);
      if (!decode(y0, y1, data)) return false;
      keep(y0, y1, data, y0);
      return true;
    }
    copyKept(y0, std::min(y1, next_), data);
    if (y1 <= next_) return true;
    const int from = std::max(y0, next_);  // past next_: the gap is decoded and dropped
    counts_.rows += y1 - next_;
    unsigned char* rows = data + static_cast<size_t>(from - y0) * rowBytes_;
    if (!decode(from, y1, rows)) return false;
    keep(from, y1, rows, from > next_ ? from : start_);
    return true;
  }

  // Keeps at least `rows` rows from now on (those kept stay).
  void reserve(int rows) {
    if (rows <= capacity_ || capacity_ == 0) return;
    std::vector<unsigned char> kept(static_cast<size_t>(next_ - start_) * rowBytes_);
    copyKept(start_, next_, kept.data());
    capacity_ = rows;
    ring_ = {};
    if (next_ > start_) keep(start_, next_, kept.data(), start_);
  }

  ImageBands::Decoding decoding() const {
    ImageBands::Decoding d = counts_;
    d.keptRows = capacity_;
    return d;
  }

 private:
  // Rows [from, to) were just decoded into `rows`; rows [first, from) are kept already.
  void keep(int from, int to, const unsigned char* rows, int first) {
    next_ = to;
    start_ = std::max(first, to - capacity_);
    if (capacity_ == 0) return;
    if (ring_.empty()) ring_.resize(rowBytes_ * capacity_);
    for (int y = std::max(from, start_); y < to; ++y)
      std::memcpy(slot(y), rows + static_cast<size_t>(y - from) * rowBytes_, rowBytes_);
  }
  // Kept rows [from, to) into `out`, in order.
  void copyKept(int from, int to, unsigned char* out) {
    for (int y = from; y < to; ++y) std::memcpy(out + static_cast<size_t>(y - from) * rowBytes_, slot(y), rowBytes_);
  }
  unsigned char* slot(int y) { return ring_.data() + static_cast<size_t>(y % capacity_) * rowBytes_; }

  size_t rowBytes_ = 0;
  int capacity_;
  std::vector<unsigned char> ring_;  // row y at slot y % capacity_
  int start_ = 0, next_ = 0;         // rows [start_, next_) kept; next_: the decoder's next row
  ImageBands::Decoding counts_;
};

}  // namespace stipple
