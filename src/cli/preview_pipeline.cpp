#include "cli/preview_pipeline.hpp"

#include <chrono>
#include <sstream>

#include "core/max_pyramid.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/pixel_limit.hpp"

namespace stipple {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Every setting that changes the maps, as one string to compare.
std::string mapsKey(const std::string& input, const ImportanceOptions& o) {
  std::ostringstream key;
  key.precision(17);
  key << input << '\n' << int(o.colorMode) << ' ' << int(o.tone) << ' ' << int(o.transfer.kind) << ' '
      << o.transfer.gamma << ' ' << pixelLimit();
  for (const std::string& filter : o.filters) key << '\n' << filter;
  return key.str();
}

// Every setting that changes the placed points, given the maps.
std::string pointsKey(const StippleJob& job) {
  std::ostringstream key;
  key.precision(17);
  key << job.points.value_or(kDefaultPoints) << ' ' << (job.magnitude ? *job.magnitude : -1.0) << ' '
      << static_cast<const void*>(job.correction) << ' ' << job.relaxIterations << ' ' << job.relaxStep << ' '
      << job.relaxExtraIterations << ' ' << job.relaxContinueAbove << ' '
      << job.samplerThreads;
  return key.str();
}

std::string styleKey(const OutputOptions& o) {
  std::string key = o.style;
  for (const std::string& option : o.styleOptions) key += '\n' + option;
  return key;
}

}  // namespace

struct PreviewPipeline::Maps {
  std::string key;
  std::vector<ImportanceMap> maps;
  std::vector<std::unique_ptr<MaxPyramid>> pyramids;  // one per map
  ImportanceReport loaded;
};

// The drawing before the style: its layers point into Maps::maps.
struct PreviewPipeline::Points {
  std::string key;
  Drawing drawing;
  StippleReport report;  // the sampling stage's part
};

struct PreviewPipeline::Style {
  std::string key;
  PreparedStyle prepared;
};

PreviewPipeline::PreviewPipeline() = default;
PreviewPipeline::~PreviewPipeline() = default;

void PreviewPipeline::forget() {
  points_.reset();
  maps_.reset();
}

const PreviewPipeline::Maps& PreviewPipeline::maps(const std::string& input, const StippleJob& job,
                                                   StippleReport& report, PreviewReuse& reuse) {
  const auto start = std::chrono::steady_clock::now();
  const std::string key = mapsKey(input, job.importance);
  reuse.maps = maps_ && maps_->key == key;
  if (!reuse.maps) {
    auto fresh = std::make_unique<Maps>();
    fresh->key = key;
    fresh->maps = loadImportance(input, job.importance, &fresh->loaded);
    for (const ImportanceMap& map : fresh->maps) fresh->pyramids.push_back(std::make_unique<MaxPyramid>(map.view()));
    points_.reset();  // its layers point into the maps replaced
    maps_ = std::move(fresh);
  }
  checkMapPixelLimit(input, maps_->maps.front());
  report.warnings = maps_->loaded.warnings;
  report.importanceSteps = maps_->loaded.steps;
  report.loadSeconds = secondsSince(start);
  return *maps_;
}

PreviewPipeline::Points& PreviewPipeline::points(const Maps& maps, const std::string& input, const StippleJob& job,
                                                 PreviewReuse& reuse) {
  const std::string key = pointsKey(job);
  reuse.points = points_ && points_->key == key;
  if (reuse.points) return *points_;
  const auto start = std::chrono::steady_clock::now();
  auto fresh = std::make_unique<Points>();
  fresh->key = key;
  StippleReport& r = fresh->report;
  Drawing& drawing = fresh->drawing;
  drawing.width = maps.maps.front().width();
  drawing.height = maps.maps.front().height();
  const size_t total = job.points.value_or(kDefaultPoints);
  const std::vector<size_t> counts = maps.maps.size() == 1 ? std::vector<size_t>{total} : pointsPerInk(maps.maps, total);
  for (size_t i = 0; i < maps.maps.size(); ++i) {
    drawing.layers.push_back(sampleLayer(*maps.pyramids[i], maps.maps[i], counts[i], job, r));
  }
  r.sampleSeconds = secondsSince(start);
  warnIfNoPoints(input, r.points, job, r);
  points_ = std::move(fresh);
  return *points_;
}

const PreparedStyle& PreviewPipeline::style(const OutputOptions& options, PreviewReuse& reuse) {
  const std::string key = styleKey(options);
  reuse.style = style_ && style_->key == key;
  if (!reuse.style) style_ = std::make_unique<Style>(Style{key, PreparedStyle(options)});
  return style_->prepared;
}

StippleReport PreviewPipeline::draw(const std::string& input, const std::string& output, const StippleJob& job,
                                    PreviewReuse* reuse) {
  PreviewReuse local;
  PreviewReuse& used = reuse ? *reuse : local;
  checkOutput(output, job.output);
  const PreparedStyle& prepared = style(job.output, used);  // before the image, as runStippleJob
  StippleReport report;
  const Maps& loaded = maps(input, job, report, used);
  Points& placed = points(loaded, input, job, used);
  const StippleReport& sampled = placed.report;
  report.points = sampled.points;
  report.dropped = sampled.dropped;
  report.countKept = sampled.countKept;
  report.magnitude = sampled.magnitude;
  report.relaxIterationsRun = sampled.relaxIterationsRun;
  if (!used.points) report.sampleSeconds = sampled.sampleSeconds, report.relaxSeconds = sampled.relaxSeconds;
  report.warnings.insert(report.warnings.end(), sampled.warnings.begin(), sampled.warnings.end());

  const auto start = std::chrono::steady_clock::now();
  placed.drawing.invert = job.invert;
  OutputGroup outputs;
  const DrawingReport drawn = writeStyled(prepared.apply(placed.drawing), output, job.output);
  if (drawn.plotter) report.notes.push_back(describe(*drawn.plotter));
  outputs.commitAll();
  report.drawSeconds = secondsSince(start);
  return report;
}

StippleReport PreviewPipeline::saveFirstMap(const std::string& input, const std::string& path, const StippleJob& job,
                                            PreviewReuse* reuse) {
  PreviewReuse local;
  StippleReport report;
  const Maps& loaded = maps(input, job, report, reuse ? *reuse : local);
  const auto start = std::chrono::steady_clock::now();
  saveImportance(loaded.maps.front(), path);
  report.drawSeconds = secondsSince(start);
  return report;
}

}  // namespace stipple
