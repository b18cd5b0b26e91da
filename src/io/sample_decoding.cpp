#include "io/sample_decoding.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace stipple {
namespace {

bool sameLetters(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// Colour-space names that mean "the numbers are linear light" (OpenImageIO's, OCIO's).
bool namesLinear(const std::string& cs) {
  for (const char* name : {"linear", "scene_linear", "lin_srgb", "lin_rec709", "srgb_linear", "Linear Rec.709 (sRGB)",
                           "ACEScg", "ACES2065-1"})
    if (sameLetters(cs, name)) return true;
  return false;
}

}  // namespace

InputTransfer declaredTransfer(const std::string& cs, float gamma) {
  const bool namesGamma = sameLetters(cs.substr(0, 5), "gamma");
  if (!namesGamma) gamma = 0;
  if (gamma <= 0 && namesGamma && cs.find_first_of("0123456789") != std::string::npos)
    gamma = std::strtof(cs.c_str() + cs.find_first_of("0123456789"), nullptr);
  if (namesLinear(cs)) return {InputTransfer::Kind::Linear};
  if (gamma > 0) return {InputTransfer::Kind::Gamma, gamma};
  return {InputTransfer::Kind::Srgb};
}

std::function<float(float)> decoderOf(const InputTransfer& t, std::string& description) {
  const float gamma = t.kind == InputTransfer::Kind::Gamma ? t.gamma : 0.0f;
  if (t.kind == InputTransfer::Kind::Linear || std::abs(gamma - 1) < 1e-3f) {
    description = "linear";
    return [](float v) { return v; };
  }
  if (gamma > 0) {
    char text[32];
    std::snprintf(text, sizeof text, "gamma %g", gamma);
    description = text;
    return [gamma](float v) { return std::pow(v, gamma); };
  }
  description = "sRGB";
  return srgbToLinear;
}

std::vector<float> decodingTable(int levels, const std::function<float(float)>& decode) {
  std::vector<float> decoded(levels);
  for (int i = 0; i < levels; ++i) decoded[i] = decode(static_cast<float>(i) / (levels - 1));
  return decoded;
}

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

}  // namespace stipple
