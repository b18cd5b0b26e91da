#pragma once
// The decoding rules of io/image_input.hpp that do not depend on the library that reads
// the file: which transfer a file's colour space declares, the table that undoes it,
// and alpha composited over white, row by row. Shared by the OpenImageIO reader (in the
// image module) and the PNG and JPEG readers in the binary (io/direct_readers.hpp), so
// that both give the same pixels.
#include <functional>
#include <string>
#include <vector>

#include "io/image_input.hpp"

namespace stipple {

// Which channels hold colour and alpha, and how alpha is stored.
struct Layout {
  int channels = 0;        // read from the file: 0 .. channels-1 (colour, up to alpha)
  int colour = 1;          // 1 (grey) or 3 (RGB): channels 0..colour-1
  int alpha = -1;          // channel index, -1 for none
  bool associated = false; // colour already multiplied by alpha (EXR)
  bool inks = false;       // channels 0-3 are C, M, Y, K: turned into RGB before decoding
};

// The transfer a file declares through OpenImageIO's "oiio:ColorSpace" (`colorSpace`)
// and "oiio:Gamma" (`gamma`, 0 when absent): "Gamma2.2" (a PNG gAMA chunk; older
// OpenImageIO: "GammaCorrected2.2"), a linear name, or else sRGB.
InputTransfer declaredTransfer(const std::string& colorSpace, float gamma);

// The function that undoes `transfer` (Auto is not allowed here), and its description.
std::function<float(float)> decoderOf(const InputTransfer& transfer, std::string& description);

// decode(i / (levels - 1)) for i in [0, levels): the table integer samples go through.
std::vector<float> decodingTable(int levels, const std::function<float(float)>& decode);

// One output row from one row of linear samples (the read channels): alpha composited
// over white, then kept as colour or reduced to luminance.
void composeRow(const float* in, float* out, int width, const Layout& l, const ReadOptions& options);

// 3 for colour kept as colour, else 1.
int outputChannels(const Layout& l, const ReadOptions& options);

}  // namespace stipple
