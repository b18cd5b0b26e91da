#pragma once
// Corrected positions in bulk (docs/penrose-sampling.md, section 6).
#include <bit>
#include <cstdint>
#include <vector>

#include "core/correction_formulas.hpp"
#include "core/importance_view.hpp"

namespace stipple {

// correctedPosition for many points of one magnitude, at a fraction of the
// cost: the thresholds where each level's importance bins start are found
// once, and the level and bin of a point's T = m·I are remembered for recent
// importance values (maps have runs of equal values: 8-bit sources, flat
// regions), so most points cost a table lookup. One per thread: it caches.
//
// With `map` (the importance the points were sampled from), a point's move is
// scaled down where the importance changes within two tile scales of it
// (neighbourhoodWeight); without, every point moves as on constant importance.
class Corrector {
 public:
  Corrector(const CorrectionTable& table, double magnitude, double rootScale, const ImportanceView* map = nullptr);

  // The share of the table's move the last call gave its point: the
  // neighbourhood weight with a map, 1 without.
  double lastWeight() const { return lastWeight_; }

  Vec2 operator()(const Sample& sample) {
    const Frame& frame = frameOf(sample.importance);
    if (frame.level < sample.birthLevel) [[unlikely]]  // only replacement points lie above T
      return moveInFrame(sample, clampedFrame(sample));
    return moveInFrame(sample, frame);
  }

 private:
  // What the frame of a point of T = m·I takes from T alone: k(T), T's row of
  // the table at that level, and s_k.
  struct Frame {
    float importance;
    int level;
    const Vec2* row;
    double scale;
  };
  static constexpr int kRecentBits = 10;

  const Frame& frameOf(float importance) {
    Frame& slot = recent_[(std::bit_cast<uint32_t>(importance) * 2654435761u) >> (32 - kRecentBits)];
    if (slot.importance != importance) slot = computeFrame(importance);
    return slot;
  }
  Vec2 moveInFrame(const Sample& s, const Frame& frame) {
    const int steps = frame.level - s.birthLevel;
    const auto dir = static_cast<size_t>(frameDirection(s.birthDir, steps));
    const Vec2 offset = frame.row[classOfCode_[topDigitsAtFrame(s.birthDigits, steps, digits_)]];
    // dir is in 0..19 and the direction table runs twice round: no modulo.
    lastWeight_ = map_ ? neighbourhoodWeight(s, frame.scale, dir) : 1.0;
    const double scale = frame.scale * lastWeight_;
    return s.position + scale * (offset.x * kDirections[dir] + offset.y * kDirections[dir + 5]);
  }
  double neighbourhoodWeight(const Sample& s, double scale, size_t dir) const;
  Frame computeFrame(float importance) const;
  Frame clampedFrame(const Sample& sample) const;
  Frame frameAtLevel(float importance, int level) const;
  int binAt(double threshold, int level) const;

  const CorrectionTable& table_;
  const ImportanceView* map_;
  int digits_;
  double magnitude_;
  int startsPerLevel_ = 1;             // a power of two >= n_iv
  std::vector<double> binStarts_;      // per level: T where bins 1 .. n_iv − 1 begin, then +inf
  std::vector<uint16_t> classOfCode_;  // structural index of every D-digit code
  std::vector<double> scales_;         // s_k for every level
  std::vector<Frame> recent_;          // direct-mapped by the importance's bits
  double lastWeight_ = 1;
};

}  // namespace stipple
