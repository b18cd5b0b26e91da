#include "cli/main_options.hpp"

#include "pipeline/stipple_job.hpp"
#include "styles/style.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

const std::vector<std::string> kFormats{"svg", "pdf", "png", "csv"};

std::string joined(const std::vector<std::string>& items, const std::string& before, const std::string& separator) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : separator) + before + item;
  return text;
}

std::string styleNames() {
  std::vector<std::string> names;
  for (const StyleInfo& info : styleCatalogue()) names.push_back(info.name);
  return joined(names, "", ", ");
}

std::vector<Param> outputOptions() {
  return {
      textParam("output", "Output file (" + joined(kFormats, ".", " ") + "), a folder, or - for SVG on stdout")
          .spelled({"-o", "--output"}),
      choiceParam("format", "Format of files written into an output folder", kFormats).spelled({"--format"}),
  };
}

std::vector<Param> pointOptions() {
  return {
      integerParam("points", "Exactly this many points", kDefaultPoints, 0, kMaxPoints)
          .spelled({"-n", "--points"}).logarithmic(),
      numberParam("magnitude", "Instead of -n: keep every point whose F-code value < m * importance", 1, 0, 1e300)
          .spelled({"-m", "--magnitude"}).exclusiveMin().notSet().logarithmic().excluding("points"),
  };
}

std::vector<Param> importanceOptions() {
  return {
      listParam("filter", "Importance filter NAME[=ARGS], repeatable, applied in order; 'none' = raw darkness")
          .spelled({"--filter"}),
      flagParam("invert", "White dots on black (shortcut for the invert filter, applied last)").spelled({"--invert"}),
      numberParam("gamma", "Shortcut for --filter gamma=G (applied after the --filter chain)", 1, 0, 100)
          .spelled({"--gamma"}).exclusiveMin().notSet(),
      choiceParam("color", "luminance: one layer; rgb: cyan/magenta/yellow layers; cmyk: four inks",
                  {"luminance", "rgb", "cmyk"}).spelled({"--color"}),
      choiceParam("tone", "linear: darkness = 1 - linear light, as ink reflects it; perceptual: 1 - the sRGB pixel "
                  "value, lighter mid-tones (the StippleGen look)", {"linear", "perceptual"}).spelled({"--tone"}),
      textParam("input-transfer", "What 8/16-bit files encode: auto (the file's own tag, else sRGB), srgb, linear, "
                "or a gamma such as 2.2; for linear scans in TIFF, which cannot say so (float files are always "
                "linear)", "auto").spelled({"--input-transfer"}),
  };
}

std::vector<Param> sizeOptions() {
  return {
      sizeParam("width", "Drawing width with a unit: 200mm, 8in, 600px (height follows the image)").spelled({"--width"}),
      sizeParam("height", "Drawing height with a unit (width follows the image unless given)").spelled({"--height"}),
      textParam("page", "Sheet size: A2..A6, letter, legal, tabloid, NAME-landscape, or WxH with a unit "
                "(210x297mm); the drawing is fitted inside the margins and centred, or sized by --width/--height, "
                "which must then fit").spelled({"--page"}),
      sizeParam("margin", "Blank border with a unit (default 10mm with --page, else 0; without --page the sheet is "
                "the drawing plus the margins)").spelled({"--margin"}),
      numberParam("dpi", "PNG pixels per inch, and the size of the px unit; an unsized drawing is the image's pixels "
                  "at 96 dpi", 96, 1, 100000).spelled({"--dpi"}).logarithmic(),
      integerParam("png-level", "zlib level of PNG output, 0-9: 1 is the fastest that compresses, 9 the smallest "
                   "file", OutputOptions{}.pngLevel, 0, 9).spelled({"--png-level"}),
  };
}

std::vector<Param> drawingOptions() {
  return {
      textParam("style", "Drawing style NAME (" + styleNames() + "; see 'stipple list styles'), or a preset FILE.txt "
                "of style= and key=value lines (copy one from styles/presets/)", "dots").spelled({"--style"}),
      listParam("style-opt", "Style option KEY=VALUE, repeatable").spelled({"--style-opt"}),
      flagParam("plotter", "Pen-plotter output: marks as paths in a short drawing order").spelled({"--plotter"}),
  };
}

std::vector<Param> relaxationOptions() {
  return {
      integerParam("relax", "Iterations of fast weighted Lloyd relaxation after the table, stopping early once the "
                   "points stop moving; 0 = none. Not given: " + std::to_string(kDefaultRelaxIterations) +
                   ", then up to " + std::to_string(kDefaultRelaxExtraIterations) +
                   " more while the last still moved them more than " + shortNumber(kDefaultRelaxContinueAbove) +
                   " spacings (fine texture); given: exactly that many", kDefaultRelaxIterations, 0, 1000)
          .spelled({"--relax"}),
      numberParam("relax-step", "Step factor W of the relaxation, p += W * (centroid - p): 1 = plain Lloyd, up to 1.9 "
                  "over-relaxes", kDefaultRelaxStep, 1, 1.9).spelled({"--relax-step"}),
  };
}

std::vector<Param> batchOptions() {
  return {
      integerParam("threads", "Threads: images at once in batch runs, else bands of one image (default: cores)", 0, 0,
                   4096).spelled({"-j", "--threads"}).notSet(),
      flagParam("recursive", "Look for images in sub-folders of folder inputs too").spelled({"-r", "--recursive"}),
      textParam("shard", "K/N: process only every N-th input from the K-th (cluster array jobs)").spelled({"--shard"}),
      flagParam("skip-existing", "In batch runs, leave inputs whose output already exists").spelled({"--skip-existing"}),
  };
}

// pipeline/streamed_job.hpp, docs/cluster.md.
std::vector<Param> streamOptions() {
  return {
      integerParam("band-rows", "Stream one image too large for memory in bands of R rows (SVG, CSV; PDF, PNG of "
                   "dots; --relax 0, calibrate=0, modulate=0): memory holds one band, not the image", 0, 1, 1 << 24).spelled({"--band-rows"}).notSet(),
      textParam("tile", "K/N: draw only the K-th of N tiles (whole bands) of one image, for 'stipple merge'")
          .spelled({"--tile"}),
      textParam("stream-plan", "FILE: the first pass of a streamed run (integral, magnitude, count): read if it "
                "exists, else computed and written, so tiles share it").spelled({"--stream-plan"}),
  };
}

void append(std::vector<Param>& all, std::vector<Param> more, const std::string& group) {
  for (Param& p : more) all.push_back(p.inGroup(group));
}

}  // namespace

std::vector<Param> mainOptionParams() {
  // In the order --help shows them: its groups appear in the order of their first option.
  std::vector<Param> all;
  append(all, outputOptions(), "Output");
  append(all, pointOptions(), "Points");
  append(all, importanceOptions(), "Importance");
  append(all, sizeOptions(), "Output");
  append(all, drawingOptions(), "Drawing");
  append(all, correctionTableParams(), "Points");
  append(all, relaxationOptions(), "Points");
  all.push_back(textParam("save-importance", "Also write the final importance map (.exr or .png)")
                    .spelled({"--save-importance"}).inGroup("Importance"));
  append(all, batchOptions(), "Batch");
  append(all, streamOptions(), "Large images and clusters");
  all.push_back(quietParam());
  all.push_back(flagParam("verbose", "Report counts and timings per image on stderr").spelled({"-v", "--verbose"}));
  return all;
}

std::vector<Param> correctionTableParams() {
  return {
      textParam("lut", "Correction table: a file written by `stipple lut build`, or builtin:8 / builtin:21 (default: "
                "the shipped table)").spelled({"--lut"}),
      flagParam("no-lut", "No correction: the points as the tiling places them").spelled({"--no-lut"}).excluding("lut"),
  };
}

Param quietParam() { return flagParam("quiet", "Only errors on stderr").spelled({"-q", "--quiet"}); }

Param mainInputsParam() {
  return listParam("inputs", "Images to stipple (PNG, JPEG, TIFF, EXR, HDR, ...), or folders of them").byPosition();
}

Param pixelLimitParam() {
  return numberParam("max-megapixels", "Refuse images of more pixels than this, from the header (ImageMagick's "
                     "policy)", 128, 0, 1e6).spelled({"--max-megapixels"}).exclusiveMin().logarithmic();
}

}  // namespace stipple
