#pragma once
// Every method `stipple compare` can run, as data: name, summary, family,
// parameters and one small function, registered in one explicit list.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/correction_table.hpp"
#include "core/geometry.hpp"
#include "core/sampler.hpp"
#include "methods/error_diffusion.hpp"
#include "params/param.hpp"

namespace stipple {

// What a method sees: the darkness to reproduce and, for stipples, how many dots.
struct MethodInput {
  cv::Mat darkness;        // CV_32FC1 in [0, 1], continuous
  SamplingDomain domain;   // of the map in the fixed Penrose tiling
  size_t points = 0;       // stippling methods emit exactly this many (when the map allows)
};

// A stipple (points, drawn later as coverage-matched dots) or a binary raster.
struct MethodOutput {
  std::vector<Vec2> points;
  cv::Mat halftone;  // CV_32FC1, 0 or 1; empty for stipples
  bool relaxed = false;  // relaxed points (table or Lloyd): drawn with the tone rule for relaxed layers
  // The importance at each point as the main job's stage keeps it (the sampler's value);
  // empty for methods with their own placement: looked up in the map's pixel.
  std::vector<float> importance;
  std::vector<float> tableShares;  // as the main job's stage keeps them (Stipple::tableShare); empty: 1
  bool isStipple() const { return halftone.empty(); }
};

enum class MethodFamily { ErrorDiffusion, OrderedDither, Stippling, CdfSampling, Noise };
const char* familyName(MethodFamily family);

struct CompareMethod {
  CompareMethod(std::string name, std::string summary, MethodFamily family, std::vector<Param> params,
                std::function<MethodOutput(const MethodInput&)> run, std::function<void()> prepare = {});
  std::string name;
  std::string summary;     // one line, with the reference
  MethodFamily family;
  std::vector<Param> params;  // what it runs with, each declared with its value as the default
  std::string parameters;     // as written to the results, e.g. "kernel=stucki serpentine=0" (from params)
  std::function<MethodOutput(const MethodInput&)> run;
  // Untimed set-up done once (e.g. generating a threshold matrix); may be empty.
  std::function<void()> prepare = {};
};

struct CompareSettings {
  DiffusionOptions diffusion;
  std::optional<DiffusionKernel> userKernel;  // --kernel FILE: one more error diffusion
  const CorrectionTable* table = nullptr;     // "penrose-table" exists only with a table
  bool lloydFromRandom = false;               // start Lloyd from white noise instead of Penrose
  uint32_t seed = 1;                          // of every random method: runs repeat exactly
};

// The Lloyd iteration counts that each get a row (docs/quality-metrics.md).
inline constexpr int kLloydIterations[] = {1, 2, 5, 10, 20, 50};
// The fast pixel-Lloyd iteration counts with a row each (relax-K, after the table).
inline constexpr int kRelaxIterations[] = {1, 2, 5, 10, 20};

// All methods available with these settings, in report order.
std::vector<CompareMethod> compareMethods(const CompareSettings& settings);

struct MethodSummary {
  std::string name, summary;
  std::vector<Param> params;  // what the method runs with, each declared with its value as the default
};
// Name and summary of every method, for `stipple list` (penrose-table included).
std::vector<MethodSummary> compareMethodCatalogue();

// The methods named in `names` (in that order), all of them when `names` is
// empty. Throws UserError for an unknown or repeated name, or penrose-table without a table.
std::vector<CompareMethod> selectMethods(const CompareSettings& settings, const std::vector<std::string>& names);

}  // namespace stipple
