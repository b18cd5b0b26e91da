// libFuzzer: any text as a --lut table file parses to a consistent table or
// throws UserError; a parsed table formats back to text that parses to itself.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/correction_table.hpp"
#include "util/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stipple;
  const std::string text(reinterpret_cast<const char*>(data), size);
  CorrectionTable table;
  try {
    table = parseCorrectionTable(text);
  } catch (const UserError&) {
    return 0;
  }
  if (table.offsets.size() != static_cast<size_t>(table.importanceBins) * static_cast<size_t>(table.structuralClasses()))
    std::abort();
  const CorrectionTable again = parseCorrectionTable(formatCorrectionTable(table));
  if (again.offsets.size() != table.offsets.size() || again.importanceBins != table.importanceBins) std::abort();
  return 0;
}
