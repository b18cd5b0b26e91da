#pragma once
// Importance filters: small transforms chained from the command line
// (`--filter name=args`, docs/filters.md). Each filter lives in its own file and
// declares its parameters once, in a FilterInfo; filters/registry.cpp lists them.
//
// The chain model: an image enters as linear light (1 or 3 channels). Light
// filters (luminance weights, exposure, tone mapping) act there. At the first
// importance filter, or at the end of the chain, the light becomes darkness,
// 1 - clamp(light, 0, 1), one map per ink; importance filters (gamma, levels,
// blur, ...) act on each map. Geometry filters (crop, resize) work in either stage.
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/sampling_domain.hpp"
#include "params/param.hpp"

namespace stipple {

enum class FilterStage { Light, Importance, Either };
const char* stageName(FilterStage stage);  // "light", "importance", "either"

// A filter's parameters are the parameter model's (params/param.hpp).
using FilterParam = Param;

// The image a filter transforms. Light stage: CV_32FC1 or CV_32FC3 (RGB) linear
// light. Importance stage: CV_32FC1 importance, finite and >= 0 after each filter.
// May be a view (ROI) of a larger buffer: filters write in place or replace it.
struct FilterImage {
  cv::Mat pixels;
  SamplingDomain domain;
};

class FilterArgs;
using FilterFn = void (*)(FilterImage&, const FilterArgs&);

// How a streamed run (--band-rows, pipeline/streamed_job.cpp) may run a step on a band
// of rows instead of the whole picture. A filter that declares nothing is refused.
struct BandStreaming {
  enum class Kind { WholePicture, Pointwise, RowsAround };
  Kind kind = Kind::WholePicture;
  // RowsAround: how many rows above and below a pixel its new value is computed from.
  int (*rowsAround)(const FilterArgs&) = nullptr;
  // RowsAround: those rows in words, for the docs; WholePicture: why, for the error.
  const char* note = "it does not say how to run on a band of rows";
};
// Each pixel's new value from that pixel alone.
BandStreaming streamsPointwise();
// The rows `rows` gives (described by `which`) read around the band, cut away after.
BandStreaming streamsWithRowsAround(int (*rows)(const FilterArgs&), const char* which);
// Refused in a streamed run, for the reason `why`.
BandStreaming needsTheWholePicture(const char* why);

// What the chain planner (pipeline/importance_source.cpp) must know of a filter
// besides its stage, declared by the filter itself so the planner names none.
struct FilterRole {
  bool turnsDefaultsOff = false;  // no automatic step (the HDR tone mapping) runs
  bool mapsTone = false;          // chooses the tone of HDR light: no automatic tone mapping
  bool needsColour = false;       // acts on colour: the reader must not reduce it to grey first
  bool hdrDefault = false;        // the step, with its defaults, that HDR light gets when no step maps the tone
  // The weights the reader may reduce colour with instead of running the step.
  std::array<float, 3> (*readerWeights)(const FilterArgs&) = nullptr;
  // The rectangle the reader may read instead of running the step, when it comes first.
  cv::Rect (*readerRegion)(cv::Size, const FilterArgs&) = nullptr;
  BandStreaming streaming = {};  // how a streamed run runs the step
};

struct FilterInfo {
  std::string name;
  std::string summary;
  FilterStage stage = FilterStage::Importance;
  std::vector<FilterParam> params;
  FilterFn apply = nullptr;
  FilterRole role = {};
};

// Parameter values of one filter step, each checked against its declaration.
class FilterArgs : public ParamValues {
 public:
  FilterArgs() = default;
  explicit FilterArgs(const FilterInfo& info) : ParamValues(info.params, "filter " + info.name) {}
  const std::string& choice(std::string_view name) const { return text(name); }
};

// One parsed `--filter` argument, ready to run.
struct FilterStep {
  const FilterInfo* info = nullptr;
  FilterArgs args;
  std::string spec;  // as the user wrote it
  void run(FilterImage& image) const { info->apply(image, args); }
};

// Every filter, in the order of filters/registry.cpp.
const std::vector<FilterInfo>& filterCatalogue();

// `name`, `name=value` (the first parameter) or `name=key:value,key:value`.
// Throws UserError with a one-line message on an unknown filter or parameter,
// a malformed or out-of-range value, or a parameter given twice.
FilterStep parseFilterSpec(const std::string& spec);

// Clips every channel of `pixels` to [lo, hi], in place (also for ROI views).
void clampValues(cv::Mat& pixels, double lo, double hi);

// pixels = clamp(pixels * scale + offset, 0, 1), in place: the tone curve of
// brightness, contrast and levels.
void mapAffineClipped(cv::Mat& pixels, double scale, double offset);

// The rows OpenCV's Gaussian kernel for `sigma` reaches on each side of a pixel: the
// kernel is 2 r + 1 taps, r = round(8 sigma + 1, up to odd) / 2, about 4 sigma (the
// size OpenCV itself picks for float images given none).
int gaussianReach(double sigma);
// A Gaussian blur of that size with mirrored borders (BORDER_REFLECT: no dark or light
// rim at the image's edge), the one blur of blur, unsharp and dog. `in` may be `out`.
void blurMirrored(const cv::Mat& in, cv::Mat& out, double sigma);

// The catalogue as the Markdown reference section of docs/filters.md, and as
// the plain text of `stipple list filters`.
std::string filterCatalogueMarkdown();
std::string filterCatalogueText();

}  // namespace stipple
