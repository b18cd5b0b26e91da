#include "io/image_input.hpp"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>

#include "io/image_codec.hpp"
#include "io/image_input_exr_guard.hpp"
#include "io/row_window.hpp"
#include "io/sample_decoding.hpp"
#include "util/error.hpp"
#include "util/memory_file.hpp"
#include "util/pixel_limit.hpp"
#include "util/read_file.hpp"

namespace stipple {

namespace {

using OIIO::Strutil::iequals;

bool isFloatFormat(const OIIO::TypeDesc& t) {
  return t.basetype == OIIO::TypeDesc::FLOAT || t.basetype == OIIO::TypeDesc::HALF ||
         t.basetype == OIIO::TypeDesc::DOUBLE;
}

// The layout of a row once inks are RGB: colour 0-2, then alpha.
Layout rgbRowLayout(const Layout& l) {
  if (!l.inks) return l;
  return {l.alpha >= 0 ? 4 : 3, 3, l.alpha >= 0 ? 3 : -1, l.associated, false};
}

// OpenImageIO turns a CMYK TIFF into RGB only when its InkSet tag says CMYK; without the
// tag (which TIFF defaults to CMYK) it gives the four inks as they are ("ink0".."ink3").
bool holdsRawInks(const OIIO::ImageSpec& spec) {
  return spec.get_int_attribute("tiff:PhotometricInterpretation", 0) == 5 && spec.nchannels >= 4 &&
         !iequals(spec.channel_name(0), "R");
}

// OpenImageIO's alpha index when it names a real channel after the colour (its GIF
// reader says 4 for a 4-channel image), else a channel called A or Alpha. Other extra
// channels (Z, ...) are never taken for alpha, and are not read.
int alphaChannel(const OIIO::ImageSpec& spec, int colour) {
  if (spec.alpha_channel >= colour && spec.alpha_channel < spec.nchannels) return spec.alpha_channel;
  for (int c = colour; c < spec.nchannels; ++c) {
    const std::string name(spec.channel_name(c));
    if (iequals(name, "A") || iequals(name, "Alpha") || OIIO::Strutil::iends_with(name, ".A")) return c;
  }
  return -1;
}

Layout layoutOf(const OIIO::ImageSpec& spec) {
  Layout l;
  l.inks = holdsRawInks(spec);
  l.colour = spec.nchannels >= 3 ? 3 : 1;
  l.alpha = alphaChannel(spec, l.inks ? 4 : l.colour);
  l.channels = std::max(l.inks ? 4 : l.colour, l.alpha + 1);
  l.associated = spec.get_int_attribute("oiio:UnassociatedAlpha", 0) == 0;
  return l;
}

// The transfer function to undo for integer files: the user's, else the file's.
std::function<float(float)> decoderFor(const OIIO::ImageSpec& spec, const InputTransfer& asked,
                                       std::string& description) {
  const InputTransfer declared = declaredTransfer(spec.get_string_attribute("oiio:ColorSpace"),
                                                  spec.get_float_attribute("oiio:Gamma", 0.0f));
  return decoderOf(asked.kind == InputTransfer::Kind::Auto ? declared : asked, description);
}

// Where file pixel (x, y) is shown, for EXIF orientation 1-8 (the file is `w` x `h`).
cv::Point displayedPixel(int x, int y, int w, int h, int orientation) {
  switch (orientation) {
    case 2: return {w - 1 - x, y};
    case 3: return {w - 1 - x, h - 1 - y};
    case 4: return {x, h - 1 - y};
    case 5: return {y, x};
    case 6: return {h - 1 - y, x};
    case 7: return {h - 1 - y, w - 1 - x};
    case 8: return {y, w - 1 - x};
    default: return {x, y};
  }
}

// The displayed rectangle of a file rectangle, and the inverse.
cv::Rect displayedRect(const cv::Rect& r, int w, int h, int orientation) {
  const cv::Point a = displayedPixel(r.x, r.y, w, h, orientation);
  const cv::Point b = displayedPixel(r.x + r.width - 1, r.y + r.height - 1, w, h, orientation);
  return {cv::Point(std::min(a.x, b.x), std::min(a.y, b.y)), cv::Point(std::max(a.x, b.x) + 1, std::max(a.y, b.y) + 1)};
}

cv::Rect fileRect(const cv::Rect& shown, cv::Size displayed, int orientation) {
  const int inverse = orientation == 6 ? 8 : orientation == 8 ? 6 : orientation;  // the others undo themselves
  return displayedRect(shown, displayed.width, displayed.height, inverse);
}

// The picture's size as shown: orientations 5-8 turn it on its side.
cv::Size displayedSizeOf(const OIIO::ImageSpec& spec, int orientation) {
  return orientation >= 5 ? cv::Size(spec.height, spec.width) : cv::Size(spec.width, spec.height);
}

// Bad values in float files, by kind: how many, and where the first one is (file pixels).
struct BadValues {
  const char* kind;
  size_t count = 0;
  int x = -1, y = -1;
  void note(int px, int py) {
    if (count++ == 0) x = px, y = py;
  }
  std::string describe(const std::string& replacement) const {
    return std::to_string(count) + " " + kind + " (first at x=" + std::to_string(x) + ", y=" + std::to_string(y) +
           ") set to " + replacement;
  }
};

// Float samples of the stated rule: NaN -> 0, negative and -Inf -> 0, +Inf -> the
// largest finite colour value of the image, known only at the end: pixels with a +Inf
// colour sample wait in `pending` (file position and samples) until then.
struct FloatRepair {
  BadValues nan{"NaN"}, positiveInf{"+Inf"}, negativeInf{"-Inf"}, negative{"negative"};
  float largest = 0;
  std::vector<cv::Point> pendingAt;
  std::vector<float> pending;

  // `width` pixels of file row y from column x0, in place.
  void row(float* s, int x0, int width, int y, const Layout& l) {
    for (int x = x0; x < x0 + width; ++x, s += l.channels) {
      bool infinite = false;
      for (int k = 0; k < l.channels; ++k) {
        float& v = s[k];
        if (std::isnan(v)) nan.note(x, y), v = 0;
        else if (v == HUGE_VALF) positiveInf.note(x, y), infinite |= k != l.alpha, v = k == l.alpha ? 1.0f : v;
        else if (v == -HUGE_VALF) negativeInf.note(x, y), v = 0;
        else if (v < 0) negative.note(x, y), v = 0;
        else if (k != l.alpha) largest = std::max(largest, v);
      }
      if (infinite) pendingAt.push_back({x, y}), pending.insert(pending.end(), s, s + l.channels);
    }
  }

  std::string report(const std::string& path) const {
    std::string text;
    const auto add = [&](const BadValues& b, const std::string& replacement) {
      if (b.count) text += (text.empty() ? "" : "; ") + b.describe(replacement);
    };
    add(nan, "0");
    add(positiveInf, OIIO::Strutil::fmt::format("{:g}, the largest finite value", largest));
    add(negativeInf, "0");
    add(negative, "0");
    return text.empty() ? text : path + ": bad float values: " + text;
  }
};

// The file read in strips of 64 rows (tiled files: whole rows of tiles, through the
// tile interface, and only the tiles under the region's columns): integer samples decoded through a table, float
// samples repaired, then composed and placed where the orientation shows them. Only
// `file` (the file pixels of the region shown) is read, and the only full-size buffer
// is the output (no raw copy, no colour copy when reducing, no rotated copy).
class StripReader {
 public:
  // `window`: where a band reader's scanline rows go through (null: straight to the file).
  StripReader(OIIO::ImageInput& in, const Layout& l, const ReadOptions& options, int orientation,
              const cv::Rect& shown, const std::string& path, RowWindow* window = nullptr)
      : in_(in), spec_(in.spec()), l_(l), options_(options), orientation_(orientation), shown_(shown), window_(window),
        file_(fileRect(shown, displayedSizeOf(spec_, orientation), orientation)), path_(path),
        strip_(spec_.tile_width > 0 ? spec_.tile_height * ((kStrip + spec_.tile_height - 1) / spec_.tile_height)
                                    : kStrip) {}

  // `decoded`: decodingTable(kLevels, the file's decoder).
  template <typename Raw>
  void readInteger(const std::vector<float>& decoded, cv::Mat& out) {
    constexpr int kLevels = std::numeric_limits<Raw>::max() + 1;
    const OIIO::TypeDesc type = sizeof(Raw) == 1 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16;
    std::vector<Raw> raw(static_cast<size_t>(strip_) * rowSamples());
    const Layout rowLayout = rgbRowLayout(l_);
    std::vector<float> row(static_cast<size_t>(file_.width) * rowLayout.channels);
    forEachStrip(out, [&](int y0, int y1, cv::Mat& composed) {
      readStrip(y0, y1, type, raw.data());
      for (int y = y0; y < y1; ++y) {
        const Raw* src = raw.data() + (y - y0) * rowSamples() + static_cast<size_t>(file_.x) * l_.channels;
        if (l_.inks) {
          inksToRgb(src, row.data(), decoded);
        } else {
          for (size_t i = 0; i < row.size(); ++i) row[i] = decoded[src[i]];
          if (l_.alpha >= 0)  // alpha is coverage, never sRGB-encoded
            for (size_t i = l_.alpha; i < row.size(); i += l_.channels) row[i] = static_cast<float>(src[i]) / (kLevels - 1);
        }
        composeRow(row.data(), composed.ptr<float>(y - y0), file_.width, rowLayout, options_);
      }
    });
  }

  // The plain conversion OpenImageIO itself makes for CMYK: R = (1 - C)(1 - K), ...,
  // taken as encoded values (device RGB) and decoded through the same table.
  template <typename Raw>
  void inksToRgb(const Raw* src, float* row, const std::vector<float>& decoded) const {
    constexpr uint64_t kMax = std::numeric_limits<Raw>::max();
    for (int x = 0; x < file_.width; ++x, src += l_.channels) {
      const uint64_t white = kMax - src[3];
      for (int c = 0; c < 3; ++c) *row++ = decoded[((kMax - src[c]) * white + kMax / 2) / kMax];
      if (l_.alpha >= 0) *row++ = static_cast<float>(src[l_.alpha]) / kMax;
    }
  }

  void readFloat(cv::Mat& out, std::vector<std::string>& warnings) {
    FloatRepair repair;
    std::vector<float> raw(static_cast<size_t>(strip_) * rowSamples());
    forEachStrip(out, [&](int y0, int y1, cv::Mat& composed) {
      readStrip(y0, y1, OIIO::TypeDesc::FLOAT, raw.data());
      for (int y = y0; y < y1; ++y) {
        float* row = raw.data() + (y - y0) * rowSamples() + static_cast<size_t>(file_.x) * l_.channels;
        repair.row(row, file_.x, file_.width, y, l_);
        composeRow(row, composed.ptr<float>(y - y0), file_.width, l_, options_);
      }
    });
    for (size_t i = 0; i < repair.pendingAt.size(); ++i) {
      float* s = repair.pending.data() + i * l_.channels;
      for (int k = 0; k < l_.channels; ++k)
        if (s[k] == HUGE_VALF) s[k] = repair.largest;
      const cv::Point at = displayedPixel(repair.pendingAt[i].x, repair.pendingAt[i].y, spec_.width, spec_.height,
                                          orientation_) - shown_.tl();
      composeRow(s, out.ptr<float>(at.y) + static_cast<size_t>(at.x) * out.channels(), 1, l_, options_);
    }
    if (const std::string line = repair.report(path_); !line.empty()) warnings.push_back(line);
  }

 private:
  static constexpr int kStrip = 64;
  size_t rowSamples() const { return static_cast<size_t>(spec_.width) * l_.channels; }

  // File rows [y0, y1), all columns, `rowSamples()` samples a row (only the region's are filled).
  void readStrip(int y0, int y1, OIIO::TypeDesc type, void* data) {
    // Some readers (a truncated JPEG) return true and only record the error.
    const auto decode = [&](int from, int to, void* rows) {
      return in_.read_scanlines(0, 0, spec_.y + from, spec_.y + to, 0, 0, l_.channels, type, rows);
    };
    auto* bytes = static_cast<unsigned char*>(data);
    const bool read = spec_.tile_width > 0 ? readTiles(y0, y1, type, bytes)
                      : window_           ? window_->read(y0, y1, rowSamples() * type.size(), bytes, decode)
                                          : decode(y0, y1, data);
    if (!read || in_.has_error())
      throw UserError(path_ + ": cannot decode image, truncated or corrupt (" + firstLine(in_.geterror()) + ")");
  }

  // A tiled file has no scanlines (OpenImageIO 2.4's read_scanlines divides by zero on
  // one): the tiles under rows [y0, y1) and the region's columns, edges on tile bounds.
  bool readTiles(int y0, int y1, OIIO::TypeDesc type, unsigned char* data) {
    const int tw = spec_.tile_width, th = spec_.tile_height;
    const int ty0 = y0 / th * th, ty1 = std::min(spec_.height, (y1 + th - 1) / th * th);
    const int tx0 = file_.x / tw * tw, tx1 = std::min(spec_.width, (file_.x + file_.width + tw - 1) / tw * tw);
    const size_t pixelBytes = type.size() * l_.channels, bandRow = static_cast<size_t>(tx1 - tx0) * pixelBytes;
    band_.resize(bandRow * (ty1 - ty0));
    if (!in_.read_tiles(0, 0, spec_.x + tx0, spec_.x + tx1, spec_.y + ty0, spec_.y + ty1, spec_.z,
                        spec_.z + std::max(1, spec_.depth), 0, l_.channels, type, band_.data()))
      return false;
    for (int y = y0; y < y1; ++y)
      std::copy_n(band_.data() + (y - ty0) * bandRow + (file_.x - tx0) * pixelBytes, file_.width * pixelBytes,
                  data + ((y - y0) * rowSamples() + static_cast<size_t>(file_.x) * l_.channels) * type.size());
    return true;
  }

  // compose(y0, y1, rows): fill `rows` (file order, the region's columns) from file rows [y0, y1).
  template <typename Compose>
  void forEachStrip(cv::Mat& out, Compose compose) {
    cv::Mat strip;
    // Strips on multiples of strip_ in the file, so that no row of tiles is decoded twice.
    for (int y0 = file_.y, y1; y0 < file_.y + file_.height; y0 = y1) {
      y1 = std::min(file_.y + file_.height, (y0 / strip_ + 1) * strip_);
      if (orientation_ == 1) {
        cv::Mat rows = out.rowRange(y0 - file_.y, y1 - file_.y);
        compose(y0, y1, rows);
        continue;
      }
      strip.create(y1 - y0, file_.width, out.type());
      compose(y0, y1, strip);
      const cv::Rect shown = displayedRect({file_.x, y0, file_.width, y1 - y0}, spec_.width, spec_.height, orientation_);
      orientedForDisplay(strip, orientation_).copyTo(out(shown - shown_.tl()));
    }
  }

  OIIO::ImageInput& in_;
  const OIIO::ImageSpec& spec_;
  const Layout& l_;
  const ReadOptions& options_;
  int orientation_;
  cv::Rect shown_;  // of the displayed picture
  RowWindow* window_;
  cv::Rect file_;   // the same pixels in the file
  const std::string& path_;
  int strip_;                        // rows a strip: 64, or whole rows of tiles
  std::vector<unsigned char> band_;  // a tiled file's band of tiles
};

// Before OpenImageIO's format probe, which never returns on /dev/zero. True for a named
// pipe, which is read into memory first (the probe would wait on it for ever).
bool checkReadable(const std::string& path) {
  struct stat s {};
  if (stat(path.c_str(), &s) != 0)
    throw UserError(errno == ENOENT ? path + ": no such file" : withReason(path + ": cannot read", errno));
  if (S_ISDIR(s.st_mode)) throw UserError(path + ": is a folder, not an image");
  if (S_ISFIFO(s.st_mode)) return true;
  if (!S_ISREG(s.st_mode)) throw UserError(path + ": not a regular file (a device or socket), not an image");
  if (s.st_size == 0) throw UserError(path + ": empty file (0 bytes), not an image");
  return false;
}

// The bytes of the named pipe `path`, bounded like the pixels: 16 bytes a pixel of the
// limit (four float channels, uncompressed).
std::unique_ptr<MemoryFile> pipeInMemory(const std::string& path, double pixelLimit) {
  auto copy = std::make_unique<MemoryFile>();
  const double limit = 16 * pixelLimit;
  const size_t maxBytes = limit < 1e18 ? static_cast<size_t>(limit) : size_t{1} << 60;
  const std::string tooLarge = path + ": named pipe gave more than " + shortNumber(std::round(limit / 1048576)) +
                               " MiB, 16 bytes a pixel of the limit (raise it with --max-megapixels)";
  readNamedPipe(path, "image", maxBytes, tooLarge, [&](const char* data, size_t n) { copy->append(data, n); });
  if (copy->size() == 0) throw UserError(path + ": named pipe gave no bytes, not an image");
  return copy;
}

// From the header, before any buffer: the picture, and a tiled file's band of tiles.
void checkPixelCount(const OIIO::ImageSpec& spec, const std::string& path, double limit) {
  const double pixels = static_cast<double>(spec.width) * spec.height * std::max(1, spec.depth);
  const double band = static_cast<double>(spec.tile_height) * spec.width;
  if (pixels > limit || band > limit) throwOverPixelLimit(path, spec.width, spec.height, std::max(pixels, band), limit);
  if (spec.tile_width > 0 && (spec.tile_height <= 0 || spec.tile_depth > 1))
    throw UserError(path + ": tiles of " + std::to_string(spec.tile_width) + " x " + std::to_string(spec.tile_height) +
                    " x " + std::to_string(spec.tile_depth) + " are not supported");
}

// An opened file, its header read and checked: what every region of it is read with.
struct OpenedImage {
  std::unique_ptr<OIIO::ImageInput> in;
  Layout layout;
  LinearImage header;  // every field but pixels, region, peak and warnings
  // The integer samples' decoding table, made on the first read: a streamed run reads
  // a band at a time, and 65536 powf a band was most of a thin band's read.
  std::vector<float> decoded;
};

// `limitRows`: the pixel limit holds for the whole picture (0), or for bands of this many
// rows of it (a streamed read).
OpenedImage openImageFile(const std::string& file, const std::string& path, double pixelLimit, int limitRows = 0) {
  checkExrHeaderSizes(file, path);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // OIIO would premultiply in sRGB-encoded values
  OpenedImage opened;
  opened.in = OIIO::ImageInput::open(file, &config);
  if (!opened.in) throw UserError(path + ": not a readable image (" + firstLine(OIIO::geterror()) + ")");
  const OIIO::ImageSpec& spec = opened.in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) throw UserError(path + ": image has no pixels");
  if (limitRows <= 0) {
    checkPixelCount(spec, path, pixelLimit);
  } else {  // the band, and the rows of tiles it touches, instead of the picture
    OIIO::ImageSpec band = spec;
    band.height = std::min(spec.height, limitRows + std::max(0, spec.tile_height));
    band.width = std::max(spec.width, spec.height);  // either side may be the displayed width
    checkPixelCount(band, path, pixelLimit);
  }
  opened.layout = layoutOf(spec);
  LinearImage& image = opened.header;
  image.floatingPoint = isFloatFormat(spec.format);
  if (image.floatingPoint && opened.layout.inks) throw UserError(path + ": float CMYK is not supported (convert it to RGB)");
  image.bitsPerSample = static_cast<int>(spec.format.size() * 8);
  image.colorSpace = spec.get_string_attribute("oiio:ColorSpace");
  image.orientation = spec.get_int_attribute("Orientation", 1);
  if (image.orientation < 1 || image.orientation > 8) image.orientation = 1;
  image.displayedSize = displayedSizeOf(spec, image.orientation);
  return opened;
}

// The rectangle `region` of the picture as displayed.
LinearImage readRegion(OpenedImage& opened, const ReadOptions& options, const cv::Rect& region, const std::string& path,
                       RowWindow* window = nullptr) {
  LinearImage image = opened.header;
  image.region = region;
  image.pixels.create(image.region.size(), CV_32FC(outputChannels(opened.layout, options)));
  const OIIO::ImageSpec& spec = opened.in->spec();
  StripReader reader(*opened.in, opened.layout, options, image.orientation, image.region, path, window);
  if (image.floatingPoint) {
    image.decoding = "linear";
    reader.readFloat(image.pixels, image.warnings);
    cv::minMaxLoc(image.pixels.reshape(1), nullptr, &image.peak);
  } else {
    const auto decode = decoderFor(spec, options.transfer, image.decoding);
    const bool eightBit = spec.format.basetype == OIIO::TypeDesc::UINT8 || spec.format.basetype == OIIO::TypeDesc::INT8;
    if (opened.decoded.empty()) opened.decoded = decodingTable(eightBit ? 256 : 65536, decode);
    if (eightBit)
      reader.readInteger<uint8_t>(opened.decoded, image.pixels);
    else
      reader.readInteger<uint16_t>(opened.decoded, image.pixels);
    image.peak = 1;
  }
  return image;
}

// The image at `file`, named `path` in every message.
LinearImage readImageFile(const std::string& file, const std::string& path, const ReadOptions& options,
                          double pixelLimit) {
  OpenedImage opened = openImageFile(file, path, pixelLimit);
  const cv::Size shown = opened.header.displayedSize;
  const cv::Rect region =
      options.region ? options.region(shown, opened.header.floatingPoint) : cv::Rect({0, 0}, shown);
  return readRegion(opened, options, region, path);
}

// The rows a band reader keeps at first of a file read through scanlines, its rows shown
// in file order (orientation 1 or 2): the last `bandRows` rows decoded. Tiled files, read
// where their tiles are, and files turned or flipped upside down, whose band of rows is a
// band of the file's columns or its rows from the bottom up, keep none.
int keptRows(const OpenedImage& opened, int bandRows) {
  const OIIO::ImageSpec& spec = opened.in->spec();
  if (spec.tile_width > 0 || opened.header.orientation > 2) return 0;
  return std::min(bandRows, spec.height);
}

class OiioBands final : public ImageBands {
 public:
  OiioBands(OpenedImage opened, const ReadOptions& options, const std::string& path, int bandRows)
      : opened_(std::move(opened)), options_(options), path_(path), window_(keptRows(opened_, bandRows)) {}
  cv::Size size() const override { return opened_.header.displayedSize; }
  LinearImage rows(int y0, int y1) override {
    const cv::Size shown = size();
    if (!(0 <= y0 && y0 < y1 && y1 <= shown.height))
      throw std::logic_error("ImageBands::rows: rows out of the picture");
    window_.reserve(y1 - y0);  // a taller read than any before: its halo grew, and may grow again
    return readRegion(opened_, options_, {0, y0, shown.width, y1 - y0}, path_, &window_);
  }
  Decoding decoding() const override { return window_.decoding(); }

 private:
  OpenedImage opened_;
  ReadOptions options_;
  std::string path_;
  RowWindow window_;
};

}  // namespace

std::unique_ptr<ImageBands> openImageBandsThroughOiio(const std::string& path, const ReadOptions& options,
                                                      double pixelLimit, int bandRows) {
  if (checkReadable(path))
    throw UserError(path + ": a streamed run reads the file several times: give a regular file, not a named pipe");
  if (options.region) throw std::logic_error("openImageBands: a band reader reads whole rows");
  if (bandRows <= 0) throw std::logic_error("openImageBands: bands of no rows");
  return std::make_unique<OiioBands>(openImageFile(path, path, pixelLimit, bandRows), options, path, bandRows);
}

cv::Size displayedSizeThroughOiio(const std::string& path, double pixelLimit) {
  if (checkReadable(path)) throw UserError(path + ": a named pipe is read once, by the run: no header to read again");
  return openImageFile(path, path, pixelLimit).header.displayedSize;
}

LinearImage readLinearImageThroughOiio(const std::string& path, const ReadOptions& options, double pixelLimit) {
  if (!checkReadable(path)) return readImageFile(path, path, options, pixelLimit);
  const std::unique_ptr<MemoryFile> copy = pipeInMemory(path, pixelLimit);
  try {
    return readImageFile(copy->path(), path, options, pixelLimit);
  } catch (const UserError& e) {  // OpenImageIO's messages name the copy
    std::string message = e.what();
    const std::string named = copy->path();
    for (size_t at = 0; (at = message.find(named, at)) != std::string::npos; at += path.size())
      message.replace(at, named.size(), path);
    throw UserError(message);
  }
}

}  // namespace stipple
