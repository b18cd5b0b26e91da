#include "cli/lights_command.hpp"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "cli/lut_command.hpp"
#include "cli/option_checks.hpp"
#include "io/image_input.hpp"
#include "io/image_output.hpp"
#include "lights/environment_lights.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "params/param_cli.hpp"

namespace stipple {

namespace {

struct LightsCommand {
  std::string input, output, format, preview;
  size_t count = 0;
  CorrectionTableChoice table;
  bool verbose = false, quiet = false;
  unsigned threads = 1;
};

// Linear RGB, with bad float values already repaired by readLinearImage's stated rule.
cv::Mat readRadiance(const std::string& path, bool quiet) {
  const LinearImage image = readLinearImage(path);
  if (!quiet)
    for (const std::string& w : image.warnings) std::cerr << "stipple: warning: " << w << '\n';
  if (image.pixels.channels() == 3) return image.pixels;
  cv::Mat rgb;
  cv::merge(std::vector<cv::Mat>{image.pixels, image.pixels, image.pixels}, rgb);
  return rgb;
}

std::string asJson(const LightsResult& r, const std::string& input) {
  nlohmann::json j;
  j["source"] = input;
  j["convention"] = "lat-long: u -> azimuth 2*pi*u/W, v -> polar angle pi*v/H from +y; "
                    "direction (sin t cos p, cos t, sin t sin p); rgb = radiance * solid angle over the light's cell";
  j["total_rgb"] = {r.totalRgb[0], r.totalRgb[1], r.totalRgb[2]};
  for (const EnvironmentLight& l : r.lights)
    j["lights"].push_back({{"direction", {l.direction.x, l.direction.y, l.direction.z}},
                           {"pixel", {l.pixel.x, l.pixel.y}},
                           {"rgb", {l.rgb[0], l.rgb[1], l.rgb[2]}},
                           {"solid_angle", l.solidAngle}});
  return j.dump(1) + "\n";
}

std::string asCsv(const LightsResult& r) {
  std::ostringstream out;
  out << std::setprecision(9) << "x,y,z,r,g,b,solid_angle\n";
  for (const EnvironmentLight& l : r.lights)
    out << l.direction.x << ',' << l.direction.y << ',' << l.direction.z << ',' << l.rgb[0] << ',' << l.rgb[1] << ','
        << l.rgb[2] << ',' << l.solidAngle << '\n';
  return out.str();
}

// pbrt-v4 scene lines: one distant light per sample, shining from its direction.
std::string asPbrt(const LightsResult& r) {
  std::ostringstream out;
  out << std::setprecision(9);
  for (const EnvironmentLight& l : r.lights)
    out << "LightSource \"distant\" \"point3 from\" [" << l.direction.x << ' ' << l.direction.y << ' '
        << l.direction.z << "] \"point3 to\" [0 0 0] \"rgb L\" [" << l.rgb[0] << ' ' << l.rgb[1] << ' ' << l.rgb[2]
        << "]\n";
  return out.str();
}

std::string formatFor(const LightsCommand& c) {
  if (!c.format.empty()) return c.format;
  const std::string ext = std::filesystem::path(c.output).extension().string();
  if (ext == ".csv") return "csv";
  if (ext == ".pbrt") return "pbrt";
  return "json";
}

// The map tone-mapped by y / (1 + y), with a ring around every light.
void writePreview(const cv::Mat& radiance, const LightsResult& r, const std::string& path) {
  cv::Mat shown;
  cv::divide(radiance, radiance + cv::Scalar::all(1.0), shown);
  shown.convertTo(shown, CV_8UC3, 255.0);
  for (const EnvironmentLight& l : r.lights)
    cv::circle(shown, cv::Point(static_cast<int>(l.pixel.x), static_cast<int>(l.pixel.y)), 3, cv::Scalar(255, 0, 0), 1,
               cv::LINE_AA);
  ImageToWrite image;
  image.width = shown.cols, image.height = shown.rows, image.channels = 3, image.pixels = shown.data;
  writeImageFile(path, "", image);
}

void run(LightsCommand& c) {
  refuseOverwritingInputs({c.output, c.preview}, {c.input, c.table.spec});
  OutputGroup outputs;  // the lights and the preview appear together or not at all
  const cv::Mat radiance = readRadiance(c.input, c.quiet);
  LightsOptions options;
  options.count = c.count;
  options.correction = resolveCorrectionTable(c.table);
  options.threads = c.threads;
  const LightsResult r = environmentLights(radiance, options);
  if (r.lights.empty()) throw UserError(c.input + ": the map is black: no lights");
  const std::string format = formatFor(c);
  writeFileAtomically(c.output, format == "csv" ? asCsv(r) : format == "pbrt" ? asPbrt(r) : asJson(r, c.input));
  if (!c.preview.empty()) writePreview(radiance, r, c.preview);
  outputs.commitAll();
  if (c.verbose)
    std::cerr << c.input << ": " << r.lights.size() << " lights from " << radiance.cols << "x" << radiance.rows
              << " in " << r.samplingSeconds * 1e3 << " ms (cells integrated in " << r.integrationSeconds * 1e3
              << " ms)\n";
}

}  // namespace

// The map and the options of `stipple lights`, declared once: registered, shown by --help and
// docs/options.md, and read by lightsCommand().
std::vector<Param> lightsOptionParams() {
  std::vector<Param> params{
      textParam("map", "Environment map (EXR, HDR, ...), latitude-longitude").byPosition().mandatory(),
      integerParam("lights", "Number of lights", 300, 1, 1'000'000).spelled({"-n", "--lights"}).logarithmic(),
      textParam("output", "lights.json, lights.csv, lights.pbrt, or - (JSON on stdout)", "-").spelled({"-o", "--output"}),
      choiceParam("format", "json, csv or pbrt (default: from the extension)", {"json", "csv", "pbrt"})
          .spelled({"--format"}).notSet(),
      textParam("preview", "Also write a PNG of the map with the lights marked").spelled({"--preview"}),
  };
  for (const Param& p : correctionTableParams()) params.push_back(p);
  params.push_back(pixelLimitParam());
  params.push_back(integerParam("threads", "Threads for the sampler", 1, 1, 4096).spelled({"-j", "--threads"}));
  params.push_back(flagParam("verbose", "Report timings on stderr").spelled({"-v", "--verbose"}));
  params.push_back(quietParam());
  return params;
}

namespace {

LightsCommand lightsCommand(const ParamValues& v) {
  LightsCommand c;
  c.input = v.text("map");
  c.count = static_cast<size_t>(v.number("lights"));
  c.output = v.text("output");
  c.format = v.text("format");
  c.preview = v.text("preview");
  c.table.spec = v.text("lut");
  c.table.disabled = v.flag("no-lut");
  if (v.given("max-megapixels")) setPixelLimit(v.number("max-megapixels") * 1e6);
  c.threads = static_cast<unsigned>(v.integer("threads"));
  c.verbose = v.flag("verbose");
  c.quiet = v.flag("quiet");
  return c;
}

}  // namespace

void registerLightsCommand(CLI::App& app) {
  auto values = std::make_shared<ParamValues>(lightsOptionParams(), "lights", "option");
  CLI::App* sub = app.add_subcommand("lights", kLightsSummary);
  addParamOptions(*sub, *values);
  sub->callback([values] {
    LightsCommand command = lightsCommand(*values);
    run(command);
  });
}

}  // namespace stipple
