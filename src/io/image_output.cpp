#include "io/image_output.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <string>
#include <vector>

#include "io/image_codec.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace stipple {

void writeImageFile(const std::string& path, const std::string& format, const ImageToWrite& image) {
  const ImageCodec& codec = imageCodec();
  std::vector<unsigned char> encoded;
  if (!codec.encode(path, format, image, encoded)) {  // straight to the temporary: the writer's own checks only
    AtomicFile file(path);
    try {
      codec.writeTo(file.temporaryPath().string(), path, format, image);
    } catch (const UserError& e) {
      throw UserError(file.userMessage(e.what()));
    }
    return file.commit();
  }
  writeFileAtomically(path, {reinterpret_cast<const char*>(encoded.data()), encoded.size()});
}

}  // namespace stipple

namespace stipple {

// libpng's errors (its own, or a failed write reported by onWrite) return to the setjmp
// of the call that met them, with the message kept.
struct SrgbPngWriter::Png {
  std::string path;
  AtomicFile file;
  std::FILE* out = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  int rowBytes = 0, rowsLeft = 0;
  std::string error;
  int writeErrno = 0;

  explicit Png(const std::string& target) : path(target), file(target) {}
  ~Png() {
    if (png) png_destroy_write_struct(&png, &info);
    if (out) std::fclose(out);
  }
  [[noreturn]] void fail() {
    throw UserError(writeErrno ? withReason(path + ": cannot write", writeErrno) : path + ": cannot write PNG: " + error);
  }
  static void onError(png_structp png, png_const_charp message) {
    static_cast<Png*>(png_get_error_ptr(png))->error = message;
    png_longjmp(png, 1);
  }
  static void onWarning(png_structp, png_const_charp) {}
  static void onWrite(png_structp png, png_bytep data, size_t size) {
    auto* self = static_cast<Png*>(png_get_io_ptr(png));
    if (std::fwrite(data, 1, size, self->out) != size) {
      self->writeErrno = errno;
      png_error(png, "write failed");
    }
  }
  static void onFlush(png_structp) {}  // flushed and closed, checked, by finish()
};

namespace {

// The calls into libpng sit in functions of their own with nothing to destroy, so that
// its longjmp skips no destructor.
bool startPng(SrgbPngWriter::Png& p, int width, int height, int channels, int zlibLevel) {
  if (setjmp(png_jmpbuf(p.png))) return false;
  png_set_write_fn(p.png, &p, &SrgbPngWriter::Png::onWrite, &SrgbPngWriter::Png::onFlush);
  png_set_compression_level(p.png, zlibLevel);
  png_set_IHDR(p.png, p.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // The chunks OpenImageIO's PNG writer wrote before (oFFs, its colour-space text), so
  // that the same pixels are the same bytes as then.
  png_set_sRGB_gAMA_and_cHRM(p.png, p.info, PNG_sRGB_INTENT_ABSOLUTE);
  png_set_oFFs(p.png, p.info, 0, 0, PNG_OFFSET_PIXEL);
  png_text text{};
  text.compression = PNG_TEXT_COMPRESSION_NONE;
  text.key = const_cast<png_charp>("oiio:ColorSpace");
  text.text = const_cast<png_charp>("sRGB");
  png_set_text(p.png, p.info, &text, 1);
  png_write_info(p.png, p.info);
  return true;
}

bool pngRows(SrgbPngWriter::Png& p, const unsigned char* rows, int count) {
  if (setjmp(png_jmpbuf(p.png))) return false;
  for (int y = 0; y < count; ++y)
    png_write_row(p.png, const_cast<png_bytep>(rows + static_cast<size_t>(y) * static_cast<size_t>(p.rowBytes)));
  return true;
}

bool endPng(SrgbPngWriter::Png& p) {
  if (setjmp(png_jmpbuf(p.png))) return false;
  png_write_end(p.png, nullptr);
  return true;
}

}  // namespace

SrgbPngWriter::SrgbPngWriter(const std::string& path, int width, int height, int channels, int zlibLevel)
    : png_(std::make_unique<Png>(path)) {
  if (width < 1 || height < 1 || (channels != 1 && channels != 3) || zlibLevel < 0 || zlibLevel > 9)
    throw UserError(path + ": cannot write a PNG of " + std::to_string(width) + " x " + std::to_string(height) +
                    " pixels, " + std::to_string(channels) + " channels");
  Png& p = *png_;
  p.rowBytes = width * channels;
  p.rowsLeft = height;
  p.out = std::fopen(p.file.temporaryPath().c_str(), "wb");
  if (!p.out) throw UserError(withReason(path + ": cannot write", errno));
  p.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &p, &Png::onError, &Png::onWarning);
  if (p.png) p.info = png_create_info_struct(p.png);
  if (!p.info) throw UserError(path + ": cannot write PNG: out of memory");
  if (!startPng(p, width, height, channels, zlibLevel)) p.fail();
}

SrgbPngWriter::~SrgbPngWriter() = default;

void SrgbPngWriter::writeRows(const unsigned char* rows, int count) {
  Png& p = *png_;
  if (count < 0 || count > p.rowsLeft) throw UserError(p.path + ": more rows than the PNG has");
  if (!pngRows(p, rows, count)) p.fail();
  p.rowsLeft -= count;
}

void SrgbPngWriter::finish() {
  Png& p = *png_;
  if (p.rowsLeft != 0) throw UserError(p.path + ": " + std::to_string(p.rowsLeft) + " rows of the PNG missing");
  if (!endPng(p)) p.fail();
  std::FILE* out = p.out;
  p.out = nullptr;
  if (std::fflush(out) != 0 || std::ferror(out)) {
    const int error = errno;
    std::fclose(out);
    throw UserError(withReason(p.path + ": cannot write", error));
  }
  if (std::fclose(out) != 0) throw UserError(withReason(p.path + ": cannot write", errno));
  p.file.commit();
}

// Through libpng rather than cairo_surface_write_to_png, for the zlib level and grey
// files: stipples are noise to a compressor, and level 2 wrote the camera gallery image
// 20% smaller than Cairo's writer and in less time (levels 4 and 6 were larger still,
// measured 2026-12, then through OpenImageIO's PNG writer). The level is --png-level.
void writeSrgbPng(const std::string& path, int width, int height, int channels, const unsigned char* pixels,
                  int zlibLevel) {
  SrgbPngWriter png(path, width, height, channels, zlibLevel);
  png.writeRows(pixels, height);
  png.finish();
}

}  // namespace stipple
