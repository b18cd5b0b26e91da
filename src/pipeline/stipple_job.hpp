#pragma once
// One image through the whole pipeline:
// file -> importance map -> filters -> sampler -> relaxation -> style -> output.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/correction_table.hpp"
#include "core/pixel_lloyd.hpp"
#include "io/importance_source.hpp"
#include "render/drawing.hpp"

namespace stipple {

// Iterations of the fast Lloyd stage after the table, and their step factor
// (docs/relaxation.md, section 9: the best picture measured for its time at
// 20 000 points on 512²; over-relaxed steps get there in fewer iterations).
inline constexpr int kDefaultRelaxIterations = 5;
inline constexpr double kDefaultRelaxStep = 1.7;

struct StippleJob {
  ImportanceOptions importance;
  std::optional<size_t> points;     // exactly this many in all, shared among the inks by their need (default when neither is set)
  std::optional<double> magnitude;  // or: every point with value < m · I
  // The relaxation table (section 6): the embedded one by default, nullptr for
  // raw samples (--no-lut). Not owned.
  const CorrectionTable* correction = &defaultCorrectionTable();
  int relaxIterations = kDefaultRelaxIterations;  // --relax K; 0 = none
  double relaxStep = kDefaultRelaxStep;            // --relax-step W; 1 = plain Lloyd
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
  size_t dropped = 0;       // moved out of the image by the relaxation table
  bool countKept = false;   // -n: samples next in rank replaced the dropped ones
  double magnitude = 0;
  double loadSeconds = 0, sampleSeconds = 0, drawSeconds = 0;
  double relaxSeconds = 0;  // the part of sampleSeconds spent relaxing
  int relaxIterationsRun = 0;  // over all layers
  double loadPeakMegabytes = 0;  // the process's peak resident memory once the map is loaded and filtered
  std::vector<std::string> warnings;
  std::vector<std::string> importanceSteps;  // the decoding, then each filter run, in order
  std::vector<std::string> notes;  // reported unless --quiet (e.g. the plotter's pen-up travel)
};

// Threads of one image's bands when -j is not given: every core.
unsigned defaultThreadCount();

// The points of `stipple IMAGE -n count`: exactly `count` (fewer only when the
// map cannot give that many) from the sampler, moved by `table` (may be
// nullptr), then `relaxIterations` iterations of the fast Lloyd stage.
// `compare`'s method `default` calls this too.
struct PlacedPoints {
  CorrectedSet set;
  RelaxReport relax;
  double relaxSeconds = 0;
};
PlacedPoints placePoints(const MaxPyramid& pyramid, ImportanceView density, size_t count, const SamplingDomain& domain,
                         const CorrectionTable* table, int relaxIterations, unsigned threads,
                         double relaxStep = kDefaultRelaxStep);

// One map's points as runStippleJob places them (job.magnitude, else `count`),
// before they become a drawing's layer: the samples keep their tiling values
// (F-code value, birth level) for callers that report them (the Python module).
std::vector<Sample> placeSamples(const MaxPyramid& pyramid, const ImportanceMap& map, size_t count,
                                 const StippleJob& job, StippleReport& report);

// What the relaxation table did at the border, for -v: "the relaxation table moved 57
// points out of the image; the next 57 samples took their place" (the count stays exact).
std::string describeRelaxationLosses(const StippleReport& report);

// The names of the layers of a colour mode, as the importance maps are named.
std::vector<std::string> inkNames(ColorMode mode);

// Every file a job writes: the drawing, then the importance maps (one per ink).
std::vector<std::string> jobOutputs(const std::string& output, const StippleJob& job);

StippleReport runStippleJob(const std::string& input, const std::string& output, const StippleJob& job);

}  // namespace stipple
