#include "pipeline/streamed_job.hpp"

#include <sys/resource.h>

#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>

#include "core/corrected_sampling.hpp"
#include "core/max_pyramid.hpp"
#include "core/pair_shortening.hpp"
#include "core/sampler.hpp"
#include "core/tiling.hpp"
#include "io/image_input.hpp"
#include "io/image_output.hpp"
#include "model_cv/importance_mat.hpp"
#include "pipeline/drawing_output.hpp"
#include "pipeline/importance_source.hpp"
#include "pipeline/style_stage.hpp"
#include "render/streamed_drawing.hpp"
#include "styles/shared_params.hpp"
#include "styles/style.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/read_file.hpp"

namespace stipple {

namespace {

// Rows read above and below a band at first, for the table's look at the importance
// around each point (two tile scales): more are read when a point needs them.
constexpr int kFirstHaloRows = 64;

// Candidates of -n ranked as the in-memory run ranks them (correction_table.cpp's RatioKey).
struct RankKey {
  double ratio;
  uint64_t value;
  bool operator<(const RankKey& o) const { return ratio < o.ratio || (ratio == o.ratio && value < o.value); }
};
RankKey rankOf(const Sample& s) { return {static_cast<double>(s.value) / s.importance, s.value}; }

// One band's importance: rows [top, bottom) of the picture, the band itself rows [y0, y1).
struct BandMap {
  cv::Mat values;
  int top = 0, y0 = 0, y1 = 0;
  int width() const { return values.cols; }
  ImportanceView core() const { return rows(y0, y1); }
  // Rows [r0, r1) of the picture, which the band must hold.
  ImportanceView rows(int r0, int r1) const {
    return {values.ptr<float>(r0 - top), values.cols, r1 - r0, static_cast<std::ptrdiff_t>(values.step1())};
  }
  // The picture's frame, `height` rows, of which only [top, bottom) may be looked at:
  // the table's probes in image coordinates, with the image's edges where it has them.
  ImportanceView inImageFrame(int height) const {
    const auto stride = static_cast<std::ptrdiff_t>(values.step1());
    return {values.ptr<float>(0) - static_cast<std::ptrdiff_t>(top) * stride, values.cols, height, stride};
  }
  // The whole image's domain moved to the band's first row (and by the ink's shift).
  SamplingDomain domain(int height, Vec2 inkShift) const {
    return {static_cast<double>(std::max(values.cols, height)), inkShift + Vec2{0, static_cast<double>(y0)}};
  }
};

class BandSource {
 public:
  BandSource(const std::string& input, const StippleJob& job, int bandRows, int styleRows,
             std::vector<std::string>& warnings)
      : input_(input), tone_(job.importance.tone), mode_(job.importance.colorMode), chain_(job.importance.filters),
        warnings_(warnings) {
    ReadOptions options;
    options.transfer = job.importance.transfer;
    if (mode_ == ColorMode::Luminance) options.luminanceWeights = chain_.readerWeights();  // colour modes read colour
    // The rows a band's read may span: its own, the pair rule's points around it, the probes,
    // the style's look around its points, the filters'.
    const int pairRows = static_cast<int>(std::ceil(largestPairShorteningReach())) + 1;
    bands_ = openImageBands(input, options,
                            bandRows + 2 * (pairRows + kFirstHaloRows + styleRows + chain_.rowsAround()));
  }
  int width() const { return bands_->size().width; }
  int height() const { return bands_->size().height; }

  size_t inks() const { return inkNames(mode_).size(); }

  // Rows [top, bottom) of every ink (those in the picture) read now, unless held: the
  // layers of one band ask for rows a little apart (each its own pair rule's reach), and
  // the band is then read once for all of them.
  void hold(int top, int bottom) {
    top = std::max(0, top), bottom = std::min(height(), bottom);
    if (top < bottom && (inks_.empty() || top < inksTop_ || bottom > heldBottom())) load(top, bottom);
  }
  std::pair<int, int> held() const { return {inksTop_, heldBottom()}; }

  // Rows [y0 - halo, y1 + halo) of ink `ink`'s importance (those in the picture). Every
  // ink of the last rows read is kept until other rows are read, so the inks of one band
  // are read and separated once (its rows of a wider read are the same values).
  BandMap read(int y0, int y1, int halo, size_t ink = 0) {
    BandMap band;
    band.y0 = y0, band.y1 = y1;
    band.top = std::max(0, y0 - halo);
    const int bottom = std::min(height(), y1 + halo);
    hold(band.top, bottom);
    band.values = inks_[ink].rowRange(band.top - inksTop_, bottom - inksTop_);
    return band;
  }

 private:
  // Every ink of rows [top, bottom). The filters' rows around them are read too, and cut
  // away once the chain has run.
  void load(int top, int bottom) {
    inks_.clear();  // the last rows' memory goes before the next rows are read
    const int readTop = std::max(0, top - chain_.rowsAround());
    const int readBottom = std::min(height(), bottom + chain_.rowsAround());
    LinearImage light = bands_->rows(readTop, readBottom);
    for (const std::string& w : light.warnings)
      if (std::find(warnings_.begin(), warnings_.end(), w) == warnings_.end()) warnings_.push_back(w);
    if (light.floatingPoint && light.peak > 1 && !chain_.takesHighDynamicRange())
      throw UserError(input_ + ": high dynamic range (values up to " + shortNumber(static_cast<float>(light.peak)) +
                      "): a streamed run cannot tone map the whole picture; give --filter none or exposure, or "
                      "tone map it first");
    inks_ = chain_.inks(std::move(light.pixels), mode_, tone_, top - readTop, readBottom - bottom, input_);
    inksTop_ = top;
  }

  std::string input_;
  Tone tone_;
  ColorMode mode_;
  BandChain chain_;
  std::vector<cv::Mat> inks_;  // the last rows read, one map an ink
  int inksTop_ = 0;
  int heldBottom() const { return inks_.empty() ? inksTop_ : inksTop_ + inks_.front().rows; }
  std::vector<std::string>& warnings_;
  std::unique_ptr<ImageBands> bands_;
};

int bandCount(int height, int bandRows) { return (height + bandRows - 1) / bandRows; }

std::pair<int, int> rowsOf(int band, int bandRows, int height) {
  return {band * bandRows, std::min(height, (band + 1) * bandRows)};
}

std::string requestOf(const StippleJob& job) {
  const std::string tone = job.importance.tone == Tone::Perceptual ? " tone=perceptual" : "";
  if (job.magnitude) return OIIO::Strutil::fmt::format("m={:.17g}{}", *job.magnitude, tone);
  return "n=" + std::to_string(job.points.value_or(kDefaultPoints)) + tone;
}

// -m: one look at every band, for each layer's count and integral.
void planMagnitude(BandSource& source, const StippleJob& job, unsigned threads, std::vector<StreamPlan>& plans) {
  const StreamPlan& shape = plans.front();
  for (StreamPlan& plan : plans) plan.magnitude = *job.magnitude;
  for (int b = 0; b < bandCount(shape.height, shape.bandRows); ++b) {
    const auto [y0, y1] = rowsOf(b, shape.bandRows, shape.height);
    for (StreamPlan& plan : plans) {
      const BandMap band = source.read(y0, y1, 0, plan.ink);
      const MaxPyramid pyramid(band.core());
      addRowSums(band.core(), plan.integral);
      plan.points +=
          sampleByMagnitude(pyramid, plan.magnitude, band.domain(plan.height, plan.inkShift), threads).samples.size();
      if (plan.points > kMaxPoints)
        throw UserError(OIIO::Strutil::fmt::format("-m {:g} gives more than the limit of {} points{}: lower -m",
                                                   plan.magnitude, kMaxPoints,
                                                   plans.size() > 1 ? " in one layer" : ""));
    }
  }
}

// One layer's search for the magnitude of -n, as sampleCandidates searches it.
struct CountSearch {
  size_t count = 0;
  double magnitude = 0;
  std::vector<RankKey> keys;  // the candidates' ranks at `magnitude`
  bool exhausted = false, done = false;
};

// The N smallest (ratio, value) of the search are kept: the plan's cut.
void finishCount(CountSearch& search, StreamPlan& plan) {
  plan.magnitude = search.magnitude;
  plan.points = std::min(search.count, search.keys.size());
  search.done = true;
  if (search.keys.size() > search.count) {
    const auto nth = search.keys.begin() + static_cast<std::ptrdiff_t>(search.count);
    std::nth_element(search.keys.begin(), nth, search.keys.end());
    plan.cut = true;
    plan.cutRatio = nth->ratio;
    plan.cutValue = nth->value;
  }
  search.keys = {};
}

// -n: the integrals (one a layer), N shared among the layers by them (pointsPerInk), then
// each layer's candidates' ranks at a magnitude that gives more than its count, as
// sampleCount and sampleCountCorrected choose it. The layers search together: each pass
// reads every band once.
void planCount(BandSource& source, const StippleJob& job, unsigned threads, std::vector<StreamPlan>& plans) {
  const int height = plans.front().height, bandRows = plans.front().bandRows, bands = bandCount(height, bandRows);
  for (int b = 0; b < bands; ++b) {
    const auto [y0, y1] = rowsOf(b, bandRows, height);
    for (StreamPlan& plan : plans) addRowSums(source.read(y0, y1, 0, plan.ink).core(), plan.integral);
  }
  const size_t total = job.points.value_or(kDefaultPoints);
  std::vector<double> integrals;
  for (const StreamPlan& plan : plans) integrals.push_back(plan.integral);
  const std::vector<size_t> counts = plans.size() == 1 ? std::vector<size_t>{total} : pointsPerInk(integrals, total);
  const SamplingDomain whole = SamplingDomain::forImage(plans.front().width, height);
  std::vector<CountSearch> searches(plans.size());
  for (size_t k = 0; k < plans.size(); ++k) {
    const size_t count = searches[k].count = counts[k];
    searches[k].done = count == 0 || !(plans[k].integral > 0);
    const double margin = 1.03 + 4 / std::sqrt(static_cast<double>(count));
    if (!searches[k].done)
      searches[k].magnitude = magnitudeForCount(plans[k].integral, static_cast<double>(count), whole) * margin;
  }
  const auto searching = [&] { return std::any_of(searches.begin(), searches.end(), [](const CountSearch& c) { return !c.done; }); };
  for (int pass = 0; searching(); ++pass) {
    for (CountSearch& search : searches) search.keys.clear(), search.exhausted = pass >= 63;
    for (int b = 0; b < bands; ++b) {
      const auto [y0, y1] = rowsOf(b, bandRows, height);
      for (size_t k = 0; k < plans.size(); ++k) {
        if (searches[k].done) continue;
        const BandMap band = source.read(y0, y1, 0, plans[k].ink);
        const SampleSet set = sampleByMagnitude(MaxPyramid(band.core()), searches[k].magnitude,
                                                band.domain(height, plans[k].inkShift), threads);
        searches[k].exhausted = searches[k].exhausted || set.stats.depthLimitReached;
        for (const Sample& s : set.samples) searches[k].keys.push_back(rankOf(s));
      }
    }
    for (size_t k = 0; k < plans.size(); ++k) {
      CountSearch& search = searches[k];
      if (search.done) continue;
      if (search.keys.size() > search.count || search.exhausted) {
        finishCount(search, plans[k]);
        continue;
      }
      const double have = static_cast<double>(std::max<size_t>(search.keys.size(), 1));
      search.magnitude *= std::clamp(1.2 * static_cast<double>(search.count + 1) / have, 1.5, 1e6);
    }
  }
}

// The rows the table looks at around the band's points (two tile scales each), or 0
// when the rows read cover them.
int haloShortfall(const std::vector<Sample>& samples, double magnitude, double rootScale, const BandMap& band,
                  int height) {
  const int bottom = band.top + band.values.rows;
  double need = 0;
  for (const Sample& s : samples) {
    const double reach = 2 * localFrame(s, magnitude, rootScale).scale + 2;
    if (band.top > 0) need = std::max(need, band.top - (s.position.y - reach));
    if (bottom < height) need = std::max(need, s.position.y + reach - bottom);
  }
  return need > 0 ? static_cast<int>(std::ceil(need)) : 0;
}

// The points of rows [r0, r1) as the in-memory run has them: sampled in image
// coordinates, then the -n rank cut.
SampleSet sampleRows(const BandMap& band, int r0, int r1, const StreamPlan& plan, unsigned threads) {
  const SamplingDomain domain{static_cast<double>(std::max(plan.width, plan.height)),
                              plan.inkShift + Vec2{0, static_cast<double>(r0)}};
  SampleSet set;
  set.rootScale = rootTile(domain.referenceSize).scale;
  if (r1 > r0) set = sampleByMagnitude(MaxPyramid(band.rows(r0, r1)), plan.magnitude, domain, threads);
  size_t kept = 0;
  const RankKey cut{plan.cutRatio, plan.cutValue};
  for (Sample s : set.samples) {
    if (plan.cut && !(rankOf(s) < cut)) continue;
    s.position.y += r0;  // exact: the sampler subtracted it
    set.samples[kept++] = s;
  }
  set.samples.resize(kept);
  set.magnitude = plan.cut ? plan.cutRatio : plan.magnitude;
  return set;
}

// The table's moves of a band and of the points around it, then their close pairs
// shortened as the in-memory run shortens them: the band's points come first.
CorrectedSet correctWithHalo(SampleSet band, SampleSet around, const BandMap& map, const StippleJob& job,
                             const StreamPlan& plan, const PairShortening& pairs, StippleReport& report) {
  const size_t bandPoints = band.samples.size();
  std::vector<Sample>& points = band.samples;
  points.insert(points.end(), around.samples.begin(), around.samples.end());
  const ImportanceView frame = map.inImageFrame(plan.height);
  const Rect image{0, 0, static_cast<double>(plan.width), static_cast<double>(plan.height)};
  Corrector correct(*job.correction, band.magnitude, band.rootScale, &frame);
  const PairRuleRun rule{pairs, densityPerImportance(band.magnitude, band.rootScale), &frame};
  CorrectedSet corrected;
  report.dropped += correctPoints(points, bandPoints, correct, image, &rule, &corrected.tableShares);
  points.resize(bandPoints);
  corrected.tableShares.resize(bandPoints);
  corrected.samples = std::move(points);
  return corrected;
}

// The rows the style reads around the points' rows (`styleRows` each, BandNeeds) beyond
// those the band's map holds, or 0: where the map reaches the image's edge, the edge is
// the whole map's.
int styleShortfall(const std::vector<Sample>& samples, int styleRows, const BandMap& map, int height) {
  if (styleRows == 0) return 0;
  const int bottom = map.top + map.values.rows;
  int need = 0;
  for (const Sample& s : samples) {
    const int row = std::clamp(static_cast<int>(s.position.y), 0, height - 1);  // as markAngles picks it
    if (map.top > 0) need = std::max(need, map.top - (row - styleRows));
    if (bottom < height) need = std::max(need, row + styleRows + 1 - bottom);
  }
  return need;
}

// A band's points as placed, and the map they were placed on (the rows around the band).
struct PlacedBand {
  CorrectedSet points;
  BandMap map;
};

PairShortening pairsOf(const StreamPlan& plan) {
  return pairShorteningFor(plan.points, static_cast<double>(plan.width) * plan.height);
}

// The rows sampled for the band's points' neighbours within the pair rule's reach.
std::pair<int, int> pairRows(int y0, int y1, const PairShortening& pairs, const StreamPlan& plan) {
  const int reach = static_cast<int>(std::ceil(pairShorteningReach(pairs))) + 1;
  return {std::max(0, y0 - reach), std::min(plan.height, y1 + reach)};
}

// The rows read around those at first: the table's halo, the pair rule's probes, the style's.
int firstHalo(const PairShortening& pairs, int styleRows) {
  return std::max({kFirstHaloRows, static_cast<int>(std::ceil(pairs.probeDistance)) + 2, styleRows + 8});
}

// The rows placeBand reads first for the band's layer of `plan`.
std::pair<int, int> firstRead(int y0, int y1, const StippleJob& job, const StreamPlan& plan, int styleRows) {
  if (plan.points == 0) return {y0, y0};
  if (!job.correction) return {y0 - styleRows, y1 + styleRows};
  const PairShortening pairs = pairsOf(plan);
  const auto [w0, w1] = pairRows(y0, y1, pairs, plan);
  const int halo = firstHalo(pairs, styleRows);
  return {w0 - halo, w1 + halo};
}

// The band's points as the in-memory run places them: sampled in image coordinates,
// the -n rank cut, then the table (with its look at the importance around each
// point) and the pair rule, which needs the points within its reach of the band:
// those rows are sampled too, and their points dropped after. The map read holds the
// rows the style reads around the placed points.
PlacedBand placeBand(BandSource& source, int y0, int y1, const StippleJob& job, unsigned threads,
                     const StreamPlan& plan, int styleRows, StippleReport& report) {
  if (plan.points == 0) return {};  // a layer without points (an ink the picture does not need)
  if (!job.correction) {
    PlacedBand raw;
    for (int halo = styleRows;;) {
      raw.map = source.read(y0, y1, halo, plan.ink);
      raw.points.samples = sampleRows(raw.map, y0, y1, plan, threads).samples;
      const int more = styleShortfall(raw.points.samples, styleRows, raw.map, plan.height);
      if (more == 0) return raw;
      halo += more;
    }
  }
  const PairShortening pairs = pairsOf(plan);
  const auto [w0, w1] = pairRows(y0, y1, pairs, plan);
  for (int halo = firstHalo(pairs, styleRows);;) {
    BandMap map = source.read(w0, w1, halo, plan.ink);
    SampleSet band = sampleRows(map, y0, y1, plan, threads);
    SampleSet around = sampleRows(map, w0, y0, plan, threads);
    SampleSet below = sampleRows(map, y1, w1, plan, threads);
    around.samples.insert(around.samples.end(), below.samples.begin(), below.samples.end());
    int more = std::max(haloShortfall(band.samples, band.magnitude, band.rootScale, map, plan.height),
                        haloShortfall(around.samples, band.magnitude, band.rootScale, map, plan.height));
    if (more > 0) {
      halo += more;
      continue;
    }
    StippleReport attempt;  // its drops counted once, for the read that holds the style's rows
    CorrectedSet placed = correctWithHalo(std::move(band), std::move(around), map, job, plan, pairs, attempt);
    more = styleShortfall(placed.samples, styleRows, map, plan.height);  // the table moved them
    if (more > 0) {
      halo += more;
      continue;
    }
    report.dropped += attempt.dropped;
    return {std::move(placed), std::move(map)};
  }
}

// The style declares what a band of points needs (StyleInfo::bandNeeds: the map rows
// around each point), and each option whether it needs every mark at once
// (params/param.hpp), given or by default. Resolved here, once a run.
ResolvedStyle streamableStyle(const OutputOptions& output) {
  ResolvedStyle style = resolveStyle(output.style, output.styleOptions);
  const StyleOptions options(style.info->name, style.info->params, style.keyValues);
  const BandNeeds needs = bandNeedsOf(*style.info, options);
  if (!needs.wholeDrawing.empty())
    throw UserError("--style " + style.info->name + " with --band-rows: " + needs.wholeDrawing);
  return style;
}

// The run's style, once everything else about the run is known to stream.
ResolvedStyle checkStreamable(const StippleJob& job, const StreamOptions& stream) {
  if (stream.bandRows <= 0) throw UserError("--band-rows must be at least 1");
  if (job.importance.colorMode != ColorMode::Luminance && stream.tile.count > 1)
    throw UserError("--tile draws one ink: stipple merge joins one-layer drawings; leave out --color or --tile");
  if (job.importance.colorMode != ColorMode::Luminance && !stream.planPath.empty())
    throw UserError("--stream-plan holds one ink's plan: leave out --color or --stream-plan");
  static_cast<void>(BandChain(job.importance.filters));  // a filter that needs the whole picture is named
  if (job.relaxIterations != 0)
    throw UserError("a streamed run (--band-rows) does not relax across bands yet: give --relax 0 "
                    "(the relaxation table still moves the points)");
  if (!job.saveImportancePath.empty()) throw UserError("--save-importance needs the whole map: not with --band-rows");
  return streamableStyle(job.output);
}

// One plan a layer (ink), in inksOf's order; luminance's may be read from or written to
// --stream-plan.
std::vector<StreamPlan> planFor(BandSource& source, const StippleJob& job, const StreamOptions& stream) {
  StreamPlan shape;
  shape.width = source.width();
  shape.height = source.height();
  shape.bandRows = stream.bandRows;
  shape.request = requestOf(job);
  if (!stream.planPath.empty() && std::filesystem::exists(stream.planPath)) {
    const StreamPlan read = parseStreamPlan(readSmallFile(stream.planPath, "stream plan"), stream.planPath);
    if (read.width != shape.width || read.height != shape.height || read.bandRows != shape.bandRows ||
        read.request != shape.request)
      throw UserError(stream.planPath + ": a plan for another image or request (" + std::to_string(read.width) + " x " +
                      std::to_string(read.height) + ", " + std::to_string(read.bandRows) + " rows a band, " +
                      read.request + "): remove it to compute a new one");
    return {read};
  }
  std::vector<StreamPlan> plans(source.inks(), shape);
  for (size_t k = 0; k < plans.size(); ++k) {
    plans[k].ink = k;
    plans[k].inkShift = inkShift(k, std::max(shape.width, shape.height));
  }
  if (job.magnitude)
    planMagnitude(source, job, job.samplerThreads, plans);
  else
    planCount(source, job, job.samplerThreads, plans);
  if (!stream.planPath.empty()) writeFileAtomically(stream.planPath, formatStreamPlan(plans.front()));
  return plans;
}

// A streamed PNG's rows, to the I/O layer's row-by-row writer (the in-memory run's too).
class PngFile : public PngRows {
 public:
  PngFile(const std::string& path, int width, int height, int channels, int zlibLevel)
      : png_(path, width, height, channels, zlibLevel) {}
  void write(const unsigned char* rows, int count) override { png_.writeRows(rows, count); }
  void finish() override { png_.finish(); }

 private:
  SrgbPngWriter png_;
};

// The band's points as the drawing takes them, on `map` (the rows around the band).
Layer bandLayer(const CorrectedSet& placed, const StippleJob& job, const StreamPlan& plan, const ImportanceMap* map,
                int mapTop) {
  Layer layer;
  layer.map = map;
  layer.mapTop = mapTop;
  layer.relaxed = job.correction != nullptr;
  layer.totals = Layer::Totals{plan.integral, plan.points};
  layer.points.reserve(placed.samples.size());
  appendStipples(placed, 0, placed.samples.size(), layer);
  return layer;
}

// The rows of the band's map that its style reads around the placed points (those the
// band holds: placeBand read them), as the style takes them, with their first row's place
// in the image; no rows when it reads none. Its ink and name are the layer's (inksOf).
struct StyleMap {
  ImportanceMap map;
  int top = 0;
};
StyleMap styleMapOf(const PlacedBand& band, int styleRows, int height, const Ink& ink) {
  StyleMap out;
  out.map.name = ink.name;
  std::copy(ink.rgb, ink.rgb + 3, out.map.inkRgb);
  if (styleRows == 0 || band.points.samples.empty()) return out;
  int first = height, last = 0;
  for (const Sample& s : band.points.samples) {
    const int row = std::clamp(static_cast<int>(s.position.y), 0, height - 1);
    first = std::min(first, row), last = std::max(last, row);
  }
  out.top = std::max(band.map.top, first - styleRows);
  const int bottom = std::min(band.map.top + band.map.values.rows, last + styleRows + 1);
  out.map.values = floatImageOf(band.map.values.rowRange(out.top - band.map.top, bottom - band.map.top));
  return out;
}

// The style with the option it takes from the mean mark area of every point
// (BandNeeds::meanAreaOption) given its value: the areas summed band by band over the
// whole image (a tile's run too), so that each band is drawn as the whole layer is. The
// sum runs in band order where the in-memory run's runs in the sampler's: the value may
// differ in its last bits.
ResolvedStyle withMeanAreaOption(ResolvedStyle resolved, const BandNeeds& needs, BandSource& source,
                                 const StippleJob& job, const StreamPlan& plan) {
  const StyleOptions options(resolved.info->name, resolved.info->params, resolved.keyValues);
  double sum = 0;
  size_t count = 0;
  StippleReport scratch;  // the bands are placed again to be drawn: their drops counted then
  for (int b = 0; b < bandCount(plan.height, plan.bandRows); ++b) {
    const auto [y0, y1] = rowsOf(b, plan.bandRows, plan.height);
    const PlacedBand placed = placeBand(source, y0, y1, job, job.samplerThreads, plan, 0, scratch);
    const std::vector<double> areas = markAreas({bandLayer(placed.points, job, plan, nullptr, 0), plan.width, plan.height}, options);
    sum += std::accumulate(areas.begin(), areas.end(), 0.0);
    count += areas.size();
  }
  if (count == 0) return resolved;  // the style's own rule for no marks
  const std::string name = needs.meanAreaOption + "=";
  auto& values = resolved.keyValues;
  values.erase(std::remove_if(values.begin(), values.end(), [&](const std::string& v) { return v.rfind(name, 0) == 0; }),
               values.end());
  values.push_back(OIIO::Strutil::fmt::format("{}{:.17g}", name, needs.fromMeanArea(sum / static_cast<double>(count), options)));
  return resolved;
}

// A streamed PNG draws round dots in strips (render/streamed_drawing.hpp), a PDF strokes
// them in a total order; other marks are drawn by writePng over the whole page, and
// filled in the PDF in batches of 512 in the marks' order, which a band order changes.
void checkDotsOnly(const PreparedStyle& style, const std::string& name, const std::string& output) {
  Drawing empty;
  empty.layers.emplace_back();
  if (style.apply(empty).layers.front().shape != MarkShape::Circle)
    throw UserError(output + ": a streamed " + (std::filesystem::path(output).extension() == ".png" ? "PNG" : "PDF") +
                    " draws --style dots only, not " + name + ": write .svg or .csv, or leave out --band-rows");
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TileChoice parseTile(const std::string& text) {
  const auto whole = [](std::string_view t, int& value) {
    const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
    return !t.empty() && error == std::errc() && end == t.data() + t.size();
  };
  const size_t slash = text.find('/');
  TileChoice tile;
  if (slash == std::string::npos || !whole(std::string_view(text).substr(0, slash), tile.index) ||
      !whole(std::string_view(text).substr(slash + 1), tile.count) || tile.count < 1 || tile.index < 1 ||
      tile.index > tile.count || tile.count > 1000000)
    throw UserError("bad --tile '" + text + "': want K/N with 1 <= K <= N, e.g. 3/8");
  return tile;
}

std::pair<int, int> tileBands(int bands, TileChoice tile) {
  const auto edge = [&](int k) { return static_cast<int>(static_cast<long long>(bands) * k / tile.count); };
  return {edge(tile.index - 1), edge(tile.index)};
}

std::string formatStreamPlan(const StreamPlan& p) {
  return OIIO::Strutil::fmt::format(
      "stipple stream plan 1\nwidth {}\nheight {}\nband_rows {}\nrequest {}\nintegral {:.17g}\nmagnitude {:.17g}\n"
      "cut {}\ncut_ratio {:.17g}\ncut_value {}\npoints {}\n",
      p.width, p.height, p.bandRows, p.request, p.integral, p.magnitude, p.cut ? 1 : 0, p.cutRatio, p.cutValue,
      p.points);
}

StreamPlan parseStreamPlan(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != "stipple stream plan 1") throw UserError(path + ": not a stipple stream plan");
  std::map<std::string, std::string> fields;
  while (std::getline(in, line)) {
    const size_t space = line.find(' ');
    if (space == std::string::npos) throw UserError(path + ": bad line '" + line + "'");
    fields[line.substr(0, space)] = line.substr(space + 1);
  }
  const auto field = [&](const char* name) {
    const auto it = fields.find(name);
    if (it == fields.end()) throw UserError(path + ": no " + name + " line");
    return it->second;
  };
  const auto number = [&](const char* name) {
    const std::string t = field(name);
    double v = 0;
    const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (error != std::errc() || end != t.data() + t.size() || !std::isfinite(v) || v < 0)
      throw UserError(path + ": bad " + name + " '" + t + "'");
    return v;
  };
  const auto integer = [&](const char* name) {
    const std::string t = field(name);
    uint64_t v = 0;
    const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (error != std::errc() || end != t.data() + t.size()) throw UserError(path + ": bad " + name + " '" + t + "'");
    return v;
  };
  StreamPlan p;
  const uint64_t width = integer("width"), height = integer("height"), rows = integer("band_rows");
  if (width < 1 || height < 1 || rows < 1 || width > 1u << 30 || height > 1u << 30 || rows > 1u << 30)
    throw UserError(path + ": bad size");
  p.width = static_cast<int>(width), p.height = static_cast<int>(height), p.bandRows = static_cast<int>(rows);
  p.request = field("request");
  p.integral = number("integral");
  p.magnitude = number("magnitude");
  p.cut = integer("cut") != 0;
  p.cutRatio = number("cut_ratio");
  p.cutValue = integer("cut_value");
  p.points = integer("points");
  return p;
}

StippleReport runStreamedJob(const std::string& input, const std::string& output, const StippleJob& job,
                             const StreamOptions& stream) {
  const ResolvedStyle resolved = checkStreamable(job, stream);
  checkOutput(output, job.output);
  const std::filesystem::path extension = std::filesystem::path(output).extension();
  if (stream.tile.count > 1 && (extension == ".png" || extension == ".pdf"))
    throw UserError(output + ": --tile writes .svg or .csv tiles, which stipple merge joins; a PNG or PDF is one run's");
  PreparedStyle style(resolved);  // checked before the long work, and resolved once for every band
  const BandNeeds needs = style.bandNeeds();
  const int styleRows = needs.mapRows;
  if (extension == ".png" || extension == ".pdf") checkDotsOnly(style, resolved.info->name, output);
  if (needs.fromMeanArea && job.importance.colorMode != ColorMode::Luminance)  // in memory each layer takes its own
    throw UserError("--style " + resolved.info->name + " with --band-rows and --color: " + needs.meanAreaOption +
                    "=0 takes each layer's own value from all its marks; give --style-opt " + needs.meanAreaOption + "=W");
  StippleReport report;
  auto start = std::chrono::steady_clock::now();
  BandSource source(input, job, stream.bandRows, styleRows, report.warnings);
  const std::vector<StreamPlan> plans = planFor(source, job, stream);
  const StreamPlan& plan = plans.front();  // the image's size and bands: every layer's
  report.loadSeconds = secondsSince(start);
  report.magnitude = plans.back().cut ? plans.back().cutRatio : plans.back().magnitude;  // as in memory: the last layer's
  report.countKept = !job.magnitude;

  start = std::chrono::steady_clock::now();
  if (needs.fromMeanArea) style = PreparedStyle(withMeanAreaOption(resolved, needs, source, job, plan));
  OutputGroup outputs;
  const std::string note = stream.tile.count > 1 ? OIIO::Strutil::fmt::format("<!-- stipple tile {}/{} -->",
                                                                               stream.tile.index, stream.tile.count)
                                                 : "";
  const int pngLevel = job.output.pngLevel;
  const std::vector<Ink> inks = inksOf(job.importance.colorMode);
  std::vector<ImportanceMap> inkMaps;
  for (const Ink& ink : inks) inkMaps.push_back(styleMapOf({}, 0, plan.height, ink).map);
  StreamedDrawing drawing(
      output, job.output, plan.width, plan.height, job.invert,
      [&style](const Drawing& d) { return style.apply(d).layers; }, note,
      [pngLevel](const std::string& path, int width, int height, int channels) -> std::unique_ptr<PngRows> {
        return std::make_unique<PngFile>(path, width, height, channels, pngLevel);
      },
      inkMaps);
  // Every layer of band b, placed and styled as the in-memory run's layers (their maps
  // are kept while `visit` draws them).
  // The rows of every ink are read once a band: those every layer reads first, and as many
  // around the band as the last band's layers needed in the end (sparse inks' tiles reach
  // far; rows read and not looked at change nothing).
  std::pair<int, int> lastReach{0, 0};
  const auto eachBand = [&](int b, StippleReport& counted, const auto& visit) {
    const auto [y0, y1] = rowsOf(b, plan.bandRows, plan.height);
    std::vector<StyleMap> maps;
    std::vector<PlacedBand> placed;
    int top = y0 - lastReach.first, bottom = y1 + lastReach.second;
    for (const StreamPlan& layer : plans) {
      const auto [first, last] = firstRead(y0, y1, job, layer, styleRows);
      top = std::min(top, first), bottom = std::max(bottom, last);
    }
    if (plans.size() > 1) source.hold(top, bottom);
    for (const StreamPlan& layer : plans) {
      placed.push_back(placeBand(source, y0, y1, job, job.samplerThreads, layer, styleRows, counted));
      maps.push_back(styleMapOf(placed.back(), styleRows, plan.height, inks[layer.ink]));
      placed.back().map = BandMap{};  // what the style reads is in maps
    }
    if (y0 > 0 && y1 < plan.height) lastReach = {y0 - source.held().first, source.held().second - y1};
    std::vector<Layer> layers;
    for (size_t k = 0; k < plans.size(); ++k)
      layers.push_back(bandLayer(placed[k].points, job, plans[k], &maps[k].map, maps[k].top));
    visit(layers, std::pair{y0, y1});
  };
  const auto [first, last] = tileBands(bandCount(plan.height, plan.bandRows), stream.tile);
  size_t imagePoints = 0;
  for (const StreamPlan& layer : plans) imagePoints += layer.points;
  drawing.expectMarks(imagePoints);
  for (int b = first; b < last; ++b)
    eachBand(b, report, [&](const std::vector<Layer>& layers, std::pair<int, int> rows) {
      drawing.addBand(layers, rows);
      for (const Layer& layer : layers) report.points += layer.points.size();
    });
  drawing.finish();
  outputs.commitAll();
  report.sampleSeconds = secondsSince(start);
  warnIfNoPoints(input, std::max(report.points, imagePoints), job, report);  // a tile may hold none of many
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) report.loadPeakMegabytes = usage.ru_maxrss / 1024.0;
  report.notes.push_back(OIIO::Strutil::fmt::format(
      "streamed {} x {} in bands of {} rows (bands {}..{} of {}): {} points{}; peak memory {:.0f} MB", plan.width,
      plan.height, plan.bandRows, first + 1, last, bandCount(plan.height, plan.bandRows), report.points,
      plans.size() > 1 ? OIIO::Strutil::fmt::format(" in {} layers", plans.size()) : "", report.loadPeakMegabytes));
  return report;
}

}  // namespace stipple
