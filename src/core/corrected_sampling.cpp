#include "core/corrected_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/exact_count.hpp"

namespace stipple {

size_t correctPoints(std::vector<Sample>& points, size_t own, Corrector& correct, Rect image,
                     const PairRuleRun* pairs, std::vector<uint8_t>* shares) {
  // A border point replaced by a spare from anywhere left the border short of
  // dots (the last rows drew 0.53 of the image's darkness where the first drew
  // 0.70): one the table would move out keeps its sampled position instead.
  size_t keptInPlace = 0;
  std::vector<TableMove> moves;
  if (pairs) moves.reserve(points.size());
  std::vector<float> kept;  // the shares while the pair rule shortens them
  if (shares) kept.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    Sample& s = points[i];
    const Vec2 sampled = s.position, moved = correct(s);
    const bool inside = image.contains(moved);
    if (inside)
      s.position = moved;
    else if (i < own)
      ++keptInPlace;
    if (shares) kept[i] = inside ? static_cast<float>(correct.lastWeight()) : 0.0f;
    if (pairs) moves.push_back(tableMove(sampled, s.position));
  }
  if (pairs)
    shortenClosePairs(points, moves, pairs->densityPerImportance, pairs->options, pairs->map, shares ? &kept : nullptr);
  if (shares) {
    shares->resize(points.size());
    std::transform(kept.begin(), kept.end(), shares->begin(), shareByte);
  }
  return keptInPlace;
}

namespace {

// A set's points by rows of their sampled positions, cut into strips: the bands'
// edges (every `bandRows`, at least `halo`, so that a band's halo lies in its
// neighbours) and, inside each band, its first and last `halo` rows. A strip's points
// are kept as runs of consecutive indices (the sampler's order is spatially coherent).
class Strips {
 public:
  struct Run {
    uint32_t begin, end;
  };

  Strips(const std::vector<Sample>& samples, int height, int bandRows, int halo) : halo_(halo) {
    for (int y = 0; y < height; y += bandRows) bandEdges_.push_back(y);
    bandEdges_.push_back(height);
    for (size_t b = 0; b + 1 < bandEdges_.size(); ++b) {
      const int y0 = bandEdges_[b], y1 = bandEdges_[b + 1];
      for (int edge : {y0, std::min(y0 + halo, y1), std::max(y1 - halo, y0)}) stripEdges_.push_back(edge);
    }
    stripEdges_.push_back(height);
    std::sort(stripEdges_.begin(), stripEdges_.end());
    stripEdges_.erase(std::unique(stripEdges_.begin(), stripEdges_.end()), stripEdges_.end());
    std::vector<uint32_t> stripOfRow(static_cast<size_t>(height));
    for (size_t k = 0; k + 1 < stripEdges_.size(); ++k)
      std::fill(stripOfRow.begin() + stripEdges_[k], stripOfRow.begin() + stripEdges_[k + 1], static_cast<uint32_t>(k));
    runs_.resize(stripEdges_.size() - 1);
    for (size_t i = 0; i < samples.size();) {
      const uint32_t strip = stripOfRow[rowOf(samples[i], height)];
      size_t end = i + 1;
      while (end < samples.size() && stripOfRow[rowOf(samples[end], height)] == strip) ++end;
      runs_[strip].push_back({static_cast<uint32_t>(i), static_cast<uint32_t>(end)});
      i = end;
    }
  }

  size_t bands() const { return bandEdges_.size() - 1; }
  // The strips [first, last) of rows [y0, y1), which are strip edges.
  std::pair<size_t, size_t> stripsOf(int y0, int y1) const {
    const auto index = [&](int y) {
      return static_cast<size_t>(std::lower_bound(stripEdges_.begin(), stripEdges_.end(), y) - stripEdges_.begin());
    };
    return {index(y0), index(y1)};
  }
  std::pair<size_t, size_t> own(size_t band) const { return stripsOf(bandEdges_[band], bandEdges_[band + 1]); }
  // The strips of the rows the next band sees as its halo.
  std::pair<size_t, size_t> lastRows(size_t band) const {
    const int y0 = bandEdges_[band], y1 = bandEdges_[band + 1];
    return stripsOf(std::max(y0, y1 - halo_), y1);
  }
  std::pair<size_t, size_t> around(size_t band, bool below) const {
    const int y0 = bandEdges_[band], y1 = bandEdges_[band + 1], height = stripEdges_.back();
    return below ? stripsOf(y1, std::min(height, y1 + halo_)) : stripsOf(std::max(0, y0 - halo_), y0);
  }
  // Calls visit(i) for the points of strips [first, last), in order.
  template <class Visit>
  void forEachPoint(std::pair<size_t, size_t> strips, Visit&& visit) const {
    for (size_t k = strips.first; k < strips.second; ++k)
      for (const Run& run : runs_[k])
        for (uint32_t i = run.begin; i < run.end; ++i) visit(i);
  }

 private:
  static size_t rowOf(const Sample& s, int height) {
    return static_cast<size_t>(std::clamp(static_cast<int>(std::floor(s.position.y)), 0, height - 1));
  }

  int halo_;
  std::vector<int> bandEdges_, stripEdges_;
  std::vector<std::vector<Run>> runs_;
};

}  // namespace

// Band by band in row order. A band's last rows are the next band's halo, which
// it must read as sampled: their outcome is written back once it has read them.
size_t correctInBands(std::vector<Sample>& samples, Corrector& correct, Rect image, const PairRuleRun& pairs,
                      const RuleBands& bands, std::vector<uint8_t>* shares) {
  const double reach = pairShorteningReach(pairs.options);
  const int height = static_cast<int>(std::ceil(image.height()));
  const int reachRows = static_cast<int>(std::ceil(std::min(reach, 1.0 * height))) + 1;
  const int halo = bands.halo >= 0 ? std::min(bands.halo, reachRows) : reachRows;
  const double bandRows = 1.0 * reachRows * std::max(1, bands.halosPerBand);
  if (bandRows >= height || samples.size() < 2)
    return correctPoints(samples, samples.size(), correct, image, &pairs, shares);
  std::vector<uint8_t> bandShares;
  std::vector<uint8_t>* ownShares = shares ? &bandShares : nullptr;
  const Strips strips(samples, height, static_cast<int>(bandRows), halo);
  size_t dropped = 0;
  std::vector<Sample> points;
  if (shares) shares->assign(samples.size(), 255);
  std::vector<Vec2> held;  // the outcome of the last band's last rows, in strip order
  std::vector<uint8_t> heldShares;
  std::pair<size_t, size_t> heldStrips{0, 0};
  auto writeHeld = [&] {
    size_t k = 0;
    strips.forEachPoint(heldStrips, [&](uint32_t i) {
      if (shares) (*shares)[i] = heldShares[k];
      samples[i].position = held[k++];
    });
    held.clear();
    heldShares.clear();
  };
  for (size_t b = 0; b < strips.bands(); ++b) {
    points.clear();
    auto take = [&](uint32_t i) { points.push_back(samples[i]); };
    strips.forEachPoint(strips.own(b), take);
    const size_t own = points.size();
    strips.forEachPoint(strips.around(b, false), take);
    strips.forEachPoint(strips.around(b, true), take);
    writeHeld();
    dropped += correctPoints(points, own, correct, image, &pairs, ownShares);
    heldStrips = strips.lastRows(b);
    size_t k = 0;
    strips.forEachPoint({strips.own(b).first, heldStrips.first}, [&](uint32_t i) {
      if (shares) (*shares)[i] = bandShares[k];
      samples[i].position = points[k++].position;
    });
    for (; k < own; ++k) {
      held.push_back(points[k].position);
      if (shares) heldShares.push_back(bandShares[k]);
    }
  }
  writeHeld();
  return dropped;
}

namespace {

// The rule for the whole of a set of `points` in `image`.
PairRuleRun pairRuleFor(size_t points, Rect image, double magnitude, double rootScale, const ImportanceView& map) {
  return {pairShorteningFor(points, image.width() * image.height()), densityPerImportance(magnitude, rootScale), &map};
}

}  // namespace

CorrectedSet correctEvery(SampleSet set, const CorrectionTable& table, int width, int height,
                          const ImportanceView* map) {
  const Rect image{0, 0, static_cast<double>(width), static_cast<double>(height)};
  Corrector correct(table, set.magnitude, set.rootScale, map);
  CorrectedSet result;
  result.magnitude = set.magnitude;
  result.rootScale = set.rootScale;
  const size_t n = set.samples.size();
  if (map) {
    const PairRuleRun pairs = pairRuleFor(n, image, set.magnitude, set.rootScale, *map);
    result.dropped = correctInBands(set.samples, correct, image, pairs, {}, &result.tableShares);
  } else {
    result.dropped = correctPoints(set.samples, n, correct, image);
  }
  result.samples = std::move(set.samples);
  return result;
}

// ---------------------------------------------------------------------------
// Exactly N corrected points. The rule (documented in docs/relaxation.md):
// 1. candidates: sampleCount's, ordered as sampleCount admits them (AdmissionKey);
// 2. m := the ratio of the (N+1)-th candidate, the magnitude of the exact-N set
//    of sampleCount; every point is corrected with this m;
// 3. the first N candidates are corrected; one the table would move out of
//    the image keeps its sampled position (inside), so the border keeps its dots.
//
// Steps 2 and 3: the first N are compacted in place, in candidate order, and
// corrected. Without a table the same rule keeps the same points: sampleCount's set.
CorrectedSet sampleCountCorrected(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                                  const CorrectionTable* table, unsigned threads) {
  SampleSet set = sampleCandidates(importance, count, domain, threads);
  ExactCountRule rule(set.samples, count, set.magnitude);
  CorrectedSet result;
  result.magnitude = rule.magnitude();
  result.rootScale = set.rootScale;
  keepAdmitted(set.samples, rule);
  if (table != nullptr) {
    const ImportanceView& map = importance.base();
    const Rect image{0, 0, static_cast<double>(map.width), static_cast<double>(map.height)};
    Corrector correct(*table, result.magnitude, set.rootScale, &map);
    const size_t n = set.samples.size();
    const PairRuleRun pairs = pairRuleFor(n, image, result.magnitude, set.rootScale, map);
    result.dropped = correctInBands(set.samples, correct, image, pairs, {}, &result.tableShares);
  }
  result.samples = std::move(set.samples);
  return result;
}

}  // namespace stipple
