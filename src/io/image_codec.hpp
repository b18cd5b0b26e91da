#pragma once
// The boundary to OpenImageIO. Debian's OpenImageIO brings about 200 shared libraries
// with it (GDAL, GStreamer, FFmpeg, HDF5, Poppler, OpenCV videoio, ...), whose loading
// took 0.7 s of every run, --help included. So the binary does not link it: its code
// (image_input.cpp, oiio_codec.cpp) is built into the module stipple_oiio.so, opened on
// the first image read or written (PNG and JPEG are read without it where they can be:
// io/direct_readers.hpp). Targets that link that code themselves (the tests,
// the benchmarks, the fuzz targets) use it in place, without the module.
#include <memory>
#include <string>
#include <vector>

#include "io/image_input.hpp"
#include "io/image_output.hpp"

namespace stipple {

// Everything stipple asks of OpenImageIO.
class ImageCodec {
 public:
  virtual ~ImageCodec() = default;
  // readLinearImage's work (image_input.hpp), with the pixel limit to hold to.
  virtual LinearImage read(const std::string& path, const ReadOptions& options, double pixelLimit) const = 0;
  // readDisplayedSize's work (image_input.hpp): the header alone, no pixel read.
  virtual cv::Size displayedSize(const std::string& path, double pixelLimit) const = 0;
  // openImageBands's work (image_input.hpp), with the pixel limit a band holds to.
  virtual std::unique_ptr<ImageBands> openBands(const std::string& path, const ReadOptions& options, double pixelLimit,
                                                int bandRows) const = 0;
  // Encodes `image` for `path` (format: an OpenImageIO format name, or "" for the one
  // its extension names) into `encoded`. False when the format's writer cannot write
  // to memory: then writeTo writes it to `file` itself. Both throw UserError naming `path`.
  virtual bool encode(const std::string& path, const std::string& format, const ImageToWrite& image,
                      std::vector<unsigned char>& encoded) const = 0;
  virtual void writeTo(const std::string& file, const std::string& path, const std::string& format,
                       const ImageToWrite& image) const = 0;
  // OpenImageIO's "extension_list": "tiff:tif,tiff;openexr:exr;...".
  virtual std::string extensionList() const = 0;
  // The loaded library's version, as openimageio_version() gives it (20407 for 2.4.7).
  virtual int version() const = 0;
};

// The codec, the module loaded on the first call (thread-safe). Throws UserError in one
// line when the module cannot be found or opened.
const ImageCodec& imageCodec();

// The OpenImageIO reader itself (image_input.cpp), as the codec calls it.
LinearImage readLinearImageThroughOiio(const std::string& path, const ReadOptions& options, double pixelLimit);
std::unique_ptr<ImageBands> openImageBandsThroughOiio(const std::string& path, const ReadOptions& options,
                                                      double pixelLimit, int bandRows);
cv::Size displayedSizeThroughOiio(const std::string& path, double pixelLimit);

}  // namespace stipple

// The module's entry point (oiio_codec.cpp): the codec, owned by the module.
extern "C" const stipple::ImageCodec* stipple_oiio_codec();
