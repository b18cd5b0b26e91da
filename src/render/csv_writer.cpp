// x,y,radius per mark: map pixels, or millimetres on the page when a
// physical size was asked for (the header then says x_mm,y_mm,radius_mm).
// Several ink layers add a `layer` column.
#include <cstdio>

#include "render/scene.hpp"

namespace stipple {

std::string csvText(const Scene& scene) {
  const bool mm = scene.page.physical;
  const bool layered = scene.layers.size() > 1;
  const double scale = mm ? scene.page.mmPerPixel() : 1;
  const Vec2 offset = mm ? scene.page.offsetMm() : Vec2{};
  std::string out = mm ? "x_mm,y_mm,radius_mm" : "x,y,radius";
  out += layered ? ",layer\n" : "\n";
  char line[128];
  for (const MarkLayer& layer : scene.layers)
    for (const Mark& m : layer.marks) {
      std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f", offset.x + scale * m.center.x, offset.y + scale * m.center.y,
                    scale * m.radius);
      out += line;
      if (layered) out += "," + layer.name;
      out += '\n';
    }
  return out;
}

}  // namespace stipple
