#include "pipeline/stipple_job.hpp"

#include <sys/resource.h>

#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <filesystem>
#include <thread>

#include "core/fresh_memory.hpp"
#include "core/max_pyramid.hpp"
#include "core/reduced_density.hpp"
#include "core/sampler.hpp"
#include "io/image_input.hpp"
#include "model_cv/importance_mat.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void noteRelaxation(const RelaxReport& relax, double seconds, StippleReport& report) {
  report.relaxIterationsRun += static_cast<int>(relax.iterations.size());
  report.relaxSeconds += seconds;
}

// Every point with value < m · I, placed as -n places its points: each moved by
// the table (unless that would take it out of the map), then relaxed.
CorrectedSet samplesAtMagnitude(const MaxPyramid& pyramid, const ImportanceMap& map, const StippleJob& job,
                                StippleReport& report) {
  // Bounded before sampling: -m 1e300 grew memory until std::bad_alloc.
  const double expected = expectedCount(pyramid.sum(), *job.magnitude, map.domain);
  if (!(expected <= static_cast<double>(kMaxPoints)))
    throw UserError(OIIO::Strutil::fmt::format("-m {:g} would give about {:.3g} points{}, more than the limit of {}: "
                                               "lower -m", *job.magnitude, expected,
                                               map.name == "ink" ? "" : " of " + map.name, kMaxPoints));
  PlacedPoints placed = placePoints(pyramid, map.view(), PointRequest::atMagnitude(*job.magnitude), map.domain,
                                    job.correction, relaxOptionsOf(job));
  report.magnitude = placed.set.magnitude;
  report.dropped += placed.set.dropped;
  noteRelaxation(placed.relax, placed.relaxSeconds, report);
  return std::move(placed.set);
}

CorrectedSet samplesOfCount(const MaxPyramid& pyramid, const ImportanceMap& map, size_t count,
                            const StippleJob& job, StippleReport& report) {
  PlacedPoints placed = placePoints(pyramid, map.view(), count, map.domain, job.correction, relaxOptionsOf(job));
  report.magnitude = placed.set.magnitude;
  report.dropped += placed.set.dropped;
  report.countKept = true;
  noteRelaxation(placed.relax, placed.relaxSeconds, report);
  if (!placed.set.samples.empty() && placed.set.samples.size() < count)  // none at all has its own message
    report.warnings.push_back("the importance map gives only " + std::to_string(placed.set.samples.size()) +
                              " points, not " + std::to_string(count));
  return std::move(placed.set);
}

// One ink: the path as given; several: photo-cyan.exr, photo-magenta.exr, ...
std::string importancePath(const std::string& path, const std::string& ink, size_t inks) {
  if (inks == 1) return path;
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "-" + ink + p.extension().string())).string();
}

void saveImportanceMaps(const std::vector<ImportanceMap>& maps, const std::string& path) {
  for (const ImportanceMap& map : maps) saveImportance(map, importancePath(path, map.name, maps.size()));
}

}  // namespace

void warnIfNoPoints(const std::string& input, size_t imagePoints, const StippleJob& job, StippleReport& report) {
  const bool askedForNone = !job.magnitude && job.points == size_t{0};
  if (imagePoints == 0 && !askedForNone) report.warnings.push_back(input + ": importance is zero everywhere: no points");
}

void addRowSums(const ImportanceView& view, double& sum) {
  for (int y = 0; y < view.height; ++y) {
    double row = 0;
    for (int x = 0; x < view.width; ++x) row += view.at(x, y);
    sum += row;
  }
}

std::vector<size_t> pointsPerInk(const std::vector<ImportanceMap>& maps, size_t total) {
  std::vector<double> integrals;
  for (const ImportanceMap& map : maps) addRowSums(map.view(), integrals.emplace_back(0));
  return pointsPerInk(integrals, total);
}

std::vector<size_t> pointsPerInk(const std::vector<double>& ink, size_t total) {
  double sum = 0;
  for (const double integral : ink) sum += integral;
  std::vector<size_t> counts(ink.size(), 0);
  if (!(sum > 0)) return counts;
  std::vector<std::pair<double, size_t>> remainders;
  size_t given = 0;
  for (size_t i = 0; i < ink.size(); ++i) {
    const double share = static_cast<double>(total) * ink[i] / sum;
    counts[i] = static_cast<size_t>(share);
    given += counts[i];
    remainders.push_back({share - static_cast<double>(counts[i]), i});
  }
  std::sort(remainders.begin(), remainders.end(), std::greater<>());
  for (size_t r = 0; given < total && r < remainders.size(); ++r, ++given) ++counts[remainders[r].second];
  return counts;
}

CorrectedSet placeCorrected(const MaxPyramid& pyramid, const ImportanceMap& map, size_t count, const StippleJob& job,
                            StippleReport& report) {
  return job.magnitude ? samplesAtMagnitude(pyramid, map, job, report)
                       : samplesOfCount(pyramid, map, count, job, report);
}

std::vector<Sample> placeSamples(const MaxPyramid& pyramid, const ImportanceMap& map, size_t count,
                                 const StippleJob& job, StippleReport& report) {
  return std::move(placeCorrected(pyramid, map, count, job, report).samples);
}

void appendStipples(const CorrectedSet& placed, size_t begin, size_t end, Layer& layer) {
  for (size_t i = begin; i < end; ++i)
    layer.points.push_back({placed.samples[i].position, placed.samples[i].importance, placed.shareOf(i)});
}

Layer sampleLayer(const ImportanceMap& map, size_t count, const StippleJob& job, StippleReport& report) {
  return sampleLayer(MaxPyramid(map.view()), map, count, job, report);
}

Layer sampleLayer(const MaxPyramid& pyramid, const ImportanceMap& map, size_t count, const StippleJob& job,
                  StippleReport& report) {
  CorrectedSet placed = placeCorrected(pyramid, map, count, job, report);
  const std::vector<Sample>& samples = placed.samples;
  Layer layer;
  layer.map = &map;
  layer.relaxed = job.correction != nullptr || job.relaxIterations > 0;
  reserveFresh(layer.points, samples.size());
  // The samples' memory goes back as they are copied: the two are never resident at once.
  ReadPages copied(samples.data());
  constexpr size_t kPiece = size_t{1} << 16;
  for (size_t begin = 0; begin < samples.size(); begin += kPiece) {
    const size_t end = std::min(samples.size(), begin + kPiece);
    appendStipples(placed, begin, end, layer);
    copied.releaseBefore(samples.data() + end);
  }
  report.points += layer.points.size();
  return layer;
}

void checkMapPixelLimit(const std::string& input, const ImportanceMap& map) {
  if (static_cast<double>(map.width()) * map.height() > pixelLimit())
    throw UserError(OIIO::Strutil::fmt::format("{}: the importance map of {} x {} is more than the limit of {:g} "
                                               "megapixels (raise it with --max-megapixels)",
                                               input, map.width(), map.height(), pixelLimit() / 1e6));
}

unsigned defaultThreadCount() { return std::max(1u, std::thread::hardware_concurrency()); }

void relaxExactly(StippleJob& job, int iterations) {
  job.relaxIterations = iterations;
  job.relaxExtraIterations = 0;
  job.relaxContinueAbove = 0;
}

RelaxOptions relaxOptionsOf(const StippleJob& job) {
  RelaxOptions options;
  options.iterations = job.relaxIterations;
  options.overRelaxation = job.relaxStep;
  options.extraIterations = job.relaxExtraIterations;
  options.continueAbove = job.relaxContinueAbove;
  options.threads = job.samplerThreads;
  return options;
}

RelaxOptions defaultRelaxOptions(unsigned threads) {
  StippleJob job;
  job.samplerThreads = threads;
  return relaxOptionsOf(job);
}

PlacedPoints placePoints(const MaxPyramid& pyramid, ImportanceView density, PointRequest request,
                         const SamplingDomain& domain, const CorrectionTable* table, const RelaxOptions& relax) {
  const unsigned threads = relax.threads;
  PlacedPoints placed;
  if (!request.magnitude) {
    placed.set = sampleCountCorrected(pyramid, request.count, domain, table, threads);
  } else {
    SampleSet set = sampleByMagnitude(pyramid, *request.magnitude, domain, threads);
    if (table) {
      placed.set = correctEvery(std::move(set), *table, density.width, density.height, &pyramid.base());
    } else {
      placed.set.magnitude = set.magnitude;
      placed.set.samples = std::move(set.samples);
    }
  }
  const auto start = std::chrono::steady_clock::now();
  // On a box-reduced copy of the map when it has far more pixels than points: the
  // relaxation then costs about the points, not the map (core/reduced_density.hpp).
  placed.relax = relaxSamplesReduced(density, placed.set.samples, relax);
  placed.relaxSeconds = secondsSince(start);
  if (!placed.relax.iterations.empty()) placed.set.tableShares.clear();  // Lloyd moved every point
  return placed;
}

std::string describeRelaxationLosses(const StippleReport& r) {
  if (r.dropped == 0) return "the relaxation table moved no point out of the image";
  return "the relaxation table would have moved " + std::to_string(r.dropped) +
         " points out of the image; they stay where they were sampled";
}

std::vector<std::string> jobOutputs(const std::string& output, const StippleJob& job) {
  std::vector<std::string> paths{output};
  if (job.saveImportancePath.empty()) return paths;
  const std::vector<std::string> inks = inkNames(job.importance.colorMode);
  for (const std::string& ink : inks) paths.push_back(importancePath(job.saveImportancePath, ink, inks.size()));
  return paths;
}

StippleReport runStippleJob(const std::string& input, const std::string& output, const StippleJob& job) {
  checkOutput(output, job.output);
  const PreparedStyle style(job.output);  // before the image is loaded and sampled
  return runStippleJob(input, output, job, style);
}

StippleReport runStippleJob(const std::string& input, const std::string& output, const StippleJob& job,
                            const PreparedStyle& style) {
  if (!job.saveImportancePath.empty()) importanceFileType(job.saveImportancePath);  // refused before any work
  OutputGroup outputs;  // the drawing and the importance maps appear together or not at all
  StippleReport report;
  auto start = std::chrono::steady_clock::now();
  ImportanceReport loaded;
  const std::vector<ImportanceMap> maps = loadImportance(input, job.importance, &loaded);
  checkMapPixelLimit(input, maps.front());
  report.warnings = loaded.warnings;
  report.importanceSteps = loaded.steps;
  if (!job.saveImportancePath.empty()) saveImportanceMaps(maps, job.saveImportancePath);
  report.loadSeconds = secondsSince(start);
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) report.loadPeakMegabytes = usage.ru_maxrss / 1024.0;

  start = std::chrono::steady_clock::now();
  Drawing drawing;
  drawing.width = maps.front().width();
  drawing.height = maps.front().height();
  drawing.invert = job.invert;
  const size_t total = job.points.value_or(kDefaultPoints);
  const std::vector<size_t> counts = maps.size() == 1 ? std::vector<size_t>{total} : pointsPerInk(maps, total);
  for (size_t i = 0; i < maps.size(); ++i) drawing.layers.push_back(sampleLayer(maps[i], counts[i], job, report));
  report.sampleSeconds = secondsSince(start);
  warnIfNoPoints(input, report.points, job, report);

  start = std::chrono::steady_clock::now();
  const DrawingReport drawn = writeStyled(std::move(drawing), style, output, job.output);
  if (drawn.plotter) report.notes.push_back(describe(*drawn.plotter));
  outputs.commitAll();
  report.drawSeconds = secondsSince(start);
  return report;
}

}  // namespace stipple
