#include "core/correction_table_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/user_error.hpp"

namespace stipple {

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

}  // namespace stipple
