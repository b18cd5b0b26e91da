#include "cli/compare_command.hpp"
#include "cli/lut_command.hpp"
#include "cli/memory_failure.hpp"
#include "cli/option_checks.hpp"
#include "params/param_cli.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "compare/colour_compare.hpp"
#include "compare/compare_images.hpp"
#include "compare/compare_report.hpp"
#include "compare/error_plot.hpp"
#include "compare/styled_renderings.hpp"
#include "pipeline/importance_source.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/read_file.hpp"

namespace stipple {

namespace fs = std::filesystem;

namespace {

struct CompareOptions {
  std::string input, output;
  std::vector<std::string> methods, filters;
  int runs = 5;
  double sigma = 1.5;
  size_t points = 0;
  std::string kernelPath, lutPath;
  bool serpentine = false, lloydFromRandom = false, noToneCurve = false, quiet = false;
  StyledRenderings styled;
};

struct Selection {
  std::vector<CompareMethod> methods;
  std::vector<std::string> notes;
};

Selection chooseMethods(const CompareOptions& o, CompareSettings& settings, CorrectionTable& table) {
  Selection s;
  settings.diffusion.serpentine = o.serpentine;
  settings.lloydFromRandom = o.lloydFromRandom;
  std::vector<std::string> names = o.methods;
  if (!o.kernelPath.empty()) {
    settings.userKernel = parseDiffusionKernel(readSmallFile(o.kernelPath, "kernel file"), o.kernelPath);
    for (const CompareMethod& m : compareMethods({}))
      if (m.name == settings.userKernel->name)
        throw UserError(o.kernelPath + ": kernel name '" + m.name + "' is taken by a built-in method");
    if (!names.empty() && std::find(names.begin(), names.end(), settings.userKernel->name) == names.end())
      names.push_back(settings.userKernel->name);
  }
  // penrose-table runs with the table the main command uses, unless --lut names another.
  table = o.lutPath.empty() ? defaultCorrectionTable() : loadCorrectionTable(o.lutPath);
  settings.table = &table;
  s.methods = selectMethods(settings, names);
  return s;
}

// Every file the report writes, as writeReport names them.
std::vector<std::string> reportFiles(const CompareOptions& o, const std::vector<CompareMethod>& methods) {
  const fs::path dir(o.output);
  std::vector<std::string> files;
  for (const char* name : {"results.csv", "results.json", "error-vs-time.png", "side-by-side.png", "colour-results.csv"})
    files.push_back((dir / name).string());
  for (const CompareMethod& m : methods) {
    files.push_back((dir / (m.name + ".png")).string());
    if (!o.styled.style.empty())
      files.push_back((dir / fs::path(o.styled.style).stem() / (m.name + "." + o.styled.format)).string());
  }
  return files;
}

void writeReport(const CompareOptions& o, const MethodInput& input, const std::vector<MethodRow>& rows,
                 const ReportContext& context, const std::optional<PreparedStyle>& style) {
  const fs::path dir(o.output);
  writeFileAtomically((dir / "results.csv").string(), resultsCsv(rows));
  writeFileAtomically((dir / "results.json").string(), resultsJson(rows, context));
  PlotOptions plot;
  plot.title = "Error against run time: " + fs::path(o.input).filename().string() + " (" +
               std::to_string(input.darkness.cols) + "x" + std::to_string(input.darkness.rows) + ", eye sigma " +
               reportNumber(o.sigma) + " px, median of " + std::to_string(o.runs) + " runs)";
  writeErrorPlot(rows, plot, (dir / "error-vs-time.png").string());
  writeRenderings(rows, o.output);
  writeContactSheet(input.darkness, rows, (dir / "side-by-side.png").string());
  writeStyledRenderings(rows, input, o.styled, style, o.output);
}

void runCompare(const CompareOptions& o) {
  if (o.output.empty()) throw UserError("compare needs an output folder: -o FOLDER");
  const std::optional<PreparedStyle> style = checkStyledRenderings(o.styled);  // its preset read once
  CompareSettings settings;
  CorrectionTable table;
  const Selection selection = chooseMethods(o, settings, table);
  refuseOverwritingInputs(reportFiles(o, selection.methods), {o.input, o.kernelPath, o.lutPath, o.styled.style});
  MethodInput input = loadMethodInput(o.input, o.filters);
  input.points = stipplePointCount(input.darkness, o.points);
  OutputGroup outputs;  // the report appears whole or not at all, with the folders it made
  createOutputFolder(o.output);
  RunSettings run{o.runs, o.sigma, input.points, !o.noToneCurve};
  ReportContext context{o.input, input.darkness.cols, input.darkness.rows, run, selection.notes};
  for (const std::string& note : selection.notes)
    if (!o.quiet) std::cerr << "stipple: note: " << note << '\n';
  const auto progress = [&](const std::string& name) {
    if (!o.quiet) std::cerr << "stipple: running " << name << '\n';
  };
  const std::vector<MethodRow> rows = runComparison(input, selection.methods, run, progress);
  writeReport(o, input, rows, context, style);
  // A colour image also gets the colour methods, measured in colour (docs/compare.md).
  const ColourInput colour = loadColourInput(o.input, o.filters, o.points);
  std::vector<ColourRow> colourRows;
  if (!colour.light.empty()) {
    progress("the colour methods");
    colourRows = runColourComparison(colour, o.sigma, o.runs);
    writeFileAtomically((fs::path(o.output) / "colour-results.csv").string(), colourResultsCsv(colourRows));
  }
  outputs.commitAll();
  std::cout << resultsTable(rows);
  if (!colourRows.empty()) std::cout << '\n' << colourResultsTable(colourRows);
}

}  // namespace

// The options of `stipple compare`, declared once: registered, shown by --help and
// docs/options.md, and read by compareOptions().
std::vector<Param> compareOptionParams() {
  const StyledRenderings styled;
  return {
      textParam("input", "Image to compare the methods on").byPosition().mandatory().mustExist(),
      textParam("output", "Folder for results.csv/json, error-vs-time.png, <method>.png, side-by-side.png")
          .spelled({"-o", "--output"}).mandatory(),
      listParam("methods", "Comma-separated method names (default: all; see 'stipple list')")
          .splitAtCommas().spelled({"--methods"}),
      integerParam("runs", "Timed runs per method (the median is reported)", 5, 1, 1000).spelled({"--runs"}),
      numberParam("sigma", "Eye filter: Gaussian sigma in pixels", 1.5, 0.1, 50).spelled({"--sigma"}),
      integerParam("points", "Dots of the stippling methods (default: dots of radius 1.5 px)", 0, 1, 10'000'000)
          .spelled({"-n", "--points"}).notSet().logarithmic(),
      listParam("filter", "Importance filter NAME[=ARGS], repeatable, as for the main command").spelled({"--filter"}),
      textParam("kernel", "One more error diffusion from a JSON kernel file").mustExist().spelled({"--kernel"}),
      textParam("lut", "Correction table for the penrose-table method (default: the built-in one)").spelled({"--lut"}),
      flagParam("serpentine", "Error diffusion scans rows alternately left and right").spelled({"--serpentine"}),
      flagParam("lloyd-from-random", "Start Lloyd from white noise instead of Penrose").spelled({"--lloyd-from-random"}),
      flagParam("no-tone-curve", "Skip the constant-patch tone reproduction test").spelled({"--no-tone-curve"}),
      textParam("style", "Also draw every method's output in this drawing style (a name or preset FILE.txt, see "
                "'stipple list'): <folder>/<style>/<method>.png, a raster halftone as one mark per ink pixel")
          .spelled({"--style"}),
      listParam("style-opt", "Option KEY=VALUE of --style, repeatable").spelled({"--style-opt"}),
      choiceParam("style-format", "Format of the styled drawings", {"png", "svg", "pdf"}, styled.format)
          .spelled({"--style-format"}),
      integerParam("style-zoom", "Output pixels per input pixel of the styled drawings", styled.zoom, 1, 16)
          .spelled({"--style-zoom"}),
      flagParam("quiet", "No progress on stderr").spelled({"-q", "--quiet"}),
      pixelLimitParam(),
  };
}

namespace {

CompareOptions compareOptions(const ParamValues& v) {
  CompareOptions o;
  o.input = v.text("input");
  o.output = v.text("output");
  o.methods = v.list("methods");
  o.filters = v.list("filter");
  o.runs = v.integer("runs");
  o.sigma = v.number("sigma");
  o.points = static_cast<size_t>(v.number("points"));
  o.kernelPath = v.text("kernel");
  o.lutPath = v.text("lut");
  o.serpentine = v.flag("serpentine");
  o.lloydFromRandom = v.flag("lloyd-from-random");
  o.noToneCurve = v.flag("no-tone-curve");
  o.quiet = v.flag("quiet");
  o.styled = {v.text("style"), v.list("style-opt"), v.text("style-format"), v.integer("style-zoom")};
  if (v.given("max-megapixels")) setPixelLimit(v.number("max-megapixels") * 1e6);
  return o;
}

}  // namespace

void registerCompareCommand(CLI::App& app) {
  auto values = std::make_shared<ParamValues>(compareOptionParams(), "compare", "option");
  CLI::App* cmd = app.add_subcommand("compare", kCompareSummary);
  addParamOptions(*cmd, *values);
  cmd->callback([values] {
    const CompareOptions options = compareOptions(*values);
    try {
      runCompare(options);
    } catch (const std::exception& e) {  // the report's temporaries and folders are gone with it
      if (auto line = memoryFailureLine(e, options.input, MemoryAdvice::Compare)) throw UserError(*line);
      throw;
    }
  });
}

}  // namespace stipple
