// JPEG through libjpeg-turbo, with OpenImageIO 2.4's settings (the library's defaults:
// islow DCT, fancy upsampling, block smoothing; YCbCr to RGB, grey as grey). OpenImageIO
// takes every libjpeg warning for an error, so a warning declines the file too.
#include <cstdio>
// jpeglib.h needs size_t and FILE first.
#include <jpeglib.h>

#include <csetjmp>
#include <memory>
#include <vector>

#include "io/direct_readers.hpp"
#include "io/integer_rows.hpp"

namespace stipple {
namespace {

struct JpegErrors {
  jpeg_error_mgr manager;  // first: libjpeg's pointer to it is a pointer to this
  std::jmp_buf jump;
  bool warned = false;
};

void onError(j_common_ptr info) { std::longjmp(reinterpret_cast<JpegErrors*>(info->err)->jump, 1); }
void onMessage(j_common_ptr info, int level) {
  if (level < 0) reinterpret_cast<JpegErrors*>(info->err)->warned = true;
}

// What a read needs that outlives libjpeg's longjmp: owned by the caller.
struct JpegRead {
  JpegErrors errors;
  jpeg_decompress_struct info;
  std::unique_ptr<IntegerRows> rows;
  std::vector<JSAMPLE> row;
};

// An APP1 segment (Exif or XMP) may hold an orientation OpenImageIO would apply.
bool holdsOrientationMetadata(const jpeg_decompress_struct& info) {
  for (jpeg_saved_marker_ptr m = info.marker_list; m != nullptr; m = m->next)
    if (m->marker == JPEG_APP0 + 1) return true;
  return false;
}

// The rows of `file` into `read.rows`. False when declined or on any libjpeg error or
// warning. No object with a destructor is made after the setjmp (a longjmp would skip it).
bool readJpegFile(FILE* file, const ReadOptions& options, double pixelLimit, JpegRead& read) {
  jpeg_decompress_struct& info = read.info;
  info.err = jpeg_std_error(&read.errors.manager);
  read.errors.manager.error_exit = onError;
  read.errors.manager.emit_message = onMessage;
  if (setjmp(read.errors.jump)) {  // NOLINT(cert-err52-cpp): libjpeg's error model
    jpeg_destroy_decompress(&info);  // `read` starts zeroed: safe before the create too
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_stdio_src(&info, file);
  jpeg_save_markers(&info, JPEG_APP0 + 1, 16);  // that it is there (0 would discard it)
  jpeg_read_header(&info, TRUE);
  const bool declined = info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK ||
                        holdsOrientationMetadata(info) ||
                        static_cast<double>(info.image_width) * info.image_height > pixelLimit || read.errors.warned;
  if (!declined) {
    jpeg_start_decompress(&info);
    const int channels = info.output_components;
    if (channels != 1 && channels != 3) {
      jpeg_destroy_decompress(&info);
      return false;
    }
    try {  // the region asked for may be refused
      read.rows = std::make_unique<IntegerRows>(static_cast<int>(info.output_width),
                                                static_cast<int>(info.output_height), channels, 8, "sRGB", 0.0f, options);
      read.row.resize(static_cast<size_t>(info.output_width) * channels);
    } catch (...) {
      jpeg_destroy_decompress(&info);
      throw;
    }
    for (int y = 0; y < read.rows->rowsNeeded(); ++y) {
      JSAMPROW pointer = read.row.data();
      if (jpeg_read_scanlines(&info, &pointer, 1) != 1) read.errors.warned = true;  // never for a file source
      read.rows->add(y, read.row.data());
    }
  }
  jpeg_destroy_decompress(&info);
  return !declined && !read.errors.warned;
}

}  // namespace

std::optional<LinearImage> readJpegDirectly(const std::string& path, const ReadOptions& options, double pixelLimit) {
  const std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) return std::nullopt;
  auto read = std::make_unique<JpegRead>();  // value-initialised: zeroed
  if (!readJpegFile(file.get(), options, pixelLimit, *read)) return std::nullopt;
  return read->rows->take();
}

}  // namespace stipple
