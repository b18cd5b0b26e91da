#include "io/image_input.hpp"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>

#include "util/error.hpp"

namespace stipple {

float srgbToLinear(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

namespace {

bool isFloatFormat(const OIIO::TypeDesc& t) {
  return t.basetype == OIIO::TypeDesc::FLOAT || t.basetype == OIIO::TypeDesc::HALF ||
         t.basetype == OIIO::TypeDesc::DOUBLE;
}

std::string firstLine(std::string s) {
  const auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

}  // namespace

LinearImage readLinearImage(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw UserError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw UserError(path + ": is a folder, not an image");
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw UserError(path + ": not a readable image (" + firstLine(OIIO::geterror()) + ")");
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) throw UserError(path + ": image has no pixels");
  LinearImage image;
  image.channels = spec.nchannels;
  image.floatingPoint = isFloatFormat(spec.format);
  image.colorSpace = spec.get_string_attribute("oiio:ColorSpace");
  image.pixels.create(spec.height, spec.width, CV_32FC(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.ptr<float>(0)))
    throw UserError(path + ": cannot decode image (" + firstLine(in->geterror()) + ")");
  const bool linear = image.floatingPoint || image.colorSpace == "Linear" || image.colorSpace == "linear";
  if (!linear) {
    float* p = image.pixels.ptr<float>(0);
    const size_t n = image.pixels.total() * static_cast<size_t>(spec.nchannels);
    for (size_t i = 0; i < n; ++i) p[i] = srgbToLinear(p[i]);
  }
  return image;
}

}  // namespace stipple
