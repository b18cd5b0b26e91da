#include "cli/app.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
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
#include "core/parallel_for.hpp"
#include "cli/option_checks.hpp"
#include "cli/lights_command.hpp"
#include "cli/preview_command.hpp"
#include "cli/list_command.hpp"
#include "cli/lut_command.hpp"
#include "cli/merge_command.hpp"
#include "cli/stream_options.hpp"
#include "io/image_input.hpp"
#include "pipeline/stipple_job.hpp"
#include "pipeline/streamed_job.hpp"
#include "render/drawing.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/units.hpp"

namespace stipple {

namespace fs = std::filesystem;

namespace {

struct CommandLine {
  std::vector<std::string> inputs;
  std::string output;
  std::string format = "svg";
  std::optional<size_t> points;
  std::optional<double> magnitude;
  unsigned threads = 0;
  bool quiet = false;
  int verbosity = 0;
  std::vector<std::string> filters;
  bool invert = false;
  std::optional<double> gamma;
  std::string colorMode = "luminance";
  std::string tone = "linear";
  std::string inputTransfer = "auto";
  std::string width, height, page, margin;
  double dpi = 96;
  int pngLevel = OutputOptions{}.pngLevel;
  std::string style = "dots";
  std::vector<std::string> styleOptions;
  bool plotter = false;
  CorrectionTableChoice table;
  int relax = kDefaultRelaxIterations;
  double relaxStep = kDefaultRelaxStep;
  std::string saveImportance;
  bool recursive = false;
  std::string shard;
  bool skipExisting = false;
  StreamOptions stream;
  std::string tile;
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
         openImageIoBuiltVersion() + " (built against; opened for the first image)\nCairo " + cairo_version_string();
}

void addOptions(CLI::App& app, CommandLine& c) {
  app.set_version_flag("--version", versionText, "Print the version of stipple and of its libraries");
  app.add_option("inputs", c.inputs, "Images to stipple (PNG, JPEG, TIFF, EXR, HDR, ...), or folders of them");
  app.add_option("-o,--output", c.output, "Output file (.svg .pdf .png .csv), a folder, or - for SVG on stdout")
      ->group("Output");
  app.add_option("--format", c.format, "Format of files written into an output folder")
      ->check(CLI::IsMember({"svg", "pdf", "png", "csv"}))
      ->group("Output");
  auto* n = app.add_option("-n,--points", c.points, "Exactly this many points (default 20000)")
                ->check(CLI::Range(static_cast<size_t>(0), kMaxPoints))
                ->group("Points");
  app.add_option("-m,--magnitude", c.magnitude, "Instead of -n: keep every point whose F-code value < m * importance")
      ->check(numberWithin(0, 1e300))->excludes(n)
      ->group("Points");
  app.add_option("--filter", c.filters, "Importance filter NAME[=ARGS], repeatable, applied in order; 'none' = raw darkness")
      ->group("Importance");
  app.add_flag("--invert", c.invert, "White dots on black (shortcut for the invert filter, applied last)")
      ->group("Importance");
  app.add_option("--gamma", c.gamma, "Shortcut for --filter gamma=G (applied after the --filter chain)")
      ->check(numberWithin(0, 100))
      ->group("Importance");
  app.add_option("--color", c.colorMode, "luminance, rgb (cyan/magenta/yellow layers) or cmyk")
      ->check(CLI::IsMember({"luminance", "rgb", "cmyk"}))
      ->group("Importance");
  app.add_option("--tone", c.tone, "linear: darkness = 1 - linear light, as ink reflects it (default); perceptual: "
                                   "1 - the sRGB pixel value, lighter mid-tones (the StippleGen look)")
      ->check(CLI::IsMember({"linear", "perceptual"}))
      ->group("Importance");
  app.add_option("--input-transfer", c.inputTransfer,
                 "What 8/16-bit files encode: auto (the file's own tag, else sRGB), srgb, linear, or a gamma "
                 "such as 2.2; for linear scans in TIFF, which cannot say so (float files are always linear)")
      ->group("Importance");
  app.add_option("--width", c.width, "Drawing width with a unit: 200mm, 8in, 600px (height follows the image)")
      ->group("Output");
  app.add_option("--height", c.height, "Drawing height with a unit (width follows the image unless given)")
      ->group("Output");
  app.add_option("--page", c.page, "Sheet size: A2..A6, letter, legal, tabloid, NAME-landscape, or WxH with a unit "
                                   "(210x297mm); the drawing is fitted inside the margins and centred, or sized by "
                                   "--width/--height, which must then fit")
      ->group("Output");
  app.add_option("--margin", c.margin, "Blank border with a unit (default 10mm with --page, else 0; without --page "
                                       "the sheet is the drawing plus the margins)")
      ->group("Output");
  app.add_option("--dpi", c.dpi, "PNG pixels per inch, and the size of the px unit; an unsized drawing is the image's pixels at 96 dpi")
      ->check(numberWithin(1, 100000))
      ->group("Output");
  app.add_option("--png-level", c.pngLevel, "zlib level of PNG output, 0-9: 1 (default) is the fastest that "
                                            "compresses, 9 the smallest file")
      ->check(CLI::Range(0, 9))
      ->group("Output");
  app.add_option("--style", c.style, "Drawing style NAME (dots, squares, ellipses, strokes, glyph; see 'stipple list "
                                     "styles'), or a preset FILE.txt of style= and key=value lines (copy one from "
                                     "styles/presets/)")
      ->group("Drawing");
  app.add_option("--style-opt", c.styleOptions, "Style option KEY=VALUE, repeatable")
      ->group("Drawing");
  app.add_flag("--plotter", c.plotter, "Pen-plotter output: marks as paths in a short drawing order")
      ->group("Drawing");
  addCorrectionTableOptions(app, c.table);
  addPixelLimitOption(app);
  app.get_option("--lut")->group("Points");
  app.get_option("--no-lut")->group("Points");
  app.add_option("--relax", c.relax, "Iterations of fast weighted Lloyd relaxation after the table, stopping early "
                                     "once the points stop moving; 0 = none (default " +
                                         std::to_string(kDefaultRelaxIterations) + ")")
      ->check(CLI::Range(0, 1000))
      ->group("Points");
  app.add_option("--relax-step", c.relaxStep, "Step factor W of the relaxation, p += W * (centroid - p): 1 = plain "
                                              "Lloyd, up to 1.9 over-relaxes (default " +
                                                  shortNumber(kDefaultRelaxStep) + ")")
      ->check(CLI::Range(1.0, 1.9))
      ->group("Points");
  app.add_option("--save-importance", c.saveImportance, "Also write the final importance map (.exr or .png)")
      ->group("Importance");
  app.add_option("-j,--threads", c.threads, "Threads: images at once in batch runs, else bands of one image (default: cores)")
      ->group("Batch");
  app.add_flag("-r,--recursive", c.recursive, "Look for images in sub-folders of folder inputs too")
      ->group("Batch");
  app.add_option("--shard", c.shard, "K/N: process only every N-th input from the K-th (cluster array jobs)")
      ->group("Batch");
  app.add_flag("--skip-existing", c.skipExisting, "In batch runs, leave inputs whose output already exists")
      ->group("Batch");
  addStreamOptions(app, c.stream.bandRows, c.tile, c.stream.planPath);
  app.add_flag("-q,--quiet", c.quiet, "Only errors on stderr");
  app.add_flag("-v,--verbose", c.verbosity, "Report counts and timings per image on stderr");
}

StippleJob jobFrom(CommandLine& c) {
  StippleJob job;
  job.importance.filters = c.filters;
  if (c.gamma) job.importance.filters.push_back("gamma=" + shortNumber(*c.gamma));
  if (c.invert) job.importance.filters.push_back("invert");
  job.importance.colorMode = c.colorMode == "rgb" ? ColorMode::Rgb : c.colorMode == "cmyk" ? ColorMode::Cmyk
                                                                                          : ColorMode::Luminance;
  job.importance.tone = c.tone == "perceptual" ? Tone::Perceptual : Tone::Linear;
  job.importance.transfer = parseInputTransfer(c.inputTransfer);
  job.points = c.points;
  job.magnitude = c.magnitude;
  job.relaxIterations = c.relax;
  job.relaxStep = c.relaxStep;
  job.invert = c.invert;
  job.saveImportancePath = c.saveImportance;
  job.output.style = c.style;
  job.output.styleOptions = c.styleOptions;
  job.output.dpi = c.dpi;
  job.output.pngLevel = c.pngLevel;
  job.output.plotter = c.plotter;
  if (!c.width.empty()) job.output.widthMm = parseLengthMm(c.width, c.dpi);
  if (!c.height.empty()) job.output.heightMm = parseLengthMm(c.height, c.dpi);
  if (!c.page.empty()) job.output.page = parsePageSize(c.page, c.dpi);
  if (!c.margin.empty()) job.output.marginMm = parseNonNegativeLengthMm(c.margin, c.dpi);
  return job;
}

// Where each input's drawing goes: a file, stdout, or <folder>/<name>.<format>.
std::vector<std::string> outputPaths(const CommandLine& c, const std::vector<BatchItem>& items, bool batch) {
  if (!batch) return {c.output.empty() ? fs::path(items[0].input).stem().string() + "." + c.format : c.output};
  if (c.output == "-") throw UserError("-o - takes one input, not " + std::to_string(items.size()));
  if (!c.saveImportance.empty())  // every image would overwrite the one file
    throw UserError("--save-importance takes one input, not " + std::to_string(items.size()));
  if (!c.output.empty() && !fs::is_directory(c.output) && c.output.back() != '/' && isSupportedOutput(c.output))
    throw UserError("-o " + c.output + " names one file, but a batch run (" + std::to_string(items.size()) +
                    " inputs) writes one drawing per input into a folder: give -o FOLDER/ --format " +
                    fs::path(c.output).extension().string().substr(1));
  const fs::path dir = c.output.empty() ? fs::path(".") : fs::path(c.output);
  std::vector<std::string> paths;
  for (const BatchItem& item : items) paths.push_back((dir / fs::path(item.relativeName).replace_extension(c.format)).string());
  return paths;
}

// Files the run reads besides the images: a table, a style preset, a glyph's SVG or font.
std::vector<std::string> otherInputs(const CommandLine& c) {
  std::vector<std::string> files{c.table.spec, c.style};
  for (const std::string& option : c.styleOptions)
    if (const size_t eq = option.find('='); eq != std::string::npos) files.push_back(option.substr(eq + 1));
  return files;
}

// Every file written (drawings, importance maps) against every file read, before any work.
void checkOutputs(const CommandLine& c, const StippleJob& job, const std::vector<BatchItem>& items,
                  const std::vector<std::string>& outputs) {
  std::vector<std::string> inputs = otherInputs(c), written;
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
int runStreamed(CommandLine& c, StippleJob& job) {
  if (c.inputs.size() != 1 || fs::is_directory(c.inputs[0]) || !c.shard.empty())
    throw UserError("--band-rows and --tile take one image (for folders use --shard)");
  if (c.stream.bandRows <= 0) throw UserError("--tile needs --band-rows R: the tiles are made of whole bands");
  if (!c.tile.empty()) c.stream.tile = parseTile(c.tile);
  const std::string output = outputPaths(c, expandInputs(c.inputs, false), false).front();
  if (c.skipExisting && fs::exists(output)) return 0;
  refuseOverwritingInputs({output}, {c.inputs[0]});
  job.samplerThreads = c.threads ? c.threads : defaultThreadCount();
  const StippleReport r = runStreamedJob(c.inputs[0], output, job, c.stream);
  if (!c.quiet)
    for (const std::string& w : r.warnings) std::cerr << "stipple: warning: " << w << '\n';
  if (!c.quiet && c.verbosity > 0)
    for (const std::string& note : r.notes) std::cerr << "stipple: " << note << '\n';
  reportJob(c.inputs[0], output, r, c.quiet ? 0 : c.verbosity);
  return 0;
}

int runStipple(CommandLine& c) {
  if (c.inputs.empty()) throw UserError("no input image given (try 'stipple --help')");
  StippleJob job = jobFrom(c);
  job.correction = resolveCorrectionTable(c.table);
  if (c.stream.bandRows > 0 || !c.tile.empty()) return runStreamed(c, job);
  const bool batch = c.inputs.size() > 1 || fs::is_directory(c.inputs[0]) || !c.shard.empty() ||
                     (!c.output.empty() && (fs::is_directory(c.output) || c.output.back() == '/'));
  std::vector<BatchItem> items = expandInputs(c.inputs, c.recursive);
  if (!c.shard.empty()) items = selectShard(items, c.shard);
  const std::vector<std::string> outputs = outputPaths(c, items, batch);
  checkOutputs(c, job, items, outputs);
  checkOutput(outputs.front(), job.output);  // one format for all: refused once, before any work
  const PreparedStyle style(job.output);     // and one style: its preset and glyph read once
  if (batch) createOutputFolders(outputs);  // only once the run is known to go ahead
  const unsigned requested = c.threads ? c.threads : defaultThreadCount();
  // Images in parallel in batch runs; bands of one image's sampling otherwise.
  const unsigned threads = std::max(1u, std::min<unsigned>(requested, static_cast<unsigned>(items.size())));
  job.samplerThreads = batch ? 1 : requested;
  const bool progress = !c.quiet && batch && isatty(STDERR_FILENO);
  std::atomic<size_t> done{0}, failed{0}, skipped{0};
  std::mutex stderrLock;
  parallelFor(items.size(), threads, [&](size_t i) {
    std::error_code ec;  // a path that cannot be looked at (a link loop) is not skipped: the job reports it
    if (c.skipExisting && batch && fs::exists(outputs[i], ec)) {
      ++skipped;
    } else {
      try {
        const StippleReport r = runStippleJob(items[i].input, outputs[i], job, style);
        std::lock_guard lock(stderrLock);
        if (!c.quiet)
          for (const std::string& w : r.warnings) std::cerr << "stipple: warning: " << w << '\n';
        if (!c.quiet)
          for (const std::string& note : r.notes) std::cerr << "stipple: " << note << '\n';
        reportJob(items[i].input, outputs[i], r, c.quiet ? 0 : c.verbosity);
      } catch (const std::exception& e) {
        ++failed;
        std::lock_guard lock(stderrLock);
        std::cerr << (progress ? "\r" : "") << "stipple: " << messageLine(e.what(), {items[i].input, outputs[i]})
                  << '\n';
      }
    }
    ++done;
    if (progress) {
      std::lock_guard lock(stderrLock);
      std::cerr << "\r[" << done << "/" << items.size() << "] " << items[i].relativeName << "\033[K" << std::flush;
    }
  });
  if (progress) std::cerr << '\n';
  if (batch && !c.quiet && (c.verbosity > 0 || failed || skipped))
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
  parsed.inputs = c.inputs;
  parsed.output = c.output;
  parsed.threads = c.threads;
  parsed.batchOptions = c.recursive || !c.shard.empty() || c.skipExisting;
  parsed.job = jobFrom(c);
  parsed.table = std::move(c.table);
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
    std::cerr << "stipple: " << commandLineMessage(e, arguments) << '\n';
    return 1;
  }
}

}  // namespace stipple
