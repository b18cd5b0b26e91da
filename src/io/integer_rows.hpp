#pragma once
// The picture of an 8- or 16-bit file that is read row by row from the top, shown as
// stored (orientation 1): the direct readers' common part (io/direct_readers.hpp).
// Samples go through the decoding table, alpha stays coverage, rows are composed by
// io/sample_decoding.hpp, as the OpenImageIO reader does it.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "io/image_input.hpp"
#include "io/sample_decoding.hpp"

namespace stipple {

class IntegerRows {
 public:
  // `channels` samples a pixel (1 grey, 2 grey + alpha, 3 RGB, 4 RGBA) of `bits` (8, 16);
  // `colorSpace` and `gamma` as OpenImageIO reports them for the file.
  IntegerRows(int width, int height, int channels, int bits, const std::string& colorSpace, float gamma,
              const ReadOptions& options)
      : options_(options), levels_(bits == 16 ? 65536 : 256) {
    layout_.colour = channels >= 3 ? 3 : 1;
    layout_.alpha = channels == 2 || channels == 4 ? channels - 1 : -1;
    layout_.channels = channels;
    image_.displayedSize = {width, height};
    image_.region = options.region ? options.region(image_.displayedSize, false) : cv::Rect({0, 0}, image_.displayedSize);
    image_.bitsPerSample = bits;
    image_.colorSpace = colorSpace;
    image_.peak = 1;
    const InputTransfer asked = options.transfer.kind == InputTransfer::Kind::Auto
                                    ? declaredTransfer(colorSpace, gamma) : options.transfer;
    decoded_ = decodingTable(levels_, decoderOf(asked, image_.decoding));
    row_.resize(static_cast<size_t>(image_.region.width) * channels);
    image_.pixels.create(image_.region.size(), CV_32FC(outputChannels(layout_, options)));
  }

  // Rows past the region need not be read.
  int rowsNeeded() const { return image_.region.y + image_.region.height; }

  // File row y, all columns, `channels` samples a pixel.
  template <typename Raw>
  void add(int y, const Raw* samples) {
    if (y < image_.region.y || y >= rowsNeeded()) return;
    const Raw* src = samples + static_cast<size_t>(image_.region.x) * layout_.channels;
    for (size_t i = 0; i < row_.size(); ++i) row_[i] = decoded_[src[i]];
    if (layout_.alpha >= 0)  // alpha is coverage, never sRGB-encoded
      for (size_t i = layout_.alpha; i < row_.size(); i += layout_.channels)
        row_[i] = static_cast<float>(src[i]) / (levels_ - 1);
    composeRow(row_.data(), image_.pixels.ptr<float>(y - image_.region.y), image_.region.width, layout_, options_);
  }

  LinearImage take() { return std::move(image_); }

 private:
  const ReadOptions& options_;
  int levels_;
  Layout layout_;
  LinearImage image_;
  std::vector<float> decoded_, row_;
};

}  // namespace stipple
