#include "core/corrector.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace stipple {

Corrector::Corrector(const CorrectionTable& table, double magnitude, double rootScale, const ImportanceView* map)
    : table_(table), map_(map), digits_(table.structuralDigits), magnitude_(magnitude) {
  const int bins = table.importanceBins;
  while (startsPerLevel_ < bins) startsPerLevel_ *= 2;  // room for bins − 1 starts, padded by +inf
  binStarts_.assign(static_cast<size_t>(kDeepestLevel + 1) * static_cast<size_t>(startsPerLevel_),
                    std::numeric_limits<double>::infinity());
  // The inverse of positionInLevel: T = (φ^{2(k + b/n)} − 1) / √5.
  for (int level = 0; level <= kDeepestLevel; ++level)
    for (int b = 1; b < bins; ++b)
      binStarts_[static_cast<size_t>(level * startsPerLevel_ + b - 1)] =
          std::expm1(kLogPhiSquared * (level + static_cast<double>(b) / bins)) / std::sqrt(5.0);
  classOfCode_.resize(size_t{1} << digits_);
  for (unsigned code = 0; code < classOfCode_.size(); ++code) classOfCode_[code] = static_cast<uint16_t>(zeckendorfIndex(code));
  for (int level = 0; level <= kDeepestLevel; ++level) scales_.push_back(rootScale * inversePhiPower(level));
  // Maps have runs of equal values (8-bit sources, flat regions), so most points
  // find their frame here. NaN matches nothing.
  recent_.assign(size_t{1} << kRecentBits, {std::numeric_limits<float>::quiet_NaN(), 0, nullptr, 0});
}

namespace {

// log2(x) to within 0.005 from the float's bits (0 gives about −127): no call,
// no cache; the weight below needs importance ratios to a fraction of a bin.
float fastLog2(float x) {
  const uint32_t bits = std::bit_cast<uint32_t>(x);
  const float mantissa = static_cast<float>(bits & 0x7fffffu) * (1.0f / 8388608.0f);
  return static_cast<float>(static_cast<int>(bits >> 23) - 127) + mantissa * (1.0f + 0.346607f * (1.0f - mantissa));
}

}  // namespace

// How much of its move a point keeps where the importance changes around it:
// the table was learnt where every neighbour has the point's level and bin, and
// moving a point at a transition as if it were not makes close pairs. Probes on
// rings of radius s_k and 2·s_k (the second counting half) find the largest
// difference in importance bins, |log_{φ²}(I_probe / I)| · n_iv, from the
// point's; the move fades out linearly and is gone at kFadeBins
// (docs/relaxation.md, section 8, measures the choices).
double Corrector::neighbourhoodWeight(const Sample& s, double scale, size_t dir) const {
  constexpr int kRings = 2, kProbes = 5;
  constexpr double kFadeBins = 12;
  const double binsPerOctave = table_.importanceBins / std::log2(kPhi * kPhi);
  const float here = fastLog2(s.importance);
  float worst = 0;
  for (int ring = 0; ring < kRings; ++ring) {
    const double radius = (ring + 1) * scale;
    const float falloff = 1 - static_cast<float>(ring) / kRings;
    for (int j = 0; j < kProbes; ++j) {
      // Five directions 72° apart, the second ring turned by 36°: dir + 4j + 2·ring < 40.
      const Vec2 p = s.position + radius * kDirections[dir + static_cast<size_t>(4 * j + 2 * ring)];
      const int x = std::clamp(static_cast<int>(p.x), 0, map_->width - 1);
      const int y = std::clamp(static_cast<int>(p.y), 0, map_->height - 1);
      worst = std::max(worst, falloff * std::abs(fastLog2(map_->at(x, y)) - here));
    }
  }
  return std::max(0.0, 1 - worst * binsPerOctave / kFadeBins);
}

int Corrector::binAt(double threshold, int level) const {
  // The number of bin starts at or below T, by halving a power-of-two range:
  // a fixed number of steps the compiler turns into conditional moves.
  const double* starts = binStarts_.data() + static_cast<std::ptrdiff_t>(level) * startsPerLevel_;
  int passed = 0;
  for (int half = startsPerLevel_ / 2; half >= 1; half /= 2)
    if (starts[passed + half - 1] <= threshold) passed += half;
  return passed;
}

Corrector::Frame Corrector::frameAtLevel(float importance, int level) const {
  const double threshold = magnitude_ * importance;  // as localFrame computes it
  const size_t row = static_cast<size_t>(binAt(threshold, level)) * static_cast<size_t>(table_.structuralClasses());
  return {importance, level, table_.offsets.data() + row, scales_[static_cast<size_t>(level)]};
}

Corrector::Frame Corrector::computeFrame(float importance) const {
  return frameAtLevel(importance, localLevel(magnitude_ * importance));
}

Corrector::Frame Corrector::clampedFrame(const Sample& sample) const {
  return frameAtLevel(sample.importance, sample.birthLevel);
}

}  // namespace stipple
