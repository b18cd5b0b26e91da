// x,y,radius per mark: map pixels, or millimetres on the page when a
// physical size was asked for (the header then says x_mm,y_mm,radius_mm).
// Several ink layers add a `layer` column. Numbers at four decimals, as
// printf's %.4f writes them (writeFixed), streamed through a buffer.
#include "render/scene.hpp"
#include "util/text_sink.hpp"

namespace stipple {

void writeCsv(const Scene& scene, TextSink& out) {
  const bool mm = scene.page.physical;
  const bool layered = scene.layers.size() > 1;
  const double scale = mm ? scene.page.mmPerPixel() : 1;
  const Vec2 offset = mm ? scene.page.offsetMm() : Vec2{};
  out << (mm ? "x_mm,y_mm,radius_mm" : "x,y,radius") << (layered ? ",layer\n" : "\n");
  for (size_t index = 0; index < scene.layers.size(); ++index) {
    const std::string suffix = "," + scene.layers[index].name + "\n";
    // Three numbers and the separators fit here; the layer name may not.
    constexpr size_t kLine = 3 * kMaxFixedChars + 3;
    forEachMark(scene, index, [&](const Mark& m) {
      char* at = out.room(kLine);
      at = writeFixed(at, offset.x + scale * m.center.x, 4);
      *at++ = ',';
      at = writeFixed(at, offset.y + scale * m.center.y, 4);
      *at++ = ',';
      at = writeFixed(at, scale * m.radius, 4);
      if (layered) {
        out.advance(at);
        out << suffix;
      } else {
        *at++ = '\n';
        out.advance(at);
      }
    });
  }
}

std::string csvText(const Scene& scene) {
  return textOf([&](TextSink& out) { writeCsv(scene, out); });
}

}  // namespace stipple
