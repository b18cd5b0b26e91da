#pragma once
// The preview's drawing: the command line's stages (runStippleJob: loadImportance,
// placeSamples, PreparedStyle::apply, writeStyled), each result kept while what it
// depends on is unchanged, so that a slider moves only the stages after it:
//   the importance maps and their pyramids  <- the image, the filter chain, colour mode,
//                                              tone, input transfer, pixel limit
//   the placed points                       <- the maps, count or magnitude, table,
//                                              relaxation iterations and step
//   the resolved style                      <- the style and its options
// A point-count or style change does not decode or filter again; a style or page
// change does not sample again. The output equals runStippleJob's byte for byte
// (PreviewServerTest.RenderEqualsCommandLine).
#include <memory>
#include <string>
#include <vector>

#include "pipeline/stipple_job.hpp"

namespace stipple {

class MaxPyramid;

// Which stages a drawing took from the cache.
struct PreviewReuse {
  bool maps = false, points = false, style = false;
};

class PreviewPipeline {
 public:
  PreviewPipeline();
  ~PreviewPipeline();
  PreviewPipeline(const PreviewPipeline&) = delete;
  PreviewPipeline& operator=(const PreviewPipeline&) = delete;

  // The drawing of `input` with `job` written to `output` (its extension names the format).
  StippleReport draw(const std::string& input, const std::string& output, const StippleJob& job,
                     PreviewReuse* reuse = nullptr);
  // The first ink's importance map saved to `path` (.png), without sampling.
  StippleReport saveFirstMap(const std::string& input, const std::string& path, const StippleJob& job,
                             PreviewReuse* reuse = nullptr);
  void forget();  // the image changed under the same name (an upload)

 private:
  struct Maps;
  struct Points;
  struct Style;
  const Maps& maps(const std::string& input, const StippleJob& job, StippleReport& report, PreviewReuse& reuse);
  Points& points(const Maps& maps, const std::string& input, const StippleJob& job, PreviewReuse& reuse);
  const PreparedStyle& style(const OutputOptions& options, PreviewReuse& reuse);

  std::unique_ptr<Maps> maps_;
  std::unique_ptr<Points> points_;
  std::unique_ptr<Style> style_;
};

}  // namespace stipple
