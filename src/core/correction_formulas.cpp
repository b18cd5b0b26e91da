#include "core/correction_formulas.hpp"

#include <algorithm>
#include <cmath>

#include "core/tiling.hpp"

namespace stipple {

namespace {

// Where T sits inside level `level`, in [0, 1): frac(log_{φ²}(1 + √5·T)) of
// section 6, measured against the level the frame uses, so that i_v and the
// frame never disagree at a level boundary (where the logarithm drifts).
double positionInLevel(double threshold, int level) {
  const double position = std::log1p(std::sqrt(5.0) * threshold) / kLogPhiSquared - level;
  return std::clamp(position, 0.0, std::nextafter(1.0, 0.0));
}

int binOf(double position, int bins) { return std::min(static_cast<int>(position * bins), bins - 1); }

}  // namespace

int importanceIndex(double threshold, int bins) {
  return binOf(positionInLevel(threshold, localLevel(threshold)), bins);
}

int importanceIndexAtLevel(double threshold, int level, int bins) {
  return binOf(positionInLevel(threshold, level), bins);
}

int zeckendorfIndex(unsigned code) {
  int index = 0;
  for (int bit = 0; code != 0; ++bit, code >>= 1)
    if (code & 1u) index += static_cast<int>(fibonacci(bit + 2));
  return index;
}

int structuralClass(const Sample& sample, const LocalFrame& frame, int digits) {
  if (digits == kPaperStructuralDigits) return frame.structure;
  return zeckendorfIndex(topDigitsAtFrame(sample.birthDigits, frame.level - sample.birthLevel, digits));
}

int coarserStructuralClass(int index, int digits, int coarserDigits) {
  // A D-digit index is a Zeckendorf code; its greedy digits are its digits.
  int coarse = 0;
  for (int j = digits; j >= 1; --j) {
    const int weight = static_cast<int>(fibonacci(j + 1));
    if (weight > index) continue;
    index -= weight;
    if (j > digits - coarserDigits) coarse += static_cast<int>(fibonacci(j - (digits - coarserDigits) + 1));
  }
  return coarse;
}

Vec2 correctedPosition(const Sample& sample, double magnitude, double rootScale, const CorrectionTable& table) {
  const LocalFrame frame = localFrame(sample, magnitude, rootScale);
  const int iv = importanceIndexAtLevel(frame.threshold, frame.level, table.importanceBins);
  const Vec2 offset = table.at(iv, structuralClass(sample, frame, table.structuralDigits));
  return sample.position + frame.scale * (offset.x * direction(frame.dir) + offset.y * direction(frame.dir + 5));
}

}  // namespace stipple
