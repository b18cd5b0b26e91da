// PNG through libpng, with the conversions OpenImageIO 2.4's PNG reader makes:
// png_set_expand (palette to RGB, tRNS to alpha, 1/2/4-bit grey to 8 bits), 16-bit
// samples in native order, the colour space from the sRGB or gAMA chunk.
#include <png.h>

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <strings.h>
#include <memory>
#include <string>
#include <vector>

#include "io/direct_readers.hpp"
#include "io/integer_rows.hpp"

namespace stipple {
namespace {

// libpng's errors return to the setjmp in readPngFile; its warnings are not printed
// (OpenImageIO's are filtered from stderr: cli/program.cpp).
void onError(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void onWarning(png_structp, png_const_charp) {}

// What OpenImageIO reports as "oiio:ColorSpace" and "oiio:Gamma".
void colourSpaceOf(png_structp png, png_infop info, std::string& name, float& gamma) {
  int intent = 0;
  double fileGamma = 0;
  name = "sRGB";
  gamma = 0;
  if (png_get_sRGB(png, info, &intent)) return;
  if (png_get_gAMA(png, info, &fileGamma) && fileGamma > 0) {
    gamma = std::round(100.0f * static_cast<float>(1.0 / fileGamma)) / 100.0f;
    char text[32];
    std::snprintf(text, sizeof text, "Gamma%.2g", gamma);
    name = gamma == 1.0f ? "linear" : text;
  }
}

// OpenImageIO takes every text chunk for an attribute of its key, after the chunks above:
// "oiio:ColorSpace" (as it writes it) overrides the colour space. Any other text that may
// change the reading declines the file: an orientation, Exif or XMP (which may hold one),
// another "oiio:" attribute; so does the eXIf chunk.
bool textDecidesReading(png_structp png, png_infop info, std::string& colorSpace) {
  png_uint_32 exifSize = 0;
  png_bytep exif = nullptr;
  if (png_get_eXIf_1(png, info, &exifSize, &exif) != 0) return true;
  png_textp text = nullptr;
  const int count = png_get_text(png, info, &text, nullptr);
  for (int i = 0; i < count; ++i) {
    const char* key = text[i].key;
    if (strcasecmp(key, "oiio:ColorSpace") == 0) colorSpace = text[i].text;
    else if (strcasecmp(key, "Raw profile type exif") == 0 || strcasecmp(key, "XML:com.adobe.xmp") == 0 ||
             strcasecmp(key, "Orientation") == 0 || strncasecmp(key, "oiio:", 5) == 0)
      return true;
  }
  return false;
}

// What a read needs that outlives libpng's longjmp: owned by the caller.
struct PngRead {
  bool headerOnly = false;            // set: `size` alone, no rows made or read
  cv::Size size;
  std::unique_ptr<IntegerRows> rows;  // made once the header is known
  std::vector<unsigned char> row;
  std::string colorSpace;
  float gamma = 0;
};

// The rows of `file` into `read.rows`. False when declined or on any libpng error. No
// object with a destructor is made after the setjmp (a longjmp would skip it).
bool readPngFile(FILE* file, const ReadOptions& options, double pixelLimit, PngRead& read) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, onError, onWarning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {  // NOLINT(cert-err52-cpp): libpng's error model
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  png_set_expand(png);
  if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // PNG is big-endian
  png_read_update_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  const int channels = png_get_channels(png, info), bits = png_get_bit_depth(png, info);
  colourSpaceOf(png, info, read.colorSpace, read.gamma);
  const bool declined = png_get_interlace_type(png, info) != PNG_INTERLACE_NONE ||
                        textDecidesReading(png, info, read.colorSpace) ||
                        static_cast<double>(width) * height > pixelLimit || channels < 1 || channels > 4 ||
                        (bits != 8 && bits != 16);
  read.size = cv::Size(static_cast<int>(width), static_cast<int>(height));
  if (!declined && !read.headerOnly) {
    try {  // the region asked for may be refused
      read.rows = std::make_unique<IntegerRows>(static_cast<int>(width), static_cast<int>(height), channels, bits,
                                                read.colorSpace, read.gamma, options);
      read.row.resize(png_get_rowbytes(png, info));
    } catch (...) {
      png_destroy_read_struct(&png, &info, nullptr);
      throw;
    }
    for (int y = 0; y < read.rows->rowsNeeded(); ++y) {
      png_read_row(png, read.row.data(), nullptr);
      if (bits == 16) read.rows->add(y, reinterpret_cast<const uint16_t*>(read.row.data()));
      else read.rows->add(y, read.row.data());
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return !declined;
}

}  // namespace

std::optional<LinearImage> readPngDirectly(const std::string& path, const ReadOptions& options, double pixelLimit) {
  const std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) return std::nullopt;
  PngRead read;
  if (!readPngFile(file.get(), options, pixelLimit, read)) return std::nullopt;
  return read.rows->take();
}

std::optional<cv::Size> readPngSizeDirectly(const std::string& path, double pixelLimit) {
  const std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) return std::nullopt;
  PngRead read;
  read.headerOnly = true;
  if (!readPngFile(file.get(), ReadOptions{}, pixelLimit, read)) return std::nullopt;
  return read.size;
}

}  // namespace stipple
