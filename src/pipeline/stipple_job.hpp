#pragma once
// One image through the whole pipeline:
// file -> importance map -> filters -> sampler -> relaxation -> style -> output.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/correction_table.hpp"
#include "core/pixel_lloyd.hpp"
#include "pipeline/importance_source.hpp"
#include "pipeline/drawing_output.hpp"

namespace stipple {

// Iterations of the fast Lloyd stage after the table, and their step factor
// (docs/relaxation.md, section 9: with exact cell moments, 3 over-relaxed
// iterations keep every test photo within 1 dB and 0.03 SSIM of lloyd-20;
// 2 do not on camera.png).
inline constexpr int kDefaultRelaxIterations = 3;
inline constexpr double kDefaultRelaxStep = 1.7;
// The default (no --relax given) runs one more iteration where the third still
// moved the points by more than this (rms, in spacings): fine texture (grass,
// gravel, page) converges more slowly and missed the target by 1 dB (section 9,
// "Texture at the spacing"). An explicit --relax K runs exactly K.
inline constexpr int kDefaultRelaxExtraIterations = 1;
inline constexpr double kDefaultRelaxContinueAbove = 0.035;

struct StippleJob {
  ImportanceOptions importance;
  std::optional<size_t> points;     // exactly this many in all, shared among the inks by their need (default when neither is set)
  std::optional<double> magnitude;  // or: every point with value < m · I
  // The relaxation table (section 6): the embedded one by default, nullptr for
  // raw samples (--no-lut). Not owned.
  const CorrectionTable* correction = &defaultCorrectionTable();
  int relaxIterations = kDefaultRelaxIterations;  // --relax K; 0 = none
  double relaxStep = kDefaultRelaxStep;            // --relax-step W; 1 = plain Lloyd
  // The default's extra iterations while fine texture still moves; none once
  // --relax K is given (relaxExactly).
  int relaxExtraIterations = kDefaultRelaxExtraIterations;
  double relaxContinueAbove = kDefaultRelaxContinueAbove;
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
  size_t dropped = 0;       // the relaxation table would move out of the image: kept where sampled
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

// --relax K given: exactly K iterations, without the default's extra ones.
void relaxExactly(StippleJob& job, int iterations);
// The relaxation `job` asks for, on its sampler's threads.
RelaxOptions relaxOptionsOf(const StippleJob& job);
// The default's relaxation (a StippleJob's as made), on `threads` threads.
RelaxOptions defaultRelaxOptions(unsigned threads = 1);

// How many points to place: exactly `count` (-n), or with `magnitude` set
// every point with value < m · I (-m).
struct PointRequest {
  PointRequest(size_t points) : count(points) {}  // NOLINT: -n N is the usual request
  static PointRequest atMagnitude(double m) {
    PointRequest request(0);
    request.magnitude = m;
    return request;
  }
  size_t count = 0;
  std::optional<double> magnitude;
};

// The one place-points stage of `stipple IMAGE -n count` and `-m m`: the
// sampler's points (for -n exactly `count`, fewer only when the map cannot
// give that many; for -m those the table moves out of the image are dropped),
// moved by `table` (may be nullptr) damped where the importance changes, then
// relaxed by the fast Lloyd stage as `relax` says (RelaxOptions{}: not at all).
// The sampler runs on relax.threads too. `compare`'s method `default` calls this too.
struct PlacedPoints {
  CorrectedSet set;
  RelaxReport relax;
  double relaxSeconds = 0;
};
PlacedPoints placePoints(const MaxPyramid& pyramid, ImportanceView density, PointRequest request,
                         const SamplingDomain& domain, const CorrectionTable* table, const RelaxOptions& relax);

// One map's points as runStippleJob places them (job.magnitude, else `count`),
// before they become a drawing's layer: the samples keep their tiling values
// (F-code value, birth level) for callers that report them (the Python module).
std::vector<Sample> placeSamples(const MaxPyramid& pyramid, const ImportanceMap& map, size_t count,
                                 const StippleJob& job, StippleReport& report);
// The same with the share of the table's move each point kept (CorrectedSet::tableShares).
CorrectedSet placeCorrected(const MaxPyramid& pyramid, const ImportanceMap& map, size_t count, const StippleJob& job,
                            StippleReport& report);
// Placed points [begin, end) as a layer's stipples, each with its table share.
void appendStipples(const CorrectedSet& placed, size_t begin, size_t end, Layer& layer);

// The sample and relax stages of one map, as runStippleJob runs them for each ink:
// placeSamples' points as a drawing's layer (relaxed when the table or Lloyd moved
// them), counted in report.points. `compare`'s stippling methods and `stipple lights`
// place their points with this call, so they cannot drift from the main job's.
Layer sampleLayer(const ImportanceMap& map, size_t count, const StippleJob& job, StippleReport& report);
// The same on the map's pyramid built already (the preview keeps it between drawings).
Layer sampleLayer(const MaxPyramid& pyramid, const ImportanceMap& map, size_t count, const StippleJob& job,
                  StippleReport& report);

// Throws the UserError naming `input` when `map` (after the filters, which may enlarge
// it) holds more pixels than the limit: the pyramid built on it keeps the limit too.
void checkMapPixelLimit(const std::string& input, const ImportanceMap& map);

// What the relaxation table did at the border, for -v: "the relaxation table would have
// moved 57 points out of the image; they stay where they were sampled".
std::string describeRelaxationLosses(const StippleReport& report);

// The warning of a run that asked for points (the default count, -n N > 0 or -m) and
// got none, appended to report.warnings: "<input>: importance is zero everywhere: no
// points". `imagePoints` counts the whole image's points (a tile's run: every tile's).
// The main job, the streamed job and the preview say it by this rule.
void warnIfNoPoints(const std::string& input, size_t imagePoints, const StippleJob& job, StippleReport& report);

// -n N for several inks: N in all, shared by how much of each ink the image
// needs (∫I per map; largest remainders), so all inks' dots have one size.
std::vector<size_t> pointsPerInk(const std::vector<ImportanceMap>& maps, size_t total);
// The same from each ink's ∫I summed as addRowSums sums it (a streamed run's, band by band).
std::vector<size_t> pointsPerInk(const std::vector<double>& integrals, size_t total);
// Σ I of `view` added to `sum` as MaxPyramid sums it: row by row, each row's sum added in
// order, so that a streamed run summing band after band gets the same bits.
void addRowSums(const ImportanceView& view, double& sum);

// Every file a job writes: the drawing, then the importance maps (one per ink).
std::vector<std::string> jobOutputs(const std::string& output, const StippleJob& job);

// The stages in order: decode and importance with the filter chain (loadImportance),
// sample and relax (placeSamples), style (PreparedStyle::apply), render and write
// (writeStyled). Checks the output and resolves job.output's style first.
StippleReport runStippleJob(const std::string& input, const std::string& output, const StippleJob& job);
// The same with the style resolved once for a run of many images, and `output`'s
// format checked by the caller (checkOutput, render/drawing.hpp).
StippleReport runStippleJob(const std::string& input, const std::string& output, const StippleJob& job,
                            const PreparedStyle& style);

}  // namespace stipple
