#include "cli/preview_session.hpp"

#include <stdlib.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>

#include "cli/app.hpp"
#include "io/image_input.hpp"
#include "io/image_output.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/pixel_limit.hpp"
#include "util/read_file.hpp"

namespace stipple {

namespace fs = std::filesystem;

namespace {

constexpr int kInputPreviewSide = 1024;
constexpr size_t kMaxAnswerBytes = size_t{2} << 30;

fs::path privateFolder() {
  std::string pattern = (fs::temp_directory_path() / "stipple-preview-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw UserError(withReason("cannot create the preview's folder in /tmp", errno));
  return pattern;
}

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
  if (from.empty() || from == to) return;
  for (size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) text.replace(at, from.size(), to);
}

// The upload's own name, as a file name in the preview's folder: no folders, no
// control or shell characters (the command line box shows it).
std::string safeFileName(const std::string& name) {
  std::string base = fs::path(name).filename().string();
  for (char& ch : base)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '_') ch = '_';
  if (base.empty() || base == "." || base == "..") base = "upload";
  return base;
}

// The image as the page shows it beside the drawing: sRGB, 8 bits, at most
// kInputPreviewSide pixels a side.
std::string inputPng(const fs::path& image, const fs::path& folder) {
  LinearImage input = readLinearImage(image.string());
  cv::Mat pixels = input.pixels;
  const int side = std::max(pixels.cols, pixels.rows);
  if (side > kInputPreviewSide) {
    const double scale = double(kInputPreviewSide) / side;
    cv::resize(pixels, pixels, cv::Size(), scale, scale, cv::INTER_AREA);
  }
  std::vector<unsigned char> bytes(pixels.total() * pixels.channels());
  const cv::Mat flat = pixels.reshape(1, 1);
  for (size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<unsigned char>(std::lround(255 * linearToSrgb(std::clamp(flat.at<float>(int(i)), 0.f, 1.f))));
  ImageToWrite out;
  out.width = pixels.cols;
  out.height = pixels.rows;
  out.channels = pixels.channels();
  out.pixels = bytes.data();
  const fs::path path = folder / "input.png";
  writeImageFile(path.string(), "png", out);
  std::string png = readSmallFile(path.string(), "the input picture", kMaxAnswerBytes);
  fs::remove(path);
  return png;
}

const char* contentType(const std::string& format) {
  if (format == "svg") return "image/svg+xml";
  if (format == "pdf") return "application/pdf";
  if (format == "csv") return "text/csv";
  return "image/png";
}

PreviewResult failure(int status, std::string message) {
  PreviewResult r;
  r.status = status;
  r.error = std::move(message);
  return r;
}

// The checks the preview adds to the command line's: it draws only its own image, and
// its answers are the files (no -o, no batch).
void checkPreviewArguments(const StippleArguments& parsed, const std::string& imageName) {
  if (parsed.inputs.size() != 1 || parsed.inputs[0] != imageName)
    throw UserError("the preview draws " + imageName + ": give it as the one input");
  if (!parsed.output.empty()) throw UserError("-o is what the preview's export buttons choose: leave it out");
  if (!parsed.job.saveImportancePath.empty())
    throw UserError("--save-importance is the preview's importance view: leave it out");
  if (parsed.batchOptions) throw UserError("-r, --shard and --skip-existing are for batch runs, not the preview");
}

std::string reportJson(const StippleReport& r, double readSeconds, bool draft, const PreviewReuse& reuse) {
  return nlohmann::json{{"points", r.points},
                        {"draft", draft},
                        {"kept", {{"maps", reuse.maps}, {"points", reuse.points}, {"style", reuse.style}}},
                        {"load_ms", r.loadSeconds * 1e3},
                        {"sample_ms", (r.sampleSeconds - r.relaxSeconds) * 1e3},
                        {"relax_ms", r.relaxSeconds * 1e3},
                        {"relax_iterations", r.relaxIterationsRun},
                        {"draw_ms", r.drawSeconds * 1e3},
                        {"read_ms", readSeconds * 1e3},
                        {"warnings", r.warnings},
                        {"notes", r.notes}}
      .dump(-1, ' ', true);
}

}  // namespace

PreviewSession::PreviewSession(const std::string& image)
    : folder_(privateFolder()), image_{image, image}, pixelLimit_(pixelLimit()) {
  try {
    inputPng_ = inputPng(image_.path, folder_);
  } catch (...) {
    fs::remove_all(folder_);
    throw;
  }
}

PreviewSession::~PreviewSession() {
  std::error_code ignored;
  fs::remove_all(folder_, ignored);
}

std::string PreviewSession::imageName() {
  std::lock_guard guard(lock_);
  return image_.name;
}

std::string PreviewSession::userMessage(const std::exception& error, const std::vector<std::string>& arguments) const {
  std::string line = "stipple: " + commandLineMessage(error, arguments);
  replaceAll(line, image_.path.string(), image_.name);
  replaceAll(line, folder_.string() + "/", "");
  return line;
}

PreviewResult PreviewSession::render(const std::vector<std::string>& argv, const std::string& format,
                                     uint64_t requestId, bool draft) {
  const auto superseded = [&] { return failure(409, "superseded by a newer request"); };
  {
    std::lock_guard guard(latestLock_);
    if (requestId < latestRequest_) return superseded();
    latestRequest_ = requestId;
  }
  std::lock_guard guard(lock_);
  {
    std::lock_guard latest(latestLock_);
    if (requestId < latestRequest_) return superseded();  // a newer one came while this waited
  }
  return run(argv, format, draft ? Mode::Draft : Mode::Full);
}

PreviewResult PreviewSession::exportFile(const std::vector<std::string>& argv, const std::string& format) {
  if (format == "importance") return failure(400, "stipple: the importance map is saved with --save-importance");
  std::lock_guard guard(lock_);
  return run(argv, format, Mode::Export);
}

// An export runs the command line's own runStippleJob; a shown picture the same stages
// through the pipeline's cache (its output is the same, PreviewServerTest checks it).
PreviewResult PreviewSession::run(const std::vector<std::string>& argv, const std::string& format, Mode mode) {
  const std::vector<std::string> arguments(argv.begin() + (argv.empty() ? 0 : 1), argv.end());
  try {
    if (argv.empty() || argv[0] != "stipple") throw UserError("the command must start with 'stipple'");
    const bool importance = format == "importance";
    if (!importance && format != "svg" && format != "png" && format != "pdf" && format != "csv")
      throw UserError("unknown format '" + format + "': want svg, png, pdf, csv or importance");
    setPixelLimit(pixelLimit_);  // a --max-megapixels of an earlier request does not stay
    StippleArguments parsed;
    parseStippleArguments(arguments, parsed);
    checkPreviewArguments(parsed, image_.name);
    parsed.job.samplerThreads = parsed.threads ? parsed.threads : defaultThreadCount();
    if (mode == Mode::Draft) {
      parsed.job.relaxIterations = 0;
      parsed.job.output.pngLevel = 0;   // stored: zlib's time matters more than loopback's
    }
    const fs::path answer = folder_ / (importance ? "importance.png" : "drawing." + format);
    const std::string input = image_.path.string();
    PreviewReuse reuse;
    const StippleReport report = mode == Mode::Export ? runStippleJob(input, answer.string(), parsed.job)
                                 : importance         ? pipeline_.saveFirstMap(input, answer.string(), parsed.job, &reuse)
                                                      : pipeline_.draw(input, answer.string(), parsed.job, &reuse);
    const auto start = std::chrono::steady_clock::now();
    PreviewResult result;
    result.body = readSmallFile(answer.string(), "the drawing", kMaxAnswerBytes);
    fs::remove(answer);
    result.contentType = contentType(importance ? "png" : format);
    const double readSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.reportJson = reportJson(report, readSeconds, mode == Mode::Draft, reuse);
    return result;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return failure(400, "stipple: --help and --version are not drawing settings");
    return failure(400, userMessage(e, arguments));
  } catch (const std::exception& e) {
    return failure(400, userMessage(e, arguments));
  }
}

PreviewResult PreviewSession::upload(const std::string& fileName, const std::string& bytes) {
  const std::string name = safeFileName(fileName);
  if (bytes.size() > kMaxUploadBytes)
    return failure(413, "stipple: " + name + ": larger than the preview's upload limit of " +
                            std::to_string(kMaxUploadBytes >> 20) + " MB");
  std::lock_guard guard(lock_);
  const fs::path dir = folder_ / ("upload-" + std::to_string(++uploads_));
  const PreviewImage image{name, dir / name};
  try {
    createOutputFolder(dir);
    writeFileAtomically(image.path.string(), bytes);
    std::string png = inputPng(image.path, folder_);
    if (image_.path.parent_path().parent_path() == folder_) fs::remove_all(image_.path.parent_path());
    image_ = image;
    inputPng_ = std::move(png);
    pipeline_.forget();
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    std::string line = "stipple: " + messageLine(e.what(), {name});
    replaceAll(line, image.path.string(), name);
    return failure(400, line);
  }
  PreviewResult result;
  result.contentType = "application/json";
  result.body = nlohmann::json{{"name", name}}.dump(-1, ' ', true);
  return result;
}

PreviewResult PreviewSession::inputPicture() {
  std::lock_guard guard(lock_);
  PreviewResult result;
  result.body = inputPng_;
  result.contentType = "image/png";
  return result;
}

}  // namespace stipple
