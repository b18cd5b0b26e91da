// libFuzzer: any text as a --filter spec parses to a step or throws UserError;
// nothing else (no crash, no other exception).
#include <cstdint>
#include <string>

#include "filters/filter.hpp"
#include "util/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string spec(reinterpret_cast<const char*>(data), size);
  try {
    (void)stipple::parseFilterSpec(spec);
  } catch (const stipple::UserError&) {
  }
  return 0;
}
