#include "cli/app.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <OpenImageIO/oiioversion.h>
#include <cairo.h>
#include <opencv2/core/utility.hpp>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include "cli/batch.hpp"
#include "cli/compare_command.hpp"
#include "cli/option_checks.hpp"
#include "cli/lights_command.hpp"
#include "cli/list_command.hpp"
#include "cli/lut_command.hpp"
#include "cli/main_options.hpp"
#include "cli/memory_failure.hpp"
#include "cli/merge_command.hpp"
#include "cli/preview_command.hpp"
#include "core/parallel_for.hpp"
#include "io/image_input.hpp"
#include "params/param_cli.hpp"
#include "pipeline/stipple_job.hpp"
#include "pipeline/streamed_job.hpp"
#include "render/drawing.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/units.hpp"

namespace stipple {

namespace fs = std::filesystem;

namespace {

// The command line as parsed: the images, and every declared option's value.
struct CommandLine {
  std::vector<std::string> inputs;
  ParamValues options{mainOptionParams(), "stipple", "option"};
};

const char* kExamples = R"(
Examples:
  stipple photo.png -o out.svg                 20000 dots, drawn at 96 dpi
  stipple photo.jpg -n 5000 -o out.pdf --width 200mm
  stipple photo.png --relax 20 -o out.svg      more relaxation: closer to Lloyd, slower
  stipple photo.jpg -o a4.pdf --page A4        fitted and centred inside 10 mm margins
  stipple scan.tif --gamma 1.8 --filter unsharp=2 -o out.png --dpi 300
  stipple photos/*.jpg -o prints/ --format pdf -j 2
  stipple photo.png -o points.csv              x,y,radius of every dot
  stipple list                                 every filter and style, with parameters
  stipple lights sky.exr -n 300 -o lights.json the paper's environment-map case study
  stipple lut build -o table.txt               learn the relaxation table
)";

// The libraries as they run (the shared objects loaded, not the headers built against),
// except OpenImageIO: its module is opened on the first image only (io/image_codec.hpp),
// and opening it here would cost --version the start-up it saves.
std::string versionText() {
  return std::string("stipple ") + STIPPLE_VERSION + "\nOpenCV " + cv::getVersionString() + "\nOpenImageIO " +
         OIIO_VERSION_STRING + " (built against; opened for the first image)\nCairo " + cairo_version_string();
}

void addOptions(CLI::App& app, CommandLine& c) {
  app.set_version_flag("--version", versionText, "Print the version of stipple and of its libraries");
  addParamOption(app, mainInputsParam(), [&c](const std::string& input) { c.inputs.push_back(input); });
  addParamOptions(app, c.options);
  addPixelLimitOption(app);
}

ColorMode colorMode(const std::string& name) {
  return name == "rgb" ? ColorMode::Rgb : name == "cmyk" ? ColorMode::Cmyk : ColorMode::Luminance;
}

StippleJob jobFrom(const ParamValues& o) {
  StippleJob job;
  job.importance.filters = o.list("filter");
  if (o.given("gamma")) job.importance.filters.push_back("gamma=" + shortNumber(o.number("gamma")));
  if (o.flag("invert")) job.importance.filters.push_back("invert");
  job.importance.colorMode = colorMode(o.text("color"));
  job.importance.tone = o.text("tone") == "perceptual" ? Tone::Perceptual : Tone::Linear;
  job.importance.transfer = parseInputTransfer(o.text("input-transfer"));
  if (o.given("points")) job.points = static_cast<size_t>(o.number("points"));
  if (o.given("magnitude")) job.magnitude = o.number("magnitude");
  if (o.given("relax")) relaxExactly(job, o.integer("relax"));  // else the default, with its extra iteration
  job.relaxStep = o.number("relax-step");
  job.invert = o.flag("invert");
  job.saveImportancePath = o.text("save-importance");
  job.output.style = o.text("style");
  job.output.styleOptions = o.list("style-opt");
  job.output.dpi = o.number("dpi");
  job.output.pngLevel = o.integer("png-level");
  job.output.plotter = o.flag("plotter");
  if (o.given("width")) job.output.widthMm = parseLengthMm(o.text("width"), job.output.dpi);
  if (o.given("height")) job.output.heightMm = parseLengthMm(o.text("height"), job.output.dpi);
  if (o.given("page")) job.output.page = parsePageSize(o.text("page"), job.output.dpi);
  if (o.given("margin")) job.output.marginMm = parseNonNegativeLengthMm(o.text("margin"), job.output.dpi);
  return job;
}

// Where each input's drawing goes: a file, stdout, or <folder>/<name>.<format>.
std::vector<std::string> outputPaths(const ParamValues& o, const std::vector<BatchItem>& items, bool batch) {
  const std::string& output = o.text("output");
  const std::string& format = o.text("format");
  if (!batch) return {output.empty() ? fs::path(items[0].input).stem().string() + "." + format : output};
  if (output == "-") throw UserError("-o - takes one input, not " + std::to_string(items.size()));
  if (o.given("save-importance"))  // every image would overwrite the one file
    throw UserError("--save-importance takes one input, not " + std::to_string(items.size()));
  if (!output.empty() && !fs::is_directory(output) && output.back() != '/' && isSupportedOutput(output))
    throw UserError("-o " + output + " names one file, but a batch run (" + std::to_string(items.size()) +
                    " inputs) writes one drawing per input into a folder: give -o FOLDER/ --format " +
                    fs::path(output).extension().string().substr(1));
  const fs::path dir = output.empty() ? fs::path(".") : fs::path(output);
  std::vector<std::string> paths;
  for (const BatchItem& item : items) paths.push_back((dir / fs::path(item.relativeName).replace_extension(format)).string());
  return paths;
}

// Files the run reads besides the images: a table, a style preset, a glyph's SVG or font.
std::vector<std::string> otherInputs(const ParamValues& o) {
  std::vector<std::string> files{o.text("lut"), o.text("style")};
  for (const std::string& option : o.list("style-opt"))
    if (const size_t eq = option.find('='); eq != std::string::npos) files.push_back(option.substr(eq + 1));
  return files;
}

// Every file written (drawings, importance maps) against every file read, before any work.
void checkOutputs(const ParamValues& o, const StippleJob& job, const std::vector<BatchItem>& items,
                  const std::vector<std::string>& outputs) {
  std::vector<std::string> inputs = otherInputs(o), written;
  for (size_t i = 0; i < items.size(); ++i) {
    inputs.push_back(items[i].input);
    for (const std::string& path : jobOutputs(outputs[i], job)) written.push_back(path);
  }
  refuseOverwritingInputs(written, inputs);
}

void createOutputFolders(const std::vector<std::string>& outputs) {
  for (const std::string& out : outputs) {
    const fs::path parent = fs::path(out).parent_path();
    if (!parent.empty()) createOutputFolder(parent);
  }
}

void reportJob(const std::string& input, const std::string& output, const StippleReport& r, int verbosity) {
  if (verbosity <= 0) return;
  std::cerr << input << " -> " << output << ": " << r.points << " points (magnitude " << r.magnitude << "; "
            << describeRelaxationLosses(r) << "); load " << r.loadSeconds * 1e3 << " ms (peak memory "
            << std::lround(r.loadPeakMegabytes) << " MB), sample "
            << r.sampleSeconds * 1e3 << " ms (relax " << r.relaxSeconds * 1e3 << " ms, " << r.relaxIterationsRun
            << " iterations), draw " << r.drawSeconds * 1e3 << " ms\n";
  if (r.importanceSteps.empty()) return;
  std::cerr << "  importance:";  // what ran, so a user sees that nothing else did
  for (size_t i = 0; i < r.importanceSteps.size(); ++i) std::cerr << (i ? ", then " : " ") << r.importanceSteps[i];
  std::cerr << "\n";
}

// One image band by band (--band-rows, --tile: pipeline/streamed_job.hpp).
int runStreamed(const CommandLine& c, StippleJob& job) {
  const ParamValues& o = c.options;
  if (c.inputs.size() != 1 || fs::is_directory(c.inputs[0]) || o.given("shard"))
    throw UserError("--band-rows and --tile take one image (for folders use --shard)");
  if (!o.given("band-rows")) throw UserError("--tile needs --band-rows R: the tiles are made of whole bands");
  StreamOptions stream;
  stream.bandRows = o.integer("band-rows");
  stream.planPath = o.text("stream-plan");
  if (o.given("tile")) stream.tile = parseTile(o.text("tile"));
  const std::string output = outputPaths(o, expandInputs(c.inputs, false), false).front();
  if (o.flag("skip-existing") && fs::exists(output)) return 0;
  refuseOverwritingInputs({output}, {c.inputs[0]});
  job.samplerThreads = o.integer("threads") ? o.integer("threads") : defaultThreadCount();
  const StippleReport r = [&] {
    try {
      return runStreamedJob(c.inputs[0], output, job, stream);
    } catch (const std::exception& e) {  // the output's temporary is gone with the job
      if (auto line = memoryFailureLine(e, c.inputs[0], MemoryAdvice::Streamed)) throw UserError(*line);
      throw;
    }
  }();
  const bool quiet = o.flag("quiet");
  const int verbosity = o.integer("verbose");
  if (!quiet)
    for (const std::string& w : r.warnings) std::cerr << "stipple: warning: " << w << '\n';
  if (!quiet && verbosity > 0)
    for (const std::string& note : r.notes) std::cerr << "stipple: " << note << '\n';
  reportJob(c.inputs[0], output, r, quiet ? 0 : verbosity);
  return 0;
}

int runStipple(const CommandLine& c) {
  if (c.inputs.empty()) throw UserError("no input image given (try 'stipple --help')");
  const ParamValues& o = c.options;
  StippleJob job = jobFrom(o);
  CorrectionTableChoice table{o.text("lut"), o.flag("no-lut"), {}};
  job.correction = resolveCorrectionTable(table);
  if (o.given("band-rows") || o.given("tile")) return runStreamed(c, job);
  const std::string& output = o.text("output");
  const bool batch = c.inputs.size() > 1 || fs::is_directory(c.inputs[0]) || o.given("shard") ||
                     (!output.empty() && (fs::is_directory(output) || output.back() == '/'));
  std::vector<BatchItem> items = expandInputs(c.inputs, o.flag("recursive"));
  if (o.given("shard")) items = selectShard(items, o.text("shard"));
  const std::vector<std::string> outputs = outputPaths(o, items, batch);
  checkOutputs(o, job, items, outputs);
  checkOutput(outputs.front(), job.output);  // one format for all: refused once, before any work
  const PreparedStyle style(job.output);     // and one style: its preset and glyph read once
  if (batch) createOutputFolders(outputs);  // only once the run is known to go ahead
  const unsigned requested = o.integer("threads") ? o.integer("threads") : defaultThreadCount();
  const bool quiet = o.flag("quiet"), skipExisting = o.flag("skip-existing");
  const int verbosity = o.integer("verbose");
  // Images in parallel in batch runs; bands of one image's sampling otherwise.
  const unsigned threads = std::max(1u, std::min<unsigned>(requested, static_cast<unsigned>(items.size())));
  job.samplerThreads = batch ? 1 : requested;
  const bool progress = !quiet && batch && isatty(STDERR_FILENO);
  std::atomic<size_t> done{0}, failed{0}, skipped{0};
  std::mutex stderrLock;
  parallelFor(items.size(), threads, [&](size_t i) {
    std::error_code ec;  // a path that cannot be looked at (a link loop) is not skipped: the job reports it
    if (skipExisting && batch && fs::exists(outputs[i], ec)) {
      ++skipped;
    } else {
      try {
        const StippleReport r = runStippleJob(items[i].input, outputs[i], job, style);
        std::lock_guard lock(stderrLock);
        if (!quiet)
          for (const std::string& w : r.warnings) std::cerr << "stipple: warning: " << w << '\n';
        if (!quiet)
          for (const std::string& note : r.notes) std::cerr << "stipple: " << note << '\n';
        reportJob(items[i].input, outputs[i], r, quiet ? 0 : verbosity);
      } catch (const std::exception& e) {
        ++failed;
        std::lock_guard lock(stderrLock);
        const std::optional<std::string> memory =
            memoryFailureLine(e, items[i].input, batch ? MemoryAdvice::Batch : MemoryAdvice::WholeImage);
        std::cerr << (progress ? "\r" : "") << "stipple: "
                  << messageLine(memory ? *memory : e.what(), {items[i].input, outputs[i]}) << '\n';
      }
    }
    ++done;
    if (progress) {
      std::lock_guard lock(stderrLock);
      std::cerr << "\r[" << done << "/" << items.size() << "] " << items[i].relativeName << "\033[K" << std::flush;
    }
  });
  if (progress) std::cerr << '\n';
  if (batch && !quiet && (verbosity > 0 || failed || skipped))
    std::cerr << "stipple: " << items.size() - failed - skipped << " written, " << skipped << " skipped, " << failed
              << " failed\n";
  return failed ? 1 : 0;
}

}  // namespace

void parseStippleArguments(const std::vector<std::string>& arguments, StippleArguments& parsed) {
  CLI::App app;
  CommandLine c;
  addOptions(app, c);
  requireFiniteNumbers(app);
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());  // CLI11 takes them last first
  app.parse(reversed);
  const ParamValues& o = c.options;
  parsed.inputs = c.inputs;
  parsed.output = o.text("output");
  parsed.threads = static_cast<unsigned>(o.integer("threads"));
  parsed.batchOptions = o.flag("recursive") || o.given("shard") || o.flag("skip-existing");
  parsed.job = jobFrom(o);
  parsed.table = CorrectionTableChoice{o.text("lut"), o.flag("no-lut"), {}};
  parsed.job.correction = resolveCorrectionTable(parsed.table);
}

std::string commandLineMessage(const std::exception& error, const std::vector<std::string>& arguments) {
  const std::string line = messageLine(error.what(), arguments);
  return dynamic_cast<const CLI::ParseError*>(&error) ? line + " (see 'stipple --help')" : line;
}

int runCommandLine(int argc, char** argv) {
  CLI::App app{"stipple: blue-noise stippling of images by Penrose-tiling importance sampling\n"
               "(Ostromoukhov, Donohue and Jodoin, SIGGRAPH 2004), drawn to SVG, PDF or PNG."};
  CommandLine c;
  addOptions(app, c);
  registerLightsCommand(app);
  registerListCommand(app);
  registerCompareCommand(app);
  registerLutCommand(app);
  registerPreviewCommand(app);
  registerMergeCommand(app);
  app.footer(kExamples);  // after the subcommands, which would inherit it
  requireFiniteNumbers(app);
  const std::vector<std::string> arguments(argv + 1, argv + argc);  // file names escaped in messages
  try {
    app.parse(argc, argv);
    if (!app.get_subcommands().empty()) return 0;  // a subcommand ran in its callback
    return runStipple(c);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    if (dynamic_cast<const CLI::RuntimeError*>(&e)) return e.get_exit_code();  // a subcommand already said why
    std::cerr << "stipple: " << commandLineMessage(e, arguments) << '\n';
    return e.get_exit_code();
  } catch (const std::exception& e) {
    // Out of memory outside an image's job (the table, the style, a subcommand's setup).
    if (isOutOfMemory(e)) {
      const std::string line = c.inputs.size() == 1 ? outOfMemoryLine(c.inputs[0], MemoryAdvice::WholeImage)
                                                    : "not enough memory for this run";
      std::cerr << "stipple: " << messageLine(line, arguments) << '\n';
      return 1;
    }
    std::cerr << "stipple: " << commandLineMessage(e, arguments) << '\n';
    return 1;
  }
}

}  // namespace stipple
