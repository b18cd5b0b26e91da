#include "filters/filter.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "util/error.hpp"

namespace stipple {

void clampValues(cv::Mat& pixels, double lo, double hi) {
  cv::Mat samples = pixels.reshape(1);  // a scalar bound acts on the first channel only otherwise
  cv::max(samples, lo, samples);
  cv::min(samples, hi, samples);
}

void mapAffineClipped(cv::Mat& pixels, double scale, double offset) {
  pixels.convertTo(pixels, CV_32F, scale, offset);
  clampValues(pixels, 0, 1);
}

BandStreaming streamsPointwise() { return {BandStreaming::Kind::Pointwise, nullptr, ""}; }

BandStreaming streamsWithRowsAround(int (*rows)(const FilterArgs&), const char* which) {
  return {BandStreaming::Kind::RowsAround, rows, which};
}

BandStreaming needsTheWholePicture(const char* why) { return {BandStreaming::Kind::WholePicture, nullptr, why}; }

// Rounding half either way gives the same odd size once the low bit is set.
int gaussianReach(double sigma) { return (static_cast<int>(std::lround(8 * sigma + 1)) | 1) / 2; }

void blurMirrored(const cv::Mat& in, cv::Mat& out, double sigma) {
  const int taps = 2 * gaussianReach(sigma) + 1;
  cv::GaussianBlur(in, out, cv::Size(taps, taps), sigma, sigma, cv::BORDER_REFLECT);
}

namespace {

// The docs' line on how a streamed run runs the filter.
std::string streamingLine(const BandStreaming& s) {
  if (s.kind == BandStreaming::Kind::Pointwise) return "Streamed (`--band-rows`): pixel by pixel.";
  if (s.kind == BandStreaming::Kind::RowsAround)
    return std::string("Streamed (`--band-rows`): band by band, with ") + s.note + " read around each band.";
  return std::string("Not streamed (`--band-rows`): ") + s.note + ".";
}

const FilterInfo& findFilter(const std::string& name) {
  for (const FilterInfo& info : filterCatalogue())
    if (info.name == name) return info;
  std::string known;
  for (const FilterInfo& info : filterCatalogue()) known += (known.empty() ? "" : ", ") + info.name;
  throw UserError("unknown filter '" + name + "' (known: " + known + ")");
}

// A filter's parameter once: giving it twice is a mistake, not an override.
void assign(FilterArgs& args, const FilterInfo& info, const std::string& key, const std::string& text) {
  if (args.given(args.find(key).name)) throw UserError("filter " + info.name + ": " + key + " given twice");
  args.set(key, text);
}

std::vector<std::string> splitOn(const std::string& s, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t at; (at = s.find(sep, start)) != std::string::npos; start = at + 1) parts.push_back(s.substr(start, at - start));
  parts.push_back(s.substr(start));
  return parts;
}

}  // namespace

FilterStep parseFilterSpec(const std::string& spec) {
  const size_t eq = spec.find('=');
  const std::string name = spec.substr(0, eq);
  FilterStep step;
  step.info = &findFilter(name);
  step.args = FilterArgs(*step.info);
  step.spec = spec;
  if (eq == std::string::npos) return step;
  const std::string rest = spec.substr(eq + 1);
  if (rest.find(':') == std::string::npos) {
    if (step.info->params.empty()) throw UserError("filter " + name + " takes no parameters: '" + spec + "'");
    assign(step.args, *step.info, step.info->params.front().name, rest);
  } else {
    for (const std::string& pair : splitOn(rest, ',')) {
      const size_t colon = pair.find(':');
      if (colon == std::string::npos)
        throw UserError("filter " + name + ": '" + pair + "' is not key:value (in '" + spec + "')");
      assign(step.args, *step.info, pair.substr(0, colon), pair.substr(colon + 1));
    }
  }
  // A parameter tied to one choice of the first (tonemap's bias, which only Drago
  // uses) would be silently ignored with another: refused.
  if (!step.info->params.empty()) step.args.checkOnlyFor(step.info->params.front().name);
  return step;
}

const char* stageName(FilterStage s) {
  return s == FilterStage::Light ? "light" : s == FilterStage::Importance ? "importance" : "either";
}

std::string filterCatalogueMarkdown() {
  std::ostringstream md;
  for (const FilterInfo& f : filterCatalogue()) {
    md << "### " << f.name << "\n\n" << f.summary << " Stage: " << stageName(f.stage) << ".\n\n"
       << streamingLine(f.role.streaming) << "\n\n";
    if (f.params.empty()) {
      md << "No parameters.\n\n";
      continue;
    }
    md << paramMarkdownTable(f.params) << "\n";
  }
  return md.str();
}

std::string filterCatalogueText() {
  std::ostringstream text;
  for (const FilterInfo& f : filterCatalogue()) {
    text << "  " << f.name << " - " << f.summary << '\n';
    for (const FilterParam& p : f.params) text << paramTextLine(p);
  }
  return text.str();
}

}  // namespace stipple
