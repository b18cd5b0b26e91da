#pragma once
// A drawing style turns one layer's points into marks. Each style lives in its
// own file, declares its parameters once in a table (name, help, default,
// range) and a factory; styles/registry.cpp lists them. `stipple list`, the
// option checks and docs/styles.md all come from those tables.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/drawing.hpp"
#include "params/param.hpp"

namespace stipple {

// A style's options are the parameter model's (params/param.hpp).
using ParamSpec = Param;

// Option values checked against a style's table: an unknown key, a value that
// is not a number or out of range is a UserError naming the style and key.
class StyleOptions : public ParamValues {
 public:
  StyleOptions(const std::string& style, const std::vector<ParamSpec>& params,
               const std::vector<std::string>& keyValues);
  bool isSet(const std::string& key) const { return given(key); }  // given by the user
};

// What a style sees of the drawing: the layer to draw and the frame size.
struct StyleInput {
  const Layer& layer;
  int width, height;  // map pixels
};

class Style {
 public:
  virtual ~Style() = default;
  // The layer's marks (shape and geometry; the ink is filled in by the caller).
  virtual MarkLayer marks(const StyleInput& input) const = 0;
};

// Most styles are one function of the layer and their options, wrapped by styleFrom().
using MarkFunction = MarkLayer (*)(const StyleInput& input, const StyleOptions& options);
using StyleFactory = std::function<std::unique_ptr<Style>(const StyleOptions&)>;
StyleFactory styleFrom(MarkFunction marks);

// What a band of a layer's points needs besides the points and the layer's totals to be
// drawn as the whole layer draws them (a streamed run's bands, the in-memory run's pieces):
// `mapRows` rows of the map above and below each point's row, which its mark reads (the
// orientation's structure tensor; 0: none). `wholeDrawing`: why these options need every
// mark at once, a sentence that names the option; empty when they do not.
// `meanAreaOption`: an option the style takes, when 0, from the mean mark area of every
// point (strokes' width=0); a streamed run sums the areas in a first pass over the bands
// and gives the option `fromMeanArea`'s value (the whole layer's own rule for it).
struct BandNeeds {
  int mapRows = 0;
  std::string wholeDrawing;
  std::string meanAreaOption;
  double (*fromMeanArea)(double meanArea, const StyleOptions& options) = nullptr;
};
using BandNeedsOf = BandNeeds (*)(const StyleOptions& options);
BandNeeds fromPointsAlone(const StyleOptions& options);  // dots

struct StyleInfo {
  std::string name;
  std::string summary;
  std::vector<ParamSpec> params;  // the style's own and the shared ones
  StyleFactory make;
  BandNeedsOf bandNeeds = fromPointsAlone;  // the options' params marked wholeDrawing are checked besides
};

// Every style, in the order `stipple list` shows them.
std::vector<StyleInfo> styleCatalogue();

// The catalogue for `stipple list`: each style, its summary, and its options
// with default and range, as plain text or as the Markdown of docs/styles.md.
std::string styleCatalogueText();
std::string styleCatalogueMarkdown();
const StyleInfo& findStyle(const std::string& name);  // UserError if unknown

// A style with its options resolved: `--style NAME` or `--style FILE.txt`
// (a preset: a `style=NAME` line, then `key=value` lines; lines starting
// with # are comments).
// Options given on the command line override the preset's.
struct ResolvedStyle {
  const StyleInfo* info = nullptr;
  std::vector<std::string> keyValues;
};
ResolvedStyle resolveStyle(const std::string& styleOrPreset, const std::vector<std::string>& keyValues);

}  // namespace stipple
