#pragma once
// One image through the whole pipeline:
// file -> importance map -> filters -> sampler -> relaxation -> style -> output.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/correction_table.hpp"
#include "io/importance_source.hpp"
#include "render/drawing.hpp"

namespace stipple {

struct StippleJob {
  ImportanceOptions importance;
  std::optional<size_t> points;     // exactly this many per layer (default when neither is set)
  std::optional<double> magnitude;  // or: every point with value < m · I
  // The relaxation table (section 6): the embedded one by default, nullptr for
  // raw samples (--no-lut). Not owned.
  const CorrectionTable* correction = &defaultCorrectionTable();
  OutputOptions output;
  std::string saveImportancePath;
  bool invert = false;              // white marks on black
  unsigned samplerThreads = 1;      // threads for the bands of one large map
};

inline constexpr size_t kDefaultPoints = 20000;
// The most points of a layer, by -n or as -m would give them (checked before sampling).
inline constexpr size_t kMaxPoints = 100'000'000;

struct StippleReport {
  size_t points = 0;
  size_t dropped = 0;
  double magnitude = 0;
  double loadSeconds = 0, sampleSeconds = 0, drawSeconds = 0;
  double loadPeakMegabytes = 0;  // the process's peak resident memory once the map is loaded and filtered
  std::vector<std::string> warnings;
  std::vector<std::string> importanceSteps;  // the decoding, then each filter run, in order
  std::vector<std::string> notes;  // reported unless --quiet (e.g. the plotter's pen-up travel)
};

// The names of the layers of a colour mode, as the importance maps are named.
std::vector<std::string> inkNames(ColorMode mode);

// Every file a job writes: the drawing, then the importance maps (one per ink).
std::vector<std::string> jobOutputs(const std::string& output, const StippleJob& job);

StippleReport runStippleJob(const std::string& input, const std::string& output, const StippleJob& job);

}  // namespace stipple
