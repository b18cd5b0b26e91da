#include "compare/compare_methods.hpp"

#include <algorithm>

#include "methods/blue_noise_matrix.hpp"
#include "methods/cdf_sampling.hpp"
#include "methods/lloyd.hpp"
#include "methods/ordered_dither.hpp"
#include "model_cv/importance_mat.hpp"
#include "pipeline/stipple_job.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

constexpr const char* kTableName = "penrose-table";
constexpr const char* kTableSummary =
    "Penrose sampling with the corrective-vector lookup table (section 6): the built-in table, or --lut FILE";

Param correctionParam(const std::string& used) {
  return choiceParam("correction", "the lookup table's corrective vectors", {"none", "table"}, used);
}

Param relaxParam(int iterations) {
  return integerParam("relax", "fast weighted Lloyd iterations after the table", iterations, 0, 1000);
}

MethodOutput raster(cv::Mat halftone) { return {{}, std::move(halftone), false, {}, {}}; }

// The main job's placement settings (StippleJob's defaults) with the table, the
// relaxation and the sampler's threads of a method.
StippleJob placement(const CorrectionTable* table, int relaxIterations, unsigned threads) {
  StippleJob job;
  job.correction = table;
  relaxExactly(job, relaxIterations);
  job.samplerThreads = threads;
  return job;
}

// The points as the main job's sample and relax stages place them (sampleLayer) on
// the method's map, with the importance the main job draws them by.
MethodOutput stageOutput(const MethodInput& in, const StippleJob& job, bool relaxed) {
  ImportanceMap map;
  map.values = floatImageOf(in.darkness);
  map.domain = in.domain;
  StippleReport report;
  const Layer layer = sampleLayer(map, in.points, job, report);
  MethodOutput output;
  output.relaxed = relaxed;
  output.points.reserve(layer.points.size());
  output.importance.reserve(layer.points.size());
  output.tableShares.reserve(layer.points.size());
  for (const Stipple& s : layer.points) {
    output.points.push_back(s.position);
    output.importance.push_back(s.importance);
    output.tableShares.push_back(s.tableShare);
  }
  return output;
}

// The plain tiling (no table, no relaxation), on one thread as timed before.
MethodOutput penroseOutput(const MethodInput& in) { return stageOutput(in, placement(nullptr, 0, 1), false); }
std::vector<Vec2> penrosePoints(const MethodInput& in) { return penroseOutput(in).points; }

using CdfSampler = std::vector<Vec2> (*)(const InverseCdf&, size_t, uint32_t seed);

std::vector<Vec2> haltonPoints(const InverseCdf& cdf, size_t count, uint32_t) { return haltonCdfPoints(cdf, count); }

// The CDF samplers need some darkness; an empty request or a white map gives no points.
std::vector<Vec2> cdfPoints(const MethodInput& in, CdfSampler sampler, uint32_t seed) {
  if (in.points == 0 || cv::countNonZero(in.darkness > 0) == 0) return {};
  return sampler(InverseCdf(in.darkness), in.points, seed);
}

MethodOutput stippleOutput(std::vector<Vec2> points, bool relaxed = false) {
  return {std::move(points), {}, relaxed, {}, {}};
}

std::vector<Vec2> lloydPoints(const MethodInput& in, int iterations, bool fromRandom, uint32_t seed) {
  std::vector<Vec2> points = fromRandom ? cdfPoints(in, whiteNoiseCdfPoints, seed) : penrosePoints(in);
  if (points.size() > 1) LloydRelaxation(importanceViewOf(in.darkness)).relax(points, iterations);
  return points;
}

void addErrorDiffusion(std::vector<CompareMethod>& methods, const DiffusionKernel& kernel, DiffusionOptions options) {
  methods.push_back({kernel.name, kernel.summary, MethodFamily::ErrorDiffusion,
                     {textParam("kernel", "the error diffusion kernel", kernel.name),
                      integerParam("serpentine", "1: rows scanned alternately left and right (--serpentine)",
                                   options.serpentine ? 1 : 0, 0, 1)},
                     [kernel, options](const MethodInput& in) { return raster(diffuseError(in.darkness, kernel, options)); }});
}

void addOrderedDither(std::vector<CompareMethod>& methods) {
  for (int n : {2, 4, 8, 16}) {
    const cv::Mat matrix = bayerMatrix(n);
    methods.push_back({"bayer-" + std::to_string(n), "Bayer 1973 ordered dither, " + std::to_string(n) + "x" +
                                                         std::to_string(n) + " recursive index matrix",
                       MethodFamily::OrderedDither, {textParam("matrix", "threshold matrix", "bayer" + std::to_string(n))},
                       [matrix](const MethodInput& in) { return raster(thresholdDither(in.darkness, matrix)); }});
  }
  methods.push_back({"blue-noise-64", "threshold matrix by void-and-cluster (Ulichney 1993), 64x64, sigma 1.5",
                     MethodFamily::OrderedDither,
                     {textParam("matrix", "threshold matrix", "void-and-cluster"),
                      integerParam("size", "matrix side", 64, 64, 64), numberParam("sigma", "cluster filter", 1.5, 1.5, 1.5)},
                     [](const MethodInput& in) { return raster(thresholdDither(in.darkness, blueNoiseMatrix64())); },
                     [] { blueNoiseMatrix64(); }});
}

void addStippling(std::vector<CompareMethod>& methods, const CompareSettings& s) {
  methods.push_back({"penrose", "Penrose-tiling importance sampling (Ostromoukhov et al. 2004), exact N",
                     MethodFamily::Stippling, {correctionParam("none")},
                     [](const MethodInput& in) { return penroseOutput(in); }});
  if (s.table) {
    const CorrectionTable* table = s.table;
    methods.push_back({kTableName, kTableSummary,
                       MethodFamily::Stippling,
                       {correctionParam("table"),
                        integerParam("bins", "importance bins of the table (--lut)", table->importanceBins, 1, 256)},
                       [table](const MethodInput& in) {
                         return stageOutput(in, placement(table, 0, 1), true);
                       }});
  }
  methods.push_back({"default", "what 'stipple IMAGE -n N' draws: Penrose, the built-in table, then " +
                                     std::to_string(kDefaultRelaxIterations) + " fast Lloyd iterations (one more where fine texture still moves)",
                     MethodFamily::Stippling, {correctionParam("table"), relaxParam(kDefaultRelaxIterations)},
                     [](const MethodInput& in) {
                       StippleJob job;  // the main command's defaults, on its default threads
                       job.samplerThreads = defaultThreadCount();
                       return stageOutput(in, job, true);
                     }});
  const CorrectionTable* relaxTable = s.table ? s.table : &defaultCorrectionTable();
  for (int k : kRelaxIterations)
    methods.push_back({"relax-" + std::to_string(k),
                       "penrose-table, then " + std::to_string(k) + (k == 1 ? " iteration" : " iterations") +
                           " of fast weighted Lloyd on the pixels (docs/relaxation.md)",
                       MethodFamily::Stippling, {correctionParam("table"), relaxParam(k)},
                       [k, relaxTable](const MethodInput& in) {
                         return stageOutput(in, placement(relaxTable, k, defaultThreadCount()), true);
                       }});
  const char* start = s.lloydFromRandom ? "white-noise" : "penrose";
  for (int k : kLloydIterations)
    methods.push_back({"lloyd-" + std::to_string(k),
                       "weighted Lloyd relaxation (Secord 2002 stippling), " + std::to_string(k) + " iterations",
                       MethodFamily::Stippling,
                       {integerParam("iterations", "Lloyd iterations", k, 1, 1000),
                        choiceParam("start", "the points Lloyd starts from (--lloyd-from-random: white-noise)",
                                    {"penrose", "white-noise"}, start)},
                       [k, random = s.lloydFromRandom, seed = s.seed](const MethodInput& in) {
                         return stippleOutput(lloydPoints(in, k, random, seed), true);
                       }});
}

void addCdfSampler(std::vector<CompareMethod>& methods, std::string name, std::string summary,
                   std::vector<Param> params, CdfSampler sampler, uint32_t seed) {
  methods.push_back({std::move(name), std::move(summary), MethodFamily::CdfSampling, std::move(params),
                     [sampler, seed](const MethodInput& in) { return stippleOutput(cdfPoints(in, sampler, seed)); }});
}

void addCdfSampling(std::vector<CompareMethod>& methods, uint32_t seed) {
  const std::vector<Param> seeded{integerParam("seed", "of the random numbers: runs repeat exactly", seed, 0, 4294967295.0)};
  addCdfSampler(methods, "cdf-white", "white noise: inverse-CDF sampling with a fixed-seed RNG", seeded,
                whiteNoiseCdfPoints, seed);
  addCdfSampler(methods, "cdf-stratified", "jittered strata of the unit square through the inverse CDF", seeded,
                stratifiedCdfPoints, seed);
  addCdfSampler(methods, "cdf-halton", "Halton sequence (bases 2, 3) through the inverse CDF",
                {textParam("bases", "of the two coordinates", "2,3")},
                haltonPoints, seed);
  methods.push_back({"white-noise-dither", "threshold against per-pixel uniform noise", MethodFamily::Noise, seeded,
                     [seed](const MethodInput& in) { return raster(whiteNoiseDither(in.darkness, seed)); }});
}

}  // namespace

CompareMethod::CompareMethod(std::string name_, std::string summary_, MethodFamily family_, std::vector<Param> params_,
                             std::function<MethodOutput(const MethodInput&)> run_, std::function<void()> prepare_)
    : name(std::move(name_)), summary(std::move(summary_)), family(family_), params(std::move(params_)),
      parameters(paramDefaults(params)), run(std::move(run_)), prepare(std::move(prepare_)) {}

const char* familyName(MethodFamily family) {
  switch (family) {
    case MethodFamily::ErrorDiffusion: return "error diffusion";
    case MethodFamily::OrderedDither: return "ordered dither";
    case MethodFamily::Stippling: return "stippling";
    case MethodFamily::CdfSampling: return "CDF sampling";
    case MethodFamily::Noise: return "noise";
  }
  return "?";
}

std::vector<CompareMethod> compareMethods(const CompareSettings& settings) {
  std::vector<CompareMethod> methods;
  for (const DiffusionKernel& k : diffusionKernels()) addErrorDiffusion(methods, k, settings.diffusion);
  if (settings.userKernel) addErrorDiffusion(methods, *settings.userKernel, settings.diffusion);
  addOrderedDither(methods);
  addStippling(methods, settings);
  addCdfSampling(methods, settings.seed);
  return methods;
}

std::vector<MethodSummary> compareMethodCatalogue() {
  std::vector<MethodSummary> catalogue;
  for (const CompareMethod& m : compareMethods({})) {
    catalogue.push_back({m.name, m.summary, m.params});
    if (m.name == "penrose")
      catalogue.push_back({kTableName, kTableSummary, {correctionParam("table")}});
  }
  return catalogue;
}

std::vector<CompareMethod> selectMethods(const CompareSettings& settings, const std::vector<std::string>& names) {
  std::vector<CompareMethod> all = compareMethods(settings);
  if (names.empty()) return all;
  std::vector<CompareMethod> chosen;
  for (const std::string& name : names) {
    if (std::count(names.begin(), names.end(), name) > 1) throw UserError("method '" + name + "' is named twice");
    auto found = std::find_if(all.begin(), all.end(), [&](const CompareMethod& m) { return m.name == name; });
    if (found != all.end()) {
      chosen.push_back(*found);
      continue;
    }
    if (name == kTableName) throw UserError("method penrose-table needs a correction table: add --lut FILE");
    throw UserError("unknown method '" + name + "' (see 'stipple list')");
  }
  return chosen;
}

}  // namespace stipple
