#pragma once
// Text made in small pieces (a writer's numbers and tags) into one buffer,
// handed on whenever it fills: a large output is never held whole, and the
// pieces cost a copy into the buffer rather than a string's growth.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "util/decimal_text.hpp"

namespace stipple {

class TextSink {
 public:
  using Flush = std::function<void(std::string_view)>;
  explicit TextSink(Flush flush, size_t capacity = size_t{256} << 10);
  TextSink(const TextSink&) = delete;
  TextSink& operator=(const TextSink&) = delete;

  // Room for `n` characters at the returned pointer; advance() to the end of what was written.
  char* room(size_t n) {
    if (static_cast<size_t>(end_ - next_) < n) drain(n);
    return next_;
  }
  void advance(char* end) { next_ = end; }

  TextSink& operator<<(std::string_view text);
  TextSink& operator<<(char c) {
    *room(1) = c;
    ++next_;
    return *this;
  }
  // printf("%.*f", decimals, x), byte for byte (writeFixed).
  TextSink& fixed(double x, int decimals) {
    advance(writeFixed(room(kMaxFixedChars), x, decimals));
    return *this;
  }
  // Hands on what is left; call once the text is complete (not done on
  // destruction: a failing flush must be able to throw).
  void finish();

 private:
  void drain(size_t needed);

  Flush flush_;
  size_t capacity_;
  std::unique_ptr<char[]> buffer_;
  char* next_;
  char* end_;
};

// A whole text as a string, through a sink (for tests and small outputs).
std::string textOf(const std::function<void(TextSink&)>& produce);

}  // namespace stipple
