// JPEG through libjpeg-turbo, with OpenImageIO 2.4's settings (the library's defaults:
// islow DCT, fancy upsampling, block smoothing; YCbCr to RGB, grey as grey). OpenImageIO
// takes every libjpeg warning for an error, so a warning declines the file too.
#include <cstdio>
// jpeglib.h needs size_t and FILE first.
#include <jpeglib.h>

#include <csetjmp>
#include <cstdint>
#include <cstring>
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
  bool headerOnly = false;  // set: `size` alone, nothing decompressed
  cv::Size size;
  JpegErrors errors;
  jpeg_decompress_struct info;
  std::unique_ptr<IntegerRows> rows;
  std::vector<JSAMPLE> row;
};

// Reads the TIFF structure of an Exif segment (after "Exif\0\0"), bounds-checked.
class ExifFields {
 public:
  ExifFields(const unsigned char* data, size_t size) : d_(data), n_(size), little_(size >= 2 && data[0] == 'I') {}
  bool valid() const { return n_ >= 8 && (d_[0] == 'I' || d_[0] == 'M') && d_[0] == d_[1] && u16(2) == 42; }
  uint32_t firstIfd() const { return u32(4); }
  bool has(size_t at, size_t bytes) const { return at <= n_ && bytes <= n_ - at; }
  uint32_t u16(size_t at) const { return little_ ? d_[at] | d_[at + 1] << 8 : d_[at] << 8 | d_[at + 1]; }
  uint32_t u32(size_t at) const { return little_ ? u16(at) | u16(at + 2) << 16 : u16(at) << 16 | u16(at + 2); }

 private:
  const unsigned char* d_;
  size_t n_;
  bool little_;
};

// Whether OpenImageIO would read nothing from this Exif segment that changes the
// reading: io/image_input.cpp takes Orientation, oiio:ColorSpace and oiio:Gamma from the
// spec, which Exif sets through Orientation (0x0112), ColorSpace (0xA001) and Gamma
// (0xA500). The segment is taken only when it parses, orientation and colour space are
// absent or 1 (as shown, sRGB) and there is no gamma, in IFD0, IFD1 and the Exif IFD.
bool exifChangesNothing(const unsigned char* data, size_t size) {
  if (size < 6 || std::memcmp(data, "Exif\0\0", 6) != 0) return false;
  const ExifFields tiff(data + 6, size - 6);
  if (!tiff.valid()) return false;
  std::vector<uint32_t> ifds{tiff.firstIfd()};
  for (size_t i = 0; i < ifds.size(); ++i) {
    if (ifds.size() > 8) return false;  // a loop of offsets, or more than Exif holds
    const uint32_t at = ifds[i];
    if (!tiff.has(at, 2) || !tiff.has(at + 2, tiff.u16(at) * size_t{12} + 4)) return false;
    const uint32_t entries = tiff.u16(at);
    for (uint32_t e = 0; e < entries; ++e) {
      const size_t entry = at + 2 + e * size_t{12};
      const uint32_t tag = tiff.u16(entry), type = tiff.u16(entry + 2), count = tiff.u32(entry + 4);
      const bool oneShortOf1 = type == 3 && count == 1 && tiff.u16(entry + 8) == 1;
      if ((tag == 0x0112 || tag == 0xA001) && !oneShortOf1) return false;
      if (tag == 0xA500) return false;
      if (tag == 0x8769) ifds.push_back(tiff.u32(entry + 8));
    }
    if (i == 0 && tiff.u32(at + 2 + entries * size_t{12}) != 0) ifds.push_back(tiff.u32(at + 2 + entries * size_t{12}));
  }
  return true;
}

// An APP1 segment (Exif or XMP) may hold an orientation or a colour space OpenImageIO
// would apply: XMP, and Exif that says anything but "as shown, sRGB", are left to it.
bool holdsOrientationMetadata(const jpeg_decompress_struct& info) {
  for (jpeg_saved_marker_ptr m = info.marker_list; m != nullptr; m = m->next)
    if (m->marker == JPEG_APP0 + 1 && !exifChangesNothing(m->data, m->data_length)) return true;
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
  jpeg_save_markers(&info, JPEG_APP0 + 1, 0xffff);  // all of it: its Exif fields are read
  jpeg_read_header(&info, TRUE);
  const bool declined = info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK ||
                        holdsOrientationMetadata(info) ||
                        static_cast<double>(info.image_width) * info.image_height > pixelLimit || read.errors.warned;
  if (!declined && read.headerOnly) {
    jpeg_calc_output_dimensions(&info);  // what jpeg_start_decompress would give, without decompressing
    read.size = cv::Size(static_cast<int>(info.output_width), static_cast<int>(info.output_height));
    const bool taken = (info.output_components == 1 || info.output_components == 3) && !read.errors.warned;
    jpeg_destroy_decompress(&info);
    return taken;
  }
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

std::optional<cv::Size> readJpegSizeDirectly(const std::string& path, double pixelLimit) {
  const std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) return std::nullopt;
  auto read = std::make_unique<JpegRead>();  // value-initialised: zeroed
  read->headerOnly = true;
  if (!readJpegFile(file.get(), ReadOptions{}, pixelLimit, *read)) return std::nullopt;
  return read->size;
}

}  // namespace stipple
