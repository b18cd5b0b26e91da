#pragma once
// A run that cannot get its memory ends like bad input: one line naming the user's
// file, exit status 1, nothing left on disk (the outputs' temporaries are removed as
// the exception unwinds), never std::terminate. The failures that mean "no memory":
// std::bad_alloc, OpenCV's StsNoMem, a std::thread the system could not create
// (EAGAIN, ENOMEM), and the image module that could not be mapped (dlopen under an
// address-space limit).
#include <exception>
#include <optional>
#include <string>

namespace stipple {

bool isOutOfMemory(const std::exception& error);

// How the run that failed was made, for the line's advice.
enum class MemoryAdvice {
  WholeImage,  // the main command in memory: stream it, or fewer points
  Streamed,    // --band-rows: fewer rows a band
  Batch,       // one image of several: fewer at once
  Compare,     // compare: a smaller image
};

// "photo.png: not enough memory for its 12000 x 9000 importance map (432 MB a map of
// floats): try --band-rows 256 or a smaller -n". The size is read from the file's
// header when it can be (the unwinding freed what the run held); left out otherwise.
std::string outOfMemoryLine(const std::string& input, MemoryAdvice advice);

// `error`'s one line when it is a failure to get memory (outOfMemoryLine), else nothing.
std::optional<std::string> memoryFailureLine(const std::exception& error, const std::string& input,
                                             MemoryAdvice advice);

}  // namespace stipple
