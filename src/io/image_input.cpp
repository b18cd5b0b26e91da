#include "io/image_input.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include "util/error.hpp"

namespace stipple {

float srgbToLinear(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

namespace {

std::string firstLine(std::string s) {
  const auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

bool isFloatFormat(const OIIO::TypeDesc& t) {
  return t.basetype == OIIO::TypeDesc::FLOAT || t.basetype == OIIO::TypeDesc::HALF ||
         t.basetype == OIIO::TypeDesc::DOUBLE;
}

// Which channels hold colour and alpha, and how alpha is stored.
struct Layout {
  int channels = 0;        // in the file
  int colour = 1;          // 1 (grey) or 3 (RGB): channels 0..colour-1
  int alpha = -1;          // channel index, -1 for none
  bool associated = false; // colour already multiplied by alpha (EXR)
};

Layout layoutOf(const OIIO::ImageSpec& spec) {
  Layout l;
  l.channels = spec.nchannels;
  l.colour = spec.nchannels >= 3 ? 3 : 1;
  l.alpha = spec.alpha_channel;
  if (l.alpha < 0 && (spec.nchannels == 2 || spec.nchannels == 4)) l.alpha = spec.nchannels - 1;
  if (l.alpha >= 0 && l.alpha < l.colour) l.alpha = -1;  // an "alpha" among R, G, B: not trustworthy
  l.associated = spec.get_int_attribute("oiio:UnassociatedAlpha", 0) == 0;
  return l;
}

// The transfer function to undo for integer files.
std::function<float(float)> decoderFor(const OIIO::ImageSpec& spec, std::string& description) {
  const std::string cs = spec.get_string_attribute("oiio:ColorSpace");
  if (cs == "Linear" || cs == "linear" || cs == "scene_linear" || cs == "lin_srgb") {
    description = "linear";
    return [](float v) { return v; };
  }
  const float gamma = spec.get_float_attribute("oiio:Gamma", 0.0f);
  if (cs.rfind("Gamma", 0) == 0 && gamma > 0) {
    description = "gamma " + std::to_string(gamma);
    return [gamma](float v) { return std::pow(v, gamma); };
  }
  description = "sRGB";
  return srgbToLinear;
}

// One output row from one row of linear samples (all file channels):
// alpha composited over white, then kept as colour or reduced to luminance.
void composeRow(const float* in, float* out, int width, const Layout& l, const ReadOptions& options) {
  for (int x = 0; x < width; ++x, in += l.channels) {
    const float a = l.alpha >= 0 ? std::clamp(in[l.alpha], 0.0f, 1.0f) : 1.0f;
    float c[3];
    for (int k = 0; k < l.colour; ++k) c[k] = (l.associated ? in[k] : in[k] * a) + (1.0f - a);
    if (l.colour == 1) {
      *out++ = c[0];
    } else if (options.luminanceWeights) {
      const auto& w = *options.luminanceWeights;
      *out++ = w[0] * c[0] + w[1] * c[1] + w[2] * c[2];
    } else {
      *out++ = c[0], *out++ = c[1], *out++ = c[2];
    }
  }
}

int outputChannels(const Layout& l, const ReadOptions& options) {
  return l.colour == 3 && !options.luminanceWeights ? 3 : 1;
}

// Integer files are read in strips and decoded through a table, so the only
// full-size buffer is the output (no raw copy, no float colour copy when reducing).
template <typename Raw>
void readIntegerStrips(OIIO::ImageInput& in, const Layout& l, const std::function<float(float)>& decode,
                       const ReadOptions& options, cv::Mat& out, const std::string& path) {
  const OIIO::ImageSpec& spec = in.spec();
  constexpr int kLevels = std::numeric_limits<Raw>::max() + 1;
  std::vector<float> decoded(kLevels);
  for (int i = 0; i < kLevels; ++i) decoded[i] = decode(static_cast<float>(i) / (kLevels - 1));
  const OIIO::TypeDesc type = sizeof(Raw) == 1 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16;
  constexpr int kStrip = 64;
  std::vector<Raw> raw(static_cast<size_t>(kStrip) * spec.width * l.channels);
  std::vector<float> row(static_cast<size_t>(spec.width) * l.channels);
  for (int y0 = 0; y0 < spec.height; y0 += kStrip) {
    const int y1 = std::min(spec.height, y0 + kStrip);
    if (!in.read_scanlines(0, 0, spec.y + y0, spec.y + y1, 0, 0, l.channels, type, raw.data()))
      throw UserError(path + ": cannot decode image (" + firstLine(in.geterror()) + ")");
    for (int y = y0; y < y1; ++y) {
      const Raw* src = raw.data() + static_cast<size_t>(y - y0) * spec.width * l.channels;
      for (size_t i = 0; i < row.size(); ++i) row[i] = decoded[src[i]];
      if (l.alpha >= 0)  // alpha is coverage, never sRGB-encoded
        for (size_t i = l.alpha; i < row.size(); i += l.channels) row[i] = static_cast<float>(src[i]) / (kLevels - 1);
      composeRow(row.data(), out.ptr<float>(y), spec.width, l, options);
    }
  }
}

// Bad values in float files, by kind: how many, and where the first one is.
struct BadValues {
  size_t count = 0;
  int x = -1, y = -1;
  void note(size_t index, int width, int channels) {
    if (count++ == 0) x = static_cast<int>(index / channels % width), y = static_cast<int>(index / channels / width);
  }
  std::string where() const { return "first at x=" + std::to_string(x) + ", y=" + std::to_string(y); }
};

void repairFloats(cv::Mat& samples, int width, int channels, const std::string& path,
                  std::vector<std::string>& warnings) {
  float* p = samples.ptr<float>(0);
  const size_t n = samples.total() * samples.channels();
  float largest = 0;
  for (size_t i = 0; i < n; ++i)
    if (std::isfinite(p[i])) largest = std::max(largest, p[i]);
  BadValues nan, inf, negative;
  for (size_t i = 0; i < n; ++i) {
    if (std::isnan(p[i])) nan.note(i, width, channels), p[i] = 0;
    else if (p[i] == std::numeric_limits<float>::infinity()) inf.note(i, width, channels), p[i] = largest;
    else if (p[i] < 0) negative.note(i, width, channels), p[i] = 0;
  }
  if (nan.count) warnings.push_back(path + ": " + std::to_string(nan.count) + " NaN values (" + nan.where() + ") set to 0");
  if (inf.count)
    warnings.push_back(path + ": " + std::to_string(inf.count) + " +Inf values (" + inf.where() +
                       ") clamped to the largest finite value " + std::to_string(largest));
  if (negative.count)
    warnings.push_back(path + ": " + std::to_string(negative.count) + " negative values (" + negative.where() +
                       ") set to 0");
}

void readFloats(OIIO::ImageInput& in, const Layout& l, const ReadOptions& options, LinearImage& image,
                const std::string& path) {
  const OIIO::ImageSpec& spec = in.spec();
  cv::Mat samples(spec.height, spec.width, CV_32FC(l.channels));
  if (!in.read_image(0, 0, 0, l.channels, OIIO::TypeDesc::FLOAT, samples.ptr<float>(0)))
    throw UserError(path + ": cannot decode image (" + firstLine(in.geterror()) + ")");
  repairFloats(samples, spec.width, l.channels, path, image.warnings);
  for (int y = 0; y < spec.height; ++y) composeRow(samples.ptr<float>(y), image.pixels.ptr<float>(y), spec.width, l, options);
}

void checkReadable(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw UserError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw UserError(path + ": is a folder, not an image");
}

}  // namespace

cv::Mat orientedForDisplay(const cv::Mat& pixels, int orientation) {
  cv::Mat out;
  switch (orientation) {
    case 2: cv::flip(pixels, out, 1); return out;                        // mirrored left-right
    case 3: cv::rotate(pixels, out, cv::ROTATE_180); return out;
    case 4: cv::flip(pixels, out, 0); return out;                        // mirrored top-bottom
    case 5: cv::transpose(pixels, out); return out;                      // across the main diagonal
    case 6: cv::rotate(pixels, out, cv::ROTATE_90_CLOCKWISE); return out;
    case 7: cv::transpose(pixels, out), cv::rotate(out, out, cv::ROTATE_180); return out;  // anti-diagonal
    case 8: cv::rotate(pixels, out, cv::ROTATE_90_COUNTERCLOCKWISE); return out;
    default: return pixels;
  }
}

LinearImage readLinearImage(const std::string& path, const ReadOptions& options) {
  checkReadable(path);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // OIIO would premultiply in sRGB-encoded values
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) throw UserError(path + ": not a readable image (" + firstLine(OIIO::geterror()) + ")");
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) throw UserError(path + ": image has no pixels");
  const Layout layout = layoutOf(spec);
  LinearImage image;
  image.floatingPoint = isFloatFormat(spec.format);
  image.bitsPerSample = static_cast<int>(spec.format.size() * 8);
  image.colorSpace = spec.get_string_attribute("oiio:ColorSpace");
  image.orientation = spec.get_int_attribute("Orientation", 1);
  image.pixels.create(spec.height, spec.width, CV_32FC(outputChannels(layout, options)));
  if (image.floatingPoint) {
    image.decoding = "linear";
    readFloats(*in, layout, options, image, path);
    cv::minMaxLoc(image.pixels.reshape(1), nullptr, &image.peak);
  } else {
    const auto decode = decoderFor(spec, image.decoding);
    if (spec.format.basetype == OIIO::TypeDesc::UINT8 || spec.format.basetype == OIIO::TypeDesc::INT8)
      readIntegerStrips<uint8_t>(*in, layout, decode, options, image.pixels, path);
    else
      readIntegerStrips<uint16_t>(*in, layout, decode, options, image.pixels, path);
    image.peak = 1;
  }
  image.pixels = orientedForDisplay(image.pixels, image.orientation);
  return image;
}

}  // namespace stipple
