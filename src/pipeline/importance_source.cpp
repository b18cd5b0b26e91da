#include "pipeline/importance_source.hpp"

#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "filters/filter.hpp"
#include "filters/luminance.hpp"
#include "io/image_input.hpp"
#include "io/image_output.hpp"
#include "model_cv/importance_mat.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/text.hpp"

namespace stipple {

namespace {

// The --filter chain split at the point where light becomes darkness.
struct ChainPlan {
  std::vector<FilterStep> light, importance;
  bool defaultsOff = false;       // a step that turns the defaults off ("none") was named
  bool namesToneMapping = false;  // a step that maps the tone (tonemap, exposure): no automatic HDR default
  bool needsColour = false;       // a step acts on colour before any step that gives the reader weights
  std::optional<std::array<float, 3>> weights;  // of the first step that gives them (luminance)
};

void addStep(ChainPlan& plan, FilterStep step) {
  const FilterStage stage = step.info->stage;
  if (stage == FilterStage::Light && !plan.importance.empty())
    throw UserError("filter " + step.spec + " acts on light and must come before " + plan.importance.front().spec +
                    " (which acts on the importance)");
  const FilterRole& role = step.info->role;
  if (role.mapsTone) plan.namesToneMapping = true;
  if (role.needsColour && !plan.weights) plan.needsColour = true;
  if (role.readerWeights && !plan.weights) plan.weights = role.readerWeights(step.args);
  const bool lightSide = stage == FilterStage::Light || (stage == FilterStage::Either && plan.importance.empty());
  (lightSide ? plan.light : plan.importance).push_back(std::move(step));
}

ChainPlan planChain(const std::vector<std::string>& specs) {
  ChainPlan plan;
  for (const std::string& spec : specs) {
    FilterStep step = parseFilterSpec(spec);
    if (step.info->role.turnsDefaultsOff)
      plan.defaultsOff = true;
    else
      addStep(plan, std::move(step));
  }
  return plan;
}

// The first light step's rectangle can be read directly (a crop's).
bool startsWithRegion(const ChainPlan& plan) {
  return !plan.light.empty() && plan.light.front().info->role.readerRegion != nullptr;
}

// Luminance mode reduces colour while reading unless tone mapping needs the colour.
// A leading crop is read directly, unless the file may be HDR and get the automatic
// tone mapping, which comes first and sees the whole picture.
ReadOptions readOptionsFor(const ChainPlan& plan, const ImportanceOptions& asked, const std::string& path) {
  ReadOptions options;
  options.transfer = asked.transfer;
  const ColorMode mode = asked.colorMode;
  if (mode == ColorMode::Luminance && !plan.needsColour) options.luminanceWeights = plan.weights.value_or(kRec709Weights);
  if (startsWithRegion(plan)) {
    const bool mayGetDefault = !plan.defaultsOff && !plan.namesToneMapping;
    options.region = [&plan, mayGetDefault, path](cv::Size size, bool floatingPoint) {
      if (floatingPoint && mayGetDefault) return cv::Rect({0, 0}, size);
      try {
        const FilterStep& first = plan.light.front();
        return first.info->role.readerRegion(size, first.args);
      } catch (const UserError& e) {
        throw UserError(path + ": " + e.what());  // as runSteps says it
      }
    };
  }
  return options;
}

// The names of the filters that declare `role`, for messages: "tonemap or exposure".
std::string filtersDeclaring(bool FilterRole::*role) {
  std::string names;
  for (const FilterInfo& f : filterCatalogue())
    if (f.role.*role) names += (names.empty() ? "" : " or ") + f.name;
  return names;
}

// The step HDR light gets: the filter declaring itself the default, its first
// parameter written out as the report names it ("tonemap=reinhard").
FilterStep hdrDefaultStep() {
  for (const FilterInfo& f : filterCatalogue())
    if (f.role.hdrDefault) return parseFilterSpec(f.params.empty() ? f.name : f.name + "=" + f.params.front().defaultValue);
  throw std::logic_error("no filter declares itself the HDR default (FilterRole::hdrDefault)");
}

// HDR rule (docs/filters.md): a float file with linear values above 1 and no tone
// mapping named gets the HDR default step, unless a step turned the defaults off.
void addAutomaticToneMapping(ChainPlan& plan, const LinearImage& image, const std::string& path,
                             ImportanceReport& report) {
  if (!report.highDynamicRange || plan.namesToneMapping || plan.defaultsOff) return;
  FilterStep step = hdrDefaultStep();
  report.warnings.push_back(path + ": high dynamic range (values up to " + shortNumber(static_cast<float>(image.peak)) +
                            "), tone mapped with " + step.spec + "; name a " + filtersDeclaring(&FilterRole::mapsTone) +
                            " filter, or '" + filtersDeclaring(&FilterRole::turnsDefaultsOff) + "', to choose");
  step.spec += " (automatic: HDR input)";
  plan.light.insert(plan.light.begin(), std::move(step));
}

// A filter that finds the image unfit (a crop outside it) names the file too: in a
// batch run the message must say which image.
void runSteps(const std::vector<FilterStep>& steps, FilterImage& image, const std::string& path,
              std::vector<std::string>* log) {
  for (const FilterStep& step : steps) {
    try {
      step.run(image);
    } catch (const UserError& e) {
      throw UserError(path + ": " + e.what());
    }
    if (log) log->push_back(step.spec);
  }
}

// One darkness image per ink, each in the light's place in the tiling.
std::vector<FilterImage> inkImages(std::vector<cv::Mat> darkness, const SamplingDomain& domain) {
  std::vector<FilterImage> inks;
  for (cv::Mat& values : darkness) inks.push_back({std::move(values), domain});
  return inks;
}

std::vector<cv::Mat> colourChannels(const cv::Mat& light) {
  if (light.channels() == 1) return {light, light.clone(), light.clone()};
  std::vector<cv::Mat> rgb;
  cv::split(light, rgb);
  return rgb;
}

// Separation for dots laid down independently of each other (each ink on its
// own tiling): the light kept in a channel is the product over the inks of
// 1 - a·(1 - r_ink), so with ideal inks R = (1 - c)(1 - k), G = (1 - m)(1 - k),
// B = (1 - y)(1 - k). Full grey-component replacement: black takes all it can,
// 1 - k = max(R, G, B), and the colour inks the rest, c = 1 - R / max(R, G, B)
// (so at least one of them is 0); the product is then exactly the colour.
std::vector<FilterImage> cmykInks(const cv::Mat& light, const SamplingDomain& domain, Tone tone) {
  std::vector<cv::Mat> ink = colourChannels(light);
  for (cv::Mat& channel : ink) channel = 1.0 - darknessOf(channel, tone);  // light as the tone sees it
  const cv::Mat brightest = cv::max(cv::max(ink[0], ink[1]), ink[2]);
  const cv::Mat black = 1.0 - brightest;
  const cv::Mat lit = brightest > 0;
  for (cv::Mat& channel : ink) {
    cv::Mat colour = 1.0 - channel / cv::max(brightest, 1e-12f);
    colour.setTo(0, ~lit);
    channel = colour;
  }
  ink.push_back(black);
  return inkImages(std::move(ink), domain);
}

// Each ink sampled from its own part of the tiling, so that its dots do not
// sit on the other inks' (the same tiling put every ink's dots on the same
// places, hiding colour inks under black): ink i's map is moved by i times an
// offset no lattice translation matches, a few percent of the image's size.
void decorrelateInks(std::vector<FilterImage>& inks) {
  for (size_t i = 1; i < inks.size(); ++i) inks[i].domain.origin = inks[i].domain.origin + inkShift(i, inks[i].domain.referenceSize);
}

// The darkness of each of the mode's inks, in the order of inksOf(mode).
std::vector<FilterImage> darknessImages(const FilterImage& light, ColorMode mode, Tone tone) {
  if (mode == ColorMode::Cmyk) {
    std::vector<FilterImage> inks = cmykInks(light.pixels, light.domain, tone);
    decorrelateInks(inks);
    return inks;
  }
  if (mode == ColorMode::Rgb) {  // ideal inks: each takes one channel, so c = 1 - R holds with overlaps too
    std::vector<cv::Mat> ink = colourChannels(light.pixels);
    for (cv::Mat& channel : ink) channel = darknessOf(channel, tone);
    std::vector<FilterImage> inks = inkImages(std::move(ink), light.domain);
    decorrelateInks(inks);
    return inks;
  }
  cv::Mat luminance = light.pixels;
  if (luminance.channels() == 3)
    cv::transform(luminance, luminance, cv::Matx13f(kRec709Weights[0], kRec709Weights[1], kRec709Weights[2]));
  return inkImages({darknessOf(luminance, tone)}, light.domain);
}

// The sampler's precondition: finite and >= 0. Filters keep it; this is the last guard.
void guardImportance(cv::Mat& pixels) {
  cv::patchNaNs(pixels, 0);
  clampValues(pixels, 0, HUGE_VALF);
}

// A crop view is copied out so the full-size buffer behind it is released. The map
// then takes the pixels over, without a copy.
ImportanceMap finishedMap(FilterImage image, const Ink& ink) {
  guardImportance(image.pixels);
  if (!image.pixels.isContinuous()) image.pixels = image.pixels.clone();
  ImportanceMap map;
  map.values = floatImageOf(std::move(image.pixels));
  map.domain = image.domain;
  map.name = ink.name;
  std::copy(ink.rgb, ink.rgb + 3, map.inkRgb);
  return map;
}

}  // namespace

Vec2 inkShift(size_t ink, double referenceSize) {
  const double shift = static_cast<double>(ink) * referenceSize;
  return {0.0618034 * shift, 0.0381966 * shift};
}

cv::Mat darknessOf(cv::Mat light, Tone tone) {
  clampValues(light, 0, 1);
  if (tone == Tone::Perceptual) light.forEach<float>([](float& v, const int*) { v = static_cast<float>(linearToSrgb(v)); });
  cv::subtract(1.0, light, light);
  return light;
}

std::vector<Ink> inksOf(ColorMode mode) {
  const Ink cyan{"cyan", {0, 1, 1}}, magenta{"magenta", {1, 0, 1}}, yellow{"yellow", {1, 1, 0}};
  if (mode == ColorMode::Rgb) return {cyan, magenta, yellow};
  if (mode == ColorMode::Cmyk) return {cyan, magenta, yellow, {"black", {0, 0, 0}}};
  return {{"ink", {0, 0, 0}}};
}

std::vector<std::string> inkNames(ColorMode mode) {
  std::vector<std::string> names;
  for (const Ink& ink : inksOf(mode)) names.push_back(ink.name);
  return names;
}

struct BandChain::Steps {
  ChainPlan plan;
};

namespace {

// The rows a step reads around a pixel; UserError for a step that needs the whole picture.
int bandRowsOf(const FilterStep& step) {
  const BandStreaming& streaming = step.info->role.streaming;
  if (streaming.kind == BandStreaming::Kind::WholePicture)
    throw UserError("a streamed run (--band-rows) cannot run --filter " + step.spec + ": " + streaming.note);
  return streaming.kind == BandStreaming::Kind::RowsAround ? streaming.rowsAround(step.args) : 0;
}

}  // namespace

BandChain::BandChain(const std::vector<std::string>& filters) : steps_(new Steps{planChain(filters)}) {
  for (const auto* stage : {&steps_->plan.light, &steps_->plan.importance})
    for (const FilterStep& step : *stage) rowsAround_ += bandRowsOf(step);
}

BandChain::~BandChain() = default;
BandChain::BandChain(BandChain&&) noexcept = default;

std::array<float, 3> BandChain::readerWeights() const { return steps_->plan.weights.value_or(kRec709Weights); }

bool BandChain::takesHighDynamicRange() const { return steps_->plan.defaultsOff || steps_->plan.namesToneMapping; }

// loadImportance's steps for one ink in luminance mode, on the band's rows. Each step
// mirrors its borders at the band's edges as at the picture's: the rows cut away are
// the ones those mirrored rows reach.
cv::Mat BandChain::importance(cv::Mat light, Tone tone, int above, int below, const std::string& path) const {
  return std::move(inks(std::move(light), ColorMode::Luminance, tone, above, below, path).front());
}

// The same for each ink of `mode`, as loadImportance separates them (its domains' shifts
// are the caller's: inkShift).
std::vector<cv::Mat> BandChain::inks(cv::Mat light, ColorMode mode, Tone tone, int above, int below,
                                     const std::string& path) const {
  const SamplingDomain domain = SamplingDomain::forImage(light.cols, light.rows);  // no streamed step moves it
  FilterImage image{std::move(light), domain};
  runSteps(steps_->plan.light, image, path, nullptr);
  std::vector<FilterImage> darkness = darknessImages(image, mode, tone);
  image.pixels.release();
  std::vector<cv::Mat> inks;
  for (FilterImage& ink : darkness) {
    runSteps(steps_->plan.importance, ink, path, nullptr);
    guardImportance(ink.pixels);
    inks.push_back(ink.pixels.rowRange(above, ink.pixels.rows - below));
    ink.pixels.release();
  }
  return inks;
}

std::vector<ImportanceMap> loadImportance(const std::string& path, const ImportanceOptions& options,
                                          ImportanceReport* report) {
  ImportanceReport local;
  ImportanceReport& r = report ? *report : local;
  ChainPlan plan = planChain(options.filters);  // bad specs fail before the file is read
  LinearImage image = readLinearImage(path, readOptionsFor(plan, options, path));
  r.sourceWidth = image.displayedSize.width;
  r.sourceHeight = image.displayedSize.height;
  r.highDynamicRange = image.floatingPoint && image.peak > 1;
  r.warnings.insert(r.warnings.end(), image.warnings.begin(), image.warnings.end());
  r.steps.push_back("read " + std::to_string(image.bitsPerSample) + "-bit " +
                    (image.floatingPoint ? "float" : "integer") + ", decoded " + image.decoding);
  addAutomaticToneMapping(plan, image, path, r);

  FilterImage light{image.pixels, SamplingDomain::forImage(image.displayedSize.width, image.displayedSize.height)};
  image.pixels.release();
  if (image.region.size() != image.displayedSize) {  // the leading crop, done by the reader
    light.domain.origin = light.domain.origin + Vec2{static_cast<double>(image.region.x), static_cast<double>(image.region.y)};
    r.steps.push_back(plan.light.front().spec + " (while reading)");
    plan.light.erase(plan.light.begin());
  }
  runSteps(plan.light, light, path, &r.steps);
  std::vector<FilterImage> inks = darknessImages(light, options.colorMode, options.tone);
  if (options.tone == Tone::Perceptual) r.steps.push_back("darkness 1 - sRGB value (--tone perceptual)");
  light.pixels.release();
  const std::vector<Ink> named = inksOf(options.colorMode);
  std::vector<ImportanceMap> maps;
  for (size_t i = 0; i < inks.size(); ++i) {
    runSteps(plan.importance, inks[i], path, i == 0 ? &r.steps : nullptr);
    maps.push_back(finishedMap(std::move(inks[i]), named[i]));
  }
  return maps;
}

ImportanceFileType importanceFileType(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (lowercase(ext) == ".exr") return ImportanceFileType::Exr;
  if (lowercase(ext) == ".png") return ImportanceFileType::Png;
  throw UserError(path + ": --save-importance writes .exr or .png, not '" + ext + "'");
}

void saveImportance(const ImportanceMap& map, const std::string& path) {
  const bool exr = importanceFileType(path) == ImportanceFileType::Exr;
  ImageToWrite image;
  image.width = map.width(), image.height = map.height(), image.channels = 1;
  image.stored = exr ? SampleType::Float : SampleType::UInt16, image.given = SampleType::Float;
  image.channelNames = {"Y"};
  // PNG: 16-bit linear (a gAMA chunk of 1.0), value = importance * scale, scale 1
  // unless the map goes above 1 (unsharp overshoot), then 1 / its peak, stated in
  // the file's description.
  image.stringAttributes = {{"oiio:ColorSpace", "linear"}};
  const cv::Mat values = matOf(map);
  cv::Mat pixels = values.isContinuous() ? values : values.clone();
  if (!exr) {
    double peak = 0;
    cv::minMaxLoc(values, nullptr, &peak);
    // A new buffer: assigning the expression to `pixels` would write through into the
    // map it shares data with, which is then sampled.
    if (peak > 1) pixels = cv::Mat(values / peak);
    image.stringAttributes.emplace_back("ImageDescription",
                                        OIIO::Strutil::fmt::format("stipple importance map: value = importance * {:g}",
                                                                   peak > 1 ? 1 / peak : 1.0));
  }
  image.pixels = pixels.ptr<float>(0);
  // The format importanceFileType chose.
  writeImageFile(path, exr ? "openexr" : "png", image);
}

}  // namespace stipple
