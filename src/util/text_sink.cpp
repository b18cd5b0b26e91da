#include "util/text_sink.hpp"

#include <algorithm>
#include <cstring>

namespace stipple {

TextSink::TextSink(Flush flush, size_t capacity)
    : flush_(std::move(flush)),
      capacity_(std::max<size_t>(capacity, kMaxFixedChars)),
      buffer_(new char[capacity_]),  // not value-initialised: only written pages are touched
      next_(buffer_.get()),
      end_(buffer_.get() + capacity_) {}

void TextSink::drain(size_t needed) {
  if (next_ != buffer_.get()) flush_(std::string_view(buffer_.get(), static_cast<size_t>(next_ - buffer_.get())));
  next_ = buffer_.get();
  if (needed > capacity_) {  // a piece larger than the buffer: a buffer that holds it
    capacity_ = needed;
    buffer_.reset(new char[capacity_]);
    next_ = buffer_.get();
    end_ = next_ + capacity_;
  }
}

TextSink& TextSink::operator<<(std::string_view text) {
  if (text.size() > capacity_) {  // handed on directly, after what is buffered
    drain(0);
    flush_(text);
    return *this;
  }
  char* at = room(text.size());
  std::memcpy(at, text.data(), text.size());
  next_ = at + text.size();
  return *this;
}

void TextSink::finish() { drain(0); }

std::string textOf(const std::function<void(TextSink&)>& produce) {
  std::string text;
  TextSink sink([&](std::string_view piece) { text.append(piece); });
  produce(sink);
  sink.finish();
  return text;
}

}  // namespace stipple
