#include "cli/memory_failure.hpp"

#include <opencv2/core.hpp>

#include <cerrno>
#include <cstdio>
#include <new>
#include <system_error>

#include "io/image_input.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

bool contains(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }

// io/image_codec.cpp's line for a module dlopen could not load: under an address-space
// limit the loader's mmap fails ("failed to map segment from shared object", or
// "Cannot allocate memory" for its descriptors).
bool isModuleMapFailure(const std::string& message) {
  return contains(message, "cannot load the image module") &&
         (contains(message, "failed to map segment") || contains(message, "Cannot allocate memory"));
}

// The picture's size from its header alone (no pixels: memory has run out), or nothing
// (not readable now, not a file, the image module does not fit).
std::optional<cv::Size> headerSize(const std::string& input) {
  try {
    return readDisplayedSize(input);
  } catch (...) {
    return std::nullopt;
  }
}

const char* adviceText(MemoryAdvice advice) {
  switch (advice) {
    case MemoryAdvice::WholeImage: return "try --band-rows 256 (streamed in bands) or a smaller -n";
    case MemoryAdvice::Streamed: return "try a smaller --band-rows or -n";
    case MemoryAdvice::Batch: return "try fewer images at once (-j 1), or this one alone with --band-rows 256";
    case MemoryAdvice::Compare: return "try a smaller image (--filter resize=...) or fewer methods";
  }
  return "";
}

}  // namespace

bool isOutOfMemory(const std::exception& error) {
  if (dynamic_cast<const std::bad_alloc*>(&error)) return true;
  if (const auto* cv = dynamic_cast<const cv::Exception*>(&error)) return cv->code == cv::Error::StsNoMem;
  if (const auto* system = dynamic_cast<const std::system_error*>(&error))
    return system->code() == std::errc::resource_unavailable_try_again ||
           system->code() == std::errc::not_enough_memory;
  return dynamic_cast<const UserError*>(&error) && isModuleMapFailure(error.what());
}

std::string outOfMemoryLine(const std::string& input, MemoryAdvice advice) {
  std::string line = input + ": not enough memory";
  if (const std::optional<cv::Size> size = headerSize(input)) {
    const double megabytes = 4.0 * size->width * size->height / 1e6;  // one float a pixel
    char text[160];
    std::snprintf(text, sizeof text, " for its %d x %d importance map (%.0f MB a map of floats)", size->width,
                  size->height, megabytes);
    line += text;
  }
  return line + ": " + adviceText(advice);
}

std::optional<std::string> memoryFailureLine(const std::exception& error, const std::string& input,
                                             MemoryAdvice advice) {
  if (!isOutOfMemory(error)) return std::nullopt;
  return outOfMemoryLine(input, advice);
}

}  // namespace stipple
