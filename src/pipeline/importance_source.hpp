#pragma once
// file -> importance map(s): OpenImageIO input, linear light, then the filter chain
// (filters/filter.hpp: light filters, darkness = 1 - light per ink, importance filters).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "io/image_input.hpp"
#include "model/importance_map.hpp"

namespace stipple {

enum class ColorMode { Luminance, Rgb, Cmyk };

// One ink of a colour mode: the name its layer and map carry, and its colour
// (sRGB, ideal process inks).
struct Ink {
  const char* name;
  double rgb[3];
};
// The inks of a mode in layer order: "ink" (black) for luminance, cyan, magenta,
// yellow for rgb, and black after them for cmyk. The one list of ink names.
std::vector<Ink> inksOf(ColorMode mode);
std::vector<std::string> inkNames(ColorMode mode);

// Where ink `ink` (its index in inksOf) of a colour mode sits in the tiling, beyond the
// light's origin: 0 for the first, so that the inks' dots do not coincide.
Vec2 inkShift(size_t ink, double referenceSize);

// Darkness from light: Linear, 1 - linear light (what ink on paper reflects:
// a mid-grey photo, sRGB 0.45, gets 83 % ink); Perceptual, 1 - the sRGB-encoded
// value (the pixel values as they are, as StippleGen uses them: 55 % ink there).
enum class Tone { Linear, Perceptual };

// Darkness of one channel of light, in place: 1 - clamp(light, 0, 1), or for
// Tone::Perceptual 1 - its sRGB encoding.
cv::Mat darknessOf(cv::Mat light, Tone tone);

struct ImportanceOptions {
  // Filter specs in the order given, e.g. {"tonemap=reinhard", "gamma=1.8"}.
  // A step whose FilterRole turns the defaults off ("none") alone: importance = 1 - linear
  // luminance exactly.
  std::vector<std::string> filters;
  ColorMode colorMode = ColorMode::Luminance;
  Tone tone = Tone::Linear;  // --tone
  InputTransfer transfer;  // what 8/16-bit files encode (--input-transfer)
};

struct ImportanceReport {
  std::vector<std::string> warnings;  // one line each (bad pixels found, defaults applied, ...)
  bool highDynamicRange = false;      // a float file with linear values above 1
  int sourceWidth = 0, sourceHeight = 0;  // as displayed (orientation applied)
  // What was done, in order: the decoding, then each filter run (automatic ones marked).
  std::vector<std::string> steps;
};

// One map for Luminance ("ink"), three for Rgb (cyan = 1 - R, magenta = 1 - G,
// yellow = 1 - B), four for Cmyk (for independently placed dots, full grey-
// component replacement: black = 1 - max(R, G, B), cyan = 1 - R / max(R, G, B),
// ...), all in linear light. In Rgb and Cmyk each ink's domain is moved to its
// own part of the tiling, so the inks' dots do not coincide.
// Throws UserError with a one-line message naming the file on any bad input.
std::vector<ImportanceMap> loadImportance(const std::string& path, const ImportanceOptions& options,
                                          ImportanceReport* report = nullptr);

// The chain as a streamed run (--band-rows) runs it, one band of rows at a time, each
// step as its filter declares (FilterRole::streaming): a band's importance is then the
// same rows of loadImportance's map. Light read with readerWeights() in luminance mode,
// in colour for the colour modes.
class BandChain {
 public:
  // UserError for a bad spec, as loadImportance says it, and naming the first step
  // that needs the whole picture (tonemap, resize, crop), with the filter's reason.
  explicit BandChain(const std::vector<std::string>& filters);
  ~BandChain();
  BandChain(BandChain&&) noexcept;
  std::array<float, 3> readerWeights() const;
  // A step maps the tone or turns the defaults off: light above 1 gets no automatic
  // tone mapping (which needs the whole picture), as loadImportance decides it.
  bool takesHighDynamicRange() const;
  // The rows the steps read above and below a pixel, summed over the chain: a band's
  // rows are exact when read with this many more on each side (or the picture's edge).
  int rowsAround() const { return rowsAround_; }
  // The importance of `light` (one channel, rows [top, bottom) of the picture) without
  // its first `above` and last `below` rows, which were read only for the steps.
  // UserError naming `path` for a step that finds the image unfit.
  cv::Mat importance(cv::Mat light, Tone tone, int above, int below, const std::string& path) const;
  // The same for each ink of `mode` (colour `light` for rgb and cmyk), in inksOf's order:
  // the same rows of each of loadImportance's maps.
  std::vector<cv::Mat> inks(cv::Mat light, ColorMode mode, Tone tone, int above, int below,
                            const std::string& path) const;

 private:
  struct Steps;
  std::unique_ptr<const Steps> steps_;
  int rowsAround_ = 0;
};

enum class ImportanceFileType { Exr, Png };

// The type --save-importance writes for `path` (by extension, any case); UserError
// for any other extension, so a run can refuse it before reading the image.
ImportanceFileType importanceFileType(const std::string& path);

// Writes a map so users can see what will be sampled, atomically: .exr keeps the
// floats exactly; .png is 16-bit linear (gAMA 1.0), the importance itself unless
// it exceeds 1, then scaled by 1 / peak (the factor is in the file's ImageDescription).
void saveImportance(const ImportanceMap& map, const std::string& path);

}  // namespace stipple
