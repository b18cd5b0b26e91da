#include "core/correction_table.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/tiling.hpp"
#include "core/user_error.hpp"

namespace stipple {

namespace {

const double kLogPhiSquared = 2 * std::log(kPhi);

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

// ---------------------------------------------------------------------------
// Plain-text format:
//   stipple-correction-table 1
//   size <n_iv> <n_s>             (n_s = 21 for the paper's 6 structural digits;
//                                  55, 144, 377, ... for 8, 10, 12 digits)
//   provenance <free text>        (any number of lines)
//   <i_v> <i_s> <L_u> <L_v>       (n_iv x 21 rows, each pair once)
//   end
// Blank lines and lines starting with '#' are comments.

namespace {

constexpr std::string_view kMagic = "stipple-correction-table";
constexpr int kFormatVersion = 1;
constexpr int kMaxImportanceBins = 4096;
// Section 6: offsets are up to about 1.2 tile scales; far beyond that the file is wrong.
constexpr double kLargestOffset = 8;

std::string formatNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

}  // namespace

std::string formatCorrectionTable(const CorrectionTable& table) {
  std::string out;
  out += std::string(kMagic) + " " + std::to_string(kFormatVersion) + "\n";
  out += "size " + std::to_string(table.importanceBins) + " " + std::to_string(table.structuralClasses()) + "\n";
  std::istringstream provenance(table.provenance);
  for (std::string line; std::getline(provenance, line);) out += "provenance " + line + "\n";
  out += "# i_v i_s L_u L_v: offset in the point's frame (u(d_k), u(d_k+5)), in units of s_k\n";
  for (int iv = 0; iv < table.importanceBins; ++iv)
    for (int is = 0; is < table.structuralClasses(); ++is) {
      const Vec2 o = table.at(iv, is);
      out += std::to_string(iv) + " " + std::to_string(is) + " " + formatNumber(o.x) + " " + formatNumber(o.y) + "\n";
    }
  out += "end\n";
  return out;
}

namespace {

class TableParser {
 public:
  explicit TableParser(std::string_view text) : text_(text) {}

  CorrectionTable parse() {
    expectHeader();
    expectSize();
    readProvenanceAndRows();
    for (size_t i = 0; i < seen_.size(); ++i)
      if (!seen_[i]) {
        const size_t classes = static_cast<size_t>(table_.structuralClasses());
        fail("missing row " + std::to_string(i / classes) + " " + std::to_string(i % classes));
      }
    return std::move(table_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw UserError("correction table, line " + std::to_string(lineNumber_) + ": " + what);
  }

  // The next line that is not blank or a comment; false at the end of the text.
  bool nextLine(std::string& line) {
    while (position_ < text_.size()) {
      const size_t end = std::min(text_.find('\n', position_), text_.size());
      line.assign(text_.substr(position_, end - position_));
      position_ = end + 1;
      ++lineNumber_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const size_t first = line.find_first_not_of(" \t");
      if (first != std::string::npos && line[first] != '#') return true;
    }
    return false;
  }

  std::string requireLine(const char* expected) {
    std::string line;
    if (!nextLine(line)) fail(std::string("unexpected end of file, expected ") + expected);
    return line;
  }

  void expectHeader() {
    std::istringstream in(requireLine("the header"));
    std::string magic;
    int version = 0;
    if (!(in >> magic >> version) || magic != kMagic) fail("not a stipple correction table");
    if (version != kFormatVersion) fail("unsupported version " + std::to_string(version));
    requireEnd(in);
  }

  void expectSize() {
    std::istringstream in(requireLine("'size'"));
    std::string word;
    int bins = 0, structural = 0;
    if (!(in >> word >> bins >> structural) || word != "size") fail("expected 'size <n_iv> <n_s>'");
    if (bins < 1 || bins > kMaxImportanceBins) fail("importance bins out of range: " + std::to_string(bins));
    table_.structuralDigits = digitsForClassCount(structural);
    requireEnd(in);
    table_.importanceBins = bins;
    table_.offsets.assign(static_cast<size_t>(bins) * static_cast<size_t>(table_.structuralClasses()), Vec2{});
    seen_.assign(table_.offsets.size(), false);
  }

  int digitsForClassCount(int classes) const {
    for (int digits = kMinStructuralDigits; digits <= kMaxStructuralDigits; digits += 2)
      if (structuralClassCount(digits) == classes) return digits;
    fail("the structural index has F_{D+2} values for an even D (21, 55, 144, 377, ...), not " +
         std::to_string(classes));
  }

  void readProvenanceAndRows() {
    std::string line;
    while (nextLine(line)) {
      if (line == "end") {
        if (nextLine(line)) fail("text after 'end'");
        return;
      }
      if (line.rfind("provenance", 0) == 0) {
        if (rows_ > 0) fail("provenance after the rows");
        const size_t start = std::min(line.size(), sizeof("provenance"));
        if (!table_.provenance.empty()) table_.provenance += '\n';
        table_.provenance += line.substr(start);
        continue;
      }
      readRow(line);
    }
    fail("missing 'end' (truncated file?)");
  }

  void readRow(const std::string& line) {
    std::istringstream in(line);
    int iv = -1, is = -1;
    double lu = 0, lv = 0;
    if (!(in >> iv >> is >> lu >> lv)) fail("expected '<i_v> <i_s> <L_u> <L_v>'");
    requireEnd(in);
    if (iv < 0 || iv >= table_.importanceBins || is < 0 || is >= table_.structuralClasses())
      fail("index out of range: " + std::to_string(iv) + " " + std::to_string(is));
    if (!std::isfinite(lu) || !std::isfinite(lv) || std::abs(lu) > kLargestOffset || std::abs(lv) > kLargestOffset)
      fail("offset not finite or implausibly large");
    const size_t index = table_.indexOf(iv, is);
    if (seen_[index]) fail("duplicate row " + std::to_string(iv) + " " + std::to_string(is));
    seen_[index] = true;
    table_.offsets[index] = {lu, lv};
    ++rows_;
  }

  void requireEnd(std::istringstream& in) const {
    std::string extra;
    if (in >> extra) fail("unexpected '" + extra + "'");
  }

  std::string_view text_;
  size_t position_ = 0;
  int lineNumber_ = 0;
  size_t rows_ = 0;
  CorrectionTable table_;
  std::vector<bool> seen_;
};

}  // namespace

CorrectionTable parseCorrectionTable(std::string_view text) { return TableParser(text).parse(); }

// ---------------------------------------------------------------------------
// Exactly N corrected points. The rule (documented in docs/relaxation.md):
// 1. candidates: all points of a generous magnitude, ordered by value / I (the
//    order in which sampleCount admits them; ties broken by value, so strict);
// 2. m := the ratio of the (N+1)-th candidate, the magnitude of the exact-N set
//    of sampleCount; every point is corrected with this m;
// 3. the first N candidates are corrected; one the table would move out of
//    the image keeps its sampled position (inside), so the border keeps its dots.

namespace {

struct RatioKey {
  double ratio;
  uint64_t value;
  uint32_t index;
  bool operator<(const RatioKey& o) const { return ratio < o.ratio || (ratio == o.ratio && value < o.value); }
};

double ratioOf(const Sample& s) { return static_cast<double>(s.value) / s.importance; }
RatioKey ratioKey(const Sample& s, size_t index) { return {ratioOf(s), s.value, static_cast<uint32_t>(index)}; }

// Keys of the candidates that compete for the last of the N places: those at
// or above a cut below which every candidate is surely admitted.
struct Contenders {
  std::vector<RatioKey> keys;
  double cut = 0;
  size_t surelyAdmitted = 0;
};

Contenders findContenders(const std::vector<Sample>& candidates, size_t count, double candidateMagnitude) {
  auto above = [&](double cut) {
    Contenders c;
    c.cut = cut;
    c.keys.reserve(candidates.size() - std::min(candidates.size(), count) + count / 16 + 16);
    for (size_t i = 0; i < candidates.size(); ++i) {
      const RatioKey key = ratioKey(candidates[i], i);
      if (key.ratio < cut)
        ++c.surelyAdmitted;
      else
        c.keys.push_back(key);
    }
    return c;
  };
  Contenders c = above(surelyAdmittedRatio(candidates.size(), count, candidateMagnitude));
  // The cut was too high: every candidate contends (no ratio is below 0).
  return c.surelyAdmitted > count ? above(0) : c;
}

// The corrected position, or the sampled one (inside the image) when the
// correction would move the point out: a border point replaced by a spare
// from anywhere left the border short of dots (the last rows drew 0.53 of the
// image's darkness where the first drew 0.70). Counts the points kept in place.
Vec2 correctedInside(Corrector& correct, const Sample& s, Rect image, size_t& keptInPlace) {
  const Vec2 moved = correct(s);
  if (image.contains(moved)) return moved;
  ++keptInPlace;
  return s.position;
}

// Steps 2 and 3 of the rule in two passes over the candidates (they do not fit
// in cache: a pass costs more than the arithmetic): the first N are corrected
// and compacted in place, in candidate order.
void keepCorrected(std::vector<Sample>& candidates, size_t count, double candidateMagnitude, double rootScale,
                   const CorrectionTable& table, const ImportanceView& map, CorrectedSet& result) {
  const Rect image{0, 0, static_cast<double>(map.width), static_cast<double>(map.height)};
  Contenders c = findContenders(candidates, count, candidateMagnitude);
  const auto nth = c.keys.begin() + static_cast<std::ptrdiff_t>(count - c.surelyAdmitted);
  std::nth_element(c.keys.begin(), nth, c.keys.end());
  const RatioKey firstRejected = *nth;
  result.magnitude = firstRejected.ratio;
  Corrector correct(table, result.magnitude, rootScale, &map);
  size_t kept = 0;
  for (const Sample& candidate : candidates) {
    Sample s = candidate;
    const double r = ratioOf(s);  // the same division as findContenders': the same double
    if (r < c.cut || RatioKey{r, s.value, 0} < firstRejected) {
      s.position = correctedInside(correct, s, image, result.dropped);
      candidates[kept++] = s;
    }
  }
  candidates.resize(kept);
}

}  // namespace

CorrectedSet correctEvery(SampleSet set, const CorrectionTable& table, int width, int height,
                          const ImportanceView* map) {
  const Rect image{0, 0, static_cast<double>(width), static_cast<double>(height)};
  Corrector correct(table, set.magnitude, set.rootScale, map);
  CorrectedSet result;
  result.magnitude = set.magnitude;
  for (Sample& s : set.samples) s.position = correctedInside(correct, s, image, result.dropped);
  result.samples = std::move(set.samples);
  return result;
}

CorrectedSet sampleCountCorrected(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                                  const CorrectionTable* table, unsigned threads) {
  if (table == nullptr) {
    SampleSet plain = sampleCount(importance, count, domain, threads);
    CorrectedSet result;
    result.samples = std::move(plain.samples);
    result.magnitude = plain.magnitude;
    return result;
  }
  const double integral = importance.sum();
  if (count == 0 || !(integral > 0)) return {};
  const int width = importance.base().width, height = importance.base().height;
  // The margin of sampleCount: every candidate is kept or rejected by rank alone.
  const double margin = 1.03 + 4 / std::sqrt(static_cast<double>(count));
  double magnitude = magnitudeForCount(integral, static_cast<double>(count), domain) * margin;
  for (int pass = 0;; ++pass) {
    SampleSet set = sampleByMagnitude(importance, magnitude, domain, threads);
    const bool exhausted = set.stats.depthLimitReached || pass >= 63;
    if (set.samples.size() > count) {
      CorrectedSet result;
      keepCorrected(set.samples, count, set.magnitude, set.rootScale, *table, importance.base(), result);
      result.samples = std::move(set.samples);
      return result;
    }
    if (exhausted) {
      return correctEvery(std::move(set), *table, width, height, &importance.base());  // fewer candidates than asked for
    }
    const double have = static_cast<double>(std::max<size_t>(set.samples.size(), 1));
    magnitude *= std::clamp(1.2 * static_cast<double>(count + 1) / have, 1.5, 1e6);
  }
}

}  // namespace stipple
