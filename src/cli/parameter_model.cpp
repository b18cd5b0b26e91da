// The tool's parameter model gathered from its declarations, for `stipple list`
// (params/param_json.hpp), docs/options.md and the preview.
#include "cli/compare_command.hpp"
#include "cli/lights_command.hpp"
#include "cli/list_command.hpp"
#include "cli/lut_command.hpp"
#include "cli/main_options.hpp"
#include "cli/merge_command.hpp"
#include "cli/preview_command.hpp"
#include "compare/compare_methods.hpp"
#include "filters/filter.hpp"
#include "params/param_json.hpp"
#include "styles/style.hpp"

namespace stipple {

ParamModel parameterModel() {
  ParamModel model;
  model.version = STIPPLE_VERSION;
  model.inputs = {mainInputsParam()};
  model.options = mainOptionParams();
  model.options.push_back(pixelLimitParam());
  for (const FilterInfo& f : filterCatalogue()) model.filters.push_back({f.name, f.summary, stageName(f.stage), f.params});
  for (const StyleInfo& s : styleCatalogue()) model.styles.push_back({s.name, s.summary, "", s.params});
  for (const MethodSummary& m : compareMethodCatalogue()) model.methods.push_back({m.name, m.summary, "", m.params});
  model.commands = {
      {"lut build", kLutBuildSummary, "", lutBuildParams()},
      {"lut refine", kLutRefineSummary, "", lutRefineParams()},
      {"lut show", kLutShowSummary, "", lutShowParams()},
      {"lut report", kLutReportSummary, "", lutReportParams()},
      {"compare", kCompareSummary, "", compareOptionParams()},
      {"lights", kLightsSummary, "", lightsOptionParams()},
      {"merge", kMergeSummary, "", mergeParams()},
      {"preview", kPreviewSummary, "", previewParams()},
      {"list", kListSummary, "", listParams()},
  };
  return model;
}

std::string parameterModelJson() { return parameterModelJson(parameterModel()); }

}  // namespace stipple
