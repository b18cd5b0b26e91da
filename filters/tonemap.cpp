#include "filters/tonemap.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/photo.hpp>

#include <cmath>

#include "util/error.hpp"

namespace stipple {

namespace {

cv::Ptr<cv::Tonemap> openCvOperator(const FilterArgs& args) {
  const std::string& op = args.choice("op");
  const auto f = [&](const char* name) { return static_cast<float>(args.number(name)); };
  // gamma 1: the result stays linear light; the darkness is formed from it directly.
  if (op == "reinhard") return cv::createTonemapReinhard(1.0f, f("intensity"), f("light_adapt"), f("color_adapt"));
  if (op == "drago") return cv::createTonemapDrago(1.0f, f("saturation"), f("bias"));
  return cv::createTonemapMantiuk(1.0f, f("scale"), f("saturation"));
}

// OpenCV's operators take BGR with three channels; grey is replicated and reduced after.
void toneMapWithOpenCv(cv::Mat& light, const FilterArgs& args) {
  cv::Mat bgr, mapped;
  cv::cvtColor(light, bgr, light.channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_RGB2BGR);
  // OpenCV's own operators log a deprecation warning about their internal
  // multi-channel arithmetic; it is not about our input, so keep stderr clean.
  const auto level = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  try {
    openCvOperator(args)->process(bgr, mapped);
  } catch (const cv::Exception& e) {
    cv::utils::logging::setLogLevel(level);
    throw UserError("filter tonemap=" + args.choice("op") + ": OpenCV failed (" + e.err + ")");
  }
  cv::utils::logging::setLogLevel(level);
  cv::patchNaNs(mapped, 0);  // the operators take logarithms; a black pixel must not poison the map
  cv::cvtColor(mapped, light, light.channels() == 1 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGR2RGB);
}

// Each channel c -> log(1 + c) / log(1 + max): the brightest value becomes white.
void toneMapLog(cv::Mat& light, double peak) {
  cv::add(light, cv::Scalar::all(1.0), light);
  cv::log(light, light);
  light *= 1.0 / std::log1p(peak);
}

void applyTonemap(FilterImage& image, const FilterArgs& args) {
  double peak = 0;
  cv::minMaxLoc(image.pixels.reshape(1), nullptr, &peak);
  if (!(peak > 0)) return;  // all black: nothing to compress, and the operators would divide by 0
  cv::Scalar mean, deviation;
  cv::meanStdDev(image.pixels, mean, deviation);
  if (deviation == cv::Scalar::all(0)) {
    // Flat light has no range to compress: scaled so the brightest value is white, as
    // every operator does (Mantiuk's fails on zero contrast, Reinhard's divides 0 by 0).
    image.pixels *= 1.0 / peak;
    return;
  }
  if (args.choice("op") == "log")
    toneMapLog(image.pixels, peak);
  else
    toneMapWithOpenCv(image.pixels, args);
  clampValues(image.pixels, 0, 1);
}

}  // namespace


FilterInfo tonemapFilter() {
  return {"tonemap",
          "Compresses high dynamic range light into [0, 1] before the darkness is formed: OpenCV's "
          "Reinhard, Drago or Mantiuk operator (output gamma 1, i.e. linear), or a plain log mapping. An "
          "HDR file gets tonemap=reinhard automatically when the chain names no tonemap or exposure.",
          FilterStage::Light,
          {choiceParam("op", "operator", {"reinhard", "drago", "mantiuk", "log"}),
           numberParam("intensity", "overall brightness", 0, -8, 8, "reinhard"),
           numberParam("light_adapt", "0: global adaptation, 1: per pixel", 1, 0, 1, "reinhard"),
           numberParam("color_adapt", "0: per channel, 1: luminance-based", 0, 0, 1, "reinhard"),
           numberParam("bias", "contrast of the log base, best 0.7-0.9", 0.85, 0, 1, "drago"),
           numberParam("saturation", "colour saturation (drago, mantiuk)", 1, 0, 4),
           numberParam("scale", "contrast scale factor, best 0.65-0.85", 0.7, 0.01, 2, "mantiuk")},
          applyTonemap,
          {.mapsTone = true,
           .needsColour = true,
           .hdrDefault = true,
           .streaming = needsTheWholePicture("it compresses the light by the whole picture's peak and spread (and the "
                                             "operators' global adaptation); tone map the file first")}};
}

}  // namespace stipple
