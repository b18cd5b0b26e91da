#include "core/correction_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/tiling.hpp"
#include "util/error.hpp"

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

int structuralClass(const Sample& sample, const LocalFrame& frame, int digits) {
  if (digits == kPaperStructuralDigits) return frame.structure;  // kept by the sampler as it descends
  // Greedy Zeckendorf digits from position 2k down (value < F_{2k+2}, so the
  // greedy start is valid); the digit at position i weighs F_{i+1}.
  uint64_t rest = sample.value;
  int index = 0;
  const int top = 2 * frame.level;
  for (int position = top; position > top - digits && position >= 1; --position) {
    const uint64_t weight = fibonacci(position + 1);
    if (weight <= rest) {
      rest -= weight;
      index += static_cast<int>(fibonacci(position - (top - digits) + 1));
    }
  }
  return index;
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

Corrector::Corrector(const CorrectionTable& table, double magnitude, double rootScale)
    : table_(table), magnitude_(magnitude), rootScale_(rootScale) {
  const int bins = table.importanceBins;
  binStarts_.reserve(static_cast<size_t>(kDeepestLevel + 1) * static_cast<size_t>(std::max(bins - 1, 0)));
  // The inverse of positionInLevel: T = (φ^{2(k + b/n)} − 1) / √5.
  for (int level = 0; level <= kDeepestLevel; ++level)
    for (int b = 1; b < bins; ++b)
      binStarts_.push_back(std::expm1(kLogPhiSquared * (level + static_cast<double>(b) / bins)) / std::sqrt(5.0));
}

int Corrector::binAt(double threshold, int level) const {
  const auto first = binStarts_.begin() + static_cast<std::ptrdiff_t>(level) * (table_.importanceBins - 1);
  return static_cast<int>(std::upper_bound(first, first + (table_.importanceBins - 1), threshold) - first);
}

Vec2 Corrector::operator()(const Sample& sample) const {
  const LocalFrame frame = localFrame(sample, magnitude_, rootScale_);
  const Vec2 offset = table_.at(binAt(frame.threshold, frame.level), structuralClass(sample, frame, table_.structuralDigits));
  return sample.position + frame.scale * (offset.x * direction(frame.dir) + offset.y * direction(frame.dir + 5));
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
// 3. the first N candidates are corrected; those that leave the image are
//    dropped, and the next candidates in ratio order are corrected with the
//    same m (their local level clamped to their birth level by localFrame) and
//    kept if inside, until N are kept.

namespace {

struct RatioKey {
  double ratio;
  uint64_t value;
  uint32_t index;
  bool operator<(const RatioKey& o) const { return ratio < o.ratio || (ratio == o.ratio && value < o.value); }
};

RatioKey ratioKey(const Sample& s, size_t index) {
  return {static_cast<double>(s.value) / s.importance, s.value, static_cast<uint32_t>(index)};
}

std::vector<RatioKey> ratioKeys(const std::vector<Sample>& samples) {
  std::vector<RatioKey> keys(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) keys[i] = ratioKey(samples[i], i);
  return keys;
}

struct Selection {
  std::vector<uint8_t> kept;  // per candidate
  size_t keptCount = 0;
  size_t dropped = 0;
};

// Corrects one candidate in place; keeps it if it stays inside.
void correctOne(std::vector<Sample>& candidates, size_t index, const Corrector& correct, Rect image, Selection& sel) {
  Sample& s = candidates[index];
  s.position = correct(s);
  if (image.contains(s.position)) {
    sel.kept[index] = 1;
    ++sel.keptCount;
  } else {
    ++sel.dropped;
  }
}

// Steps 2 and 3 of the rule; false when the candidates ran out before N were kept.
bool selectCorrected(std::vector<Sample>& candidates, size_t count, double rootScale, const CorrectionTable& table,
                     Rect image, Selection& sel, double& magnitude) {
  std::vector<RatioKey> keys = ratioKeys(candidates);
  const auto nth = keys.begin() + static_cast<std::ptrdiff_t>(count);
  std::nth_element(keys.begin(), nth, keys.end());
  const RatioKey firstRejected = keys[count];
  magnitude = firstRejected.ratio;
  const Corrector correct(table, magnitude, rootScale);
  sel.kept.assign(candidates.size(), 0);
  // The first N in candidate order, not key order: the candidates are then
  // read in sequence (key order jumps around memory and cost more than the correction).
  for (size_t i = 0; i < candidates.size(); ++i)
    if (ratioKey(candidates[i], i) < firstRejected) correctOne(candidates, i, correct, image, sel);
  size_t next = count;
  while (sel.keptCount < count && next < keys.size()) {
    // Order only as many of the rest as are likely needed (drops are rare).
    const size_t want = std::min(keys.size(), next + 2 * (count - sel.keptCount) + 16);
    std::partial_sort(keys.begin() + static_cast<std::ptrdiff_t>(next), keys.begin() + static_cast<std::ptrdiff_t>(want),
                      keys.end());
    for (; next < want && sel.keptCount < count; ++next)
      correctOne(candidates, keys[next].index, correct, image, sel);
  }
  return sel.keptCount == count;
}

}  // namespace

CorrectedSet correctEvery(SampleSet set, const CorrectionTable& table, int width, int height) {
  const Rect image{0, 0, static_cast<double>(width), static_cast<double>(height)};
  const Corrector correct(table, set.magnitude, set.rootScale);
  CorrectedSet result;
  result.magnitude = set.magnitude;
  size_t kept = 0;
  for (Sample& s : set.samples) {
    s.position = correct(s);
    if (image.contains(s.position)) set.samples[kept++] = s;
  }
  result.dropped = set.samples.size() - kept;
  set.samples.resize(kept);
  result.samples = std::move(set.samples);
  return result;
}

CorrectedSet sampleCountCorrected(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                                  const CorrectionTable* table, unsigned threads) {
  CorrectedSet result;
  if (table == nullptr) {
    SampleSet plain = sampleCount(importance, count, domain, threads);
    result.samples = std::move(plain.samples);
    result.magnitude = plain.magnitude;
    return result;
  }
  const double integral = importance.sum();
  if (count == 0 || !(integral > 0)) return result;
  const Rect image{0, 0, static_cast<double>(importance.base().width), static_cast<double>(importance.base().height)};
  // The margin of sampleCount, plus room for the points that corrections push out.
  const double margin = 1.06 + 5 / std::sqrt(static_cast<double>(count));
  double magnitude = magnitudeForCount(integral, static_cast<double>(count), domain) * margin;
  for (int pass = 0;; ++pass) {
    SampleSet set = sampleByMagnitude(importance, magnitude, domain, threads);
    const bool exhausted = set.stats.depthLimitReached || pass >= 63;
    Selection sel;
    double exactMagnitude = set.magnitude;
    if (set.samples.size() > count &&
        (selectCorrected(set.samples, count, set.rootScale, *table, image, sel, exactMagnitude) || exhausted)) {
      result.magnitude = exactMagnitude;
    } else if (exhausted) {
      // Fewer candidates than asked for: keep all that stay inside.
      sel = {};
      sel.kept.assign(set.samples.size(), 0);
      const Corrector correct(*table, set.magnitude, set.rootScale);
      for (size_t i = 0; i < set.samples.size(); ++i) correctOne(set.samples, i, correct, image, sel);
      result.magnitude = set.magnitude;
    } else {
      const double have = static_cast<double>(std::max<size_t>(set.samples.size(), 1));
      magnitude *= std::clamp(1.2 * static_cast<double>(count + 1) / have, 1.5, 1e6);
      continue;
    }
    result.dropped = sel.dropped;
    size_t kept = 0;  // compact in place, keeping the sampler's (spatially coherent) order
    for (size_t i = 0; i < set.samples.size(); ++i)
      if (sel.kept[i]) set.samples[kept++] = set.samples[i];
    set.samples.resize(kept);
    result.samples = std::move(set.samples);
    return result;
  }
}

}  // namespace stipple
