#include "pipeline/stipple_job.hpp"

#include <sys/resource.h>

#include <OpenImageIO/strutil.h>

#include <chrono>
#include <filesystem>

#include "core/max_pyramid.hpp"
#include "core/sampler.hpp"
#include "io/image_input.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Every point with value < m · I, each moved by the table; those moved out of
// the map are dropped and counted.
std::vector<Sample> samplesAtMagnitude(const MaxPyramid& pyramid, const ImportanceMap& map, const StippleJob& job,
                                       StippleReport& report) {
  // Bounded before sampling: -m 1e300 grew memory until std::bad_alloc.
  const double expected = expectedCount(pyramid.sum(), *job.magnitude, map.domain);
  if (!(expected <= static_cast<double>(kMaxPoints)))
    throw UserError(OIIO::Strutil::fmt::format("-m {:g} would give about {:.3g} points{}, more than the limit of {}: "
                                               "lower -m", *job.magnitude, expected,
                                               map.name == "ink" ? "" : " of " + map.name, kMaxPoints));
  SampleSet set = sampleByMagnitude(pyramid, *job.magnitude, map.domain, job.samplerThreads);
  report.magnitude = set.magnitude;
  if (!job.correction) return std::move(set.samples);
  CorrectedSet corrected = correctEvery(std::move(set), *job.correction, map.width(), map.height());
  report.dropped += corrected.dropped;
  return std::move(corrected.samples);
}

std::vector<Sample> samplesOfCount(const MaxPyramid& pyramid, const ImportanceMap& map, const StippleJob& job,
                                   StippleReport& report) {
  const size_t count = job.points.value_or(kDefaultPoints);
  CorrectedSet set = sampleCountCorrected(pyramid, count, map.domain, job.correction, job.samplerThreads);
  report.magnitude = set.magnitude;
  report.dropped += set.dropped;
  if (!set.samples.empty() && set.samples.size() < count)  // none at all has its own message
    report.warnings.push_back("the importance map gives only " + std::to_string(set.samples.size()) +
                              " points, not " + std::to_string(count));
  return std::move(set.samples);
}

Layer sampleLayer(const ImportanceMap& map, const StippleJob& job, StippleReport& report) {
  const MaxPyramid pyramid(map.view());
  const std::vector<Sample> samples = job.magnitude ? samplesAtMagnitude(pyramid, map, job, report)
                                                    : samplesOfCount(pyramid, map, job, report);
  Layer layer;
  layer.map = &map;
  layer.relaxed = job.correction != nullptr;
  layer.points.reserve(samples.size());
  for (const Sample& s : samples) layer.points.push_back({s.position, s.importance});
  report.points += layer.points.size();
  return layer;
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

std::vector<std::string> inkNames(ColorMode mode) {
  if (mode == ColorMode::Rgb) return {"cyan", "magenta", "yellow"};
  if (mode == ColorMode::Cmyk) return {"cyan", "magenta", "yellow", "black"};
  return {"ink"};
}

std::vector<std::string> jobOutputs(const std::string& output, const StippleJob& job) {
  std::vector<std::string> paths{output};
  if (job.saveImportancePath.empty()) return paths;
  const std::vector<std::string> inks = inkNames(job.importance.colorMode);
  for (const std::string& ink : inks) paths.push_back(importancePath(job.saveImportancePath, ink, inks.size()));
  return paths;
}

StippleReport runStippleJob(const std::string& input, const std::string& output, const StippleJob& job) {
  if (!isSupportedOutput(output)) throw UserError(output + ": unknown output format (use .svg, .pdf, .png or .csv)");
  checkStyle(job.output);  // before the image is loaded and sampled
  if (!job.saveImportancePath.empty()) importanceFileType(job.saveImportancePath);  // refused before any work
  OutputGroup outputs;  // the drawing and the importance maps appear together or not at all
  StippleReport report;
  auto start = std::chrono::steady_clock::now();
  ImportanceReport loaded;
  const std::vector<ImportanceMap> maps = loadImportance(input, job.importance, &loaded);
  // Filters may enlarge the picture (resize): the map the pyramid is built on keeps the limit.
  if (static_cast<double>(maps.front().width()) * maps.front().height() > pixelLimit())
    throw UserError(OIIO::Strutil::fmt::format("{}: the importance map of {} x {} is more than the limit of {:g} "
                                               "megapixels (raise it with --max-megapixels)",
                                               input, maps.front().width(), maps.front().height(), pixelLimit() / 1e6));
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
  for (const ImportanceMap& map : maps) drawing.layers.push_back(sampleLayer(map, job, report));
  report.sampleSeconds = secondsSince(start);
  if (report.points == 0) report.warnings.push_back(input + ": importance is zero everywhere: no points");

  start = std::chrono::steady_clock::now();
  const DrawingReport drawn = writeDrawing(drawing, output, job.output);
  if (drawn.plotter) report.notes.push_back(describe(*drawn.plotter));
  outputs.commitAll();
  report.drawSeconds = secondsSince(start);
  return report;
}

}  // namespace stipple
