#pragma once
// PNG and JPEG read in the binary itself, through libpng and libjpeg-turbo, so that a run
// on the common formats does not open the OpenImageIO module (io/image_codec.hpp: about
// 200 libraries, 0.6 s). A reader takes only what it reads exactly as OpenImageIO does
// (the same libraries with the same settings, the rules of io/image_input.hpp through
// io/sample_decoding.hpp) and declines the rest: interlaced PNG, metadata that may change
// the reading (PNG Exif or text, JPEG XMP, JPEG Exif but for orientation and colour space
// 1, "as shown, sRGB"), CMYK JPEG, any library error or warning, a picture over
// the pixel limit, anything but a regular file. The module then reads the file as
// before, and gives the error messages it gave.
#include <optional>
#include <string>

#include "io/image_input.hpp"

namespace stipple {

// The image, or nothing when `path` is not a PNG or JPEG these readers take.
std::optional<LinearImage> readDirectly(const std::string& path, const ReadOptions& options, double pixelLimit);

// The picture's size from its header alone, no pixel decoded (readDisplayedSize), or
// nothing when `path` is not a PNG or JPEG these readers take.
std::optional<cv::Size> readSizeDirectly(const std::string& path, double pixelLimit);

// Each reader alone (for the tests that compare them with OpenImageIO).
std::optional<LinearImage> readPngDirectly(const std::string& path, const ReadOptions& options, double pixelLimit);
std::optional<LinearImage> readJpegDirectly(const std::string& path, const ReadOptions& options, double pixelLimit);
std::optional<cv::Size> readPngSizeDirectly(const std::string& path, double pixelLimit);
std::optional<cv::Size> readJpegSizeDirectly(const std::string& path, double pixelLimit);

}  // namespace stipple
