// The codec of io/image_codec.hpp through OpenImageIO: built into the module
// stipple_oiio.so, and linked directly into the tests, benchmarks and fuzz targets.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "io/image_codec.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

OIIO::TypeDesc typeOf(SampleType type) {
  switch (type) {
    case SampleType::UInt8: return OIIO::TypeDesc::UINT8;
    case SampleType::UInt16: return OIIO::TypeDesc::UINT16;
    case SampleType::Float: return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::UNKNOWN;
}

OIIO::ImageSpec specOf(const ImageToWrite& image) {
  OIIO::ImageSpec spec(image.width, image.height, image.channels, typeOf(image.stored));
  if (!image.channelNames.empty()) spec.channelnames = image.channelNames;
  for (const auto& [name, value] : image.intAttributes) spec.attribute(name, value);
  for (const auto& [name, value] : image.stringAttributes) spec.attribute(name, value);
  return spec;
}

class OiioCodec final : public ImageCodec {
 public:
  LinearImage read(const std::string& path, const ReadOptions& options, double pixelLimit) const override {
    return readLinearImageThroughOiio(path, options, pixelLimit);
  }

  cv::Size displayedSize(const std::string& path, double pixelLimit) const override {
    return displayedSizeThroughOiio(path, pixelLimit);
  }

  std::unique_ptr<ImageBands> openBands(const std::string& path, const ReadOptions& options, double pixelLimit,
                                        int bandRows) const override {
    return openImageBandsThroughOiio(path, options, pixelLimit, bandRows);
  }

  bool encode(const std::string& path, const std::string& format, const ImageToWrite& image,
              std::vector<unsigned char>& encoded) const override {
    auto out = create(path, format);
    if (!out->supports("ioproxy")) return false;
    OIIO::Filesystem::IOVecOutput memory(encoded);
    if (!out->set_ioproxy(&memory) || !out->open(path, specOf(image)) ||
        !out->write_image(typeOf(image.given), image.pixels) || !out->close())
      throw failed(path, *out);
    return true;
  }

  // Straight to the file: the writer's own checks only.
  void writeTo(const std::string& file, const std::string& path, const std::string& format,
               const ImageToWrite& image) const override {
    auto out = create(path, format);
    if (!out->open(file, specOf(image)) || !out->write_image(typeOf(image.given), image.pixels) || !out->close())
      throw failed(path, *out);
  }

  std::string extensionList() const override { return OIIO::get_string_attribute("extension_list"); }

  int version() const override { return OIIO::openimageio_version(); }

 private:
  static std::unique_ptr<OIIO::ImageOutput> create(const std::string& path, const std::string& format) {
    auto out = OIIO::ImageOutput::create(format.empty() ? path : format);
    if (!out) throw UserError(path + ": cannot write an image of this type");
    return out;
  }

  static UserError failed(const std::string& path, const OIIO::ImageOutput& out) {
    return UserError(path + ": cannot write (" + firstLine(out.geterror()) + ")");
  }
};

}  // namespace
}  // namespace stipple

extern "C" const stipple::ImageCodec* stipple_oiio_codec() {
  static const stipple::OiioCodec codec;
  return &codec;
}
