#pragma once
// The points a style draws and the marks it turns them into: what passes from
// the sample and relax stages to the style stage, and from it to the back ends.
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "model/importance_map.hpp"
#include "model/marks.hpp"

namespace stipple {

struct Stipple {
  Vec2 position;     // map pixel coordinates
  float importance;  // I at the point, in the map's own units
  // The share of the relaxation table's move the point kept (1: all, or moved
  // by Lloyd; 0: where it was sampled). In a relaxed layer the tone rule's
  // overlap follows it: kept points overlap as relaxed ones, others as raw.
  float tableShare = 1;
};

struct Layer {
  const ImportanceMap* map = nullptr;  // for styles that look at image structure
  std::vector<Stipple> points;
  bool relaxed = false;  // moved by the relaxation table: such points overlap less (the tone rule)
  // Set when `points` are one band of a layer drawn band by band (a streamed run): the
  // whole layer's sum of importance and point count, which the tone rule's mark area
  // needs (toneArea) and the band alone cannot give.
  struct Totals {
    double importanceSum = 0;
    size_t points = 0;
  };
  std::optional<Totals> totals;
  // The image row of the map's row 0: a streamed band's map holds only the rows around
  // the band (those its style reads, StyleInfo::bandNeeds); the whole map's is 0.
  int mapTop = 0;
};

struct Drawing {
  int width = 0, height = 0;  // map size in pixels: the drawing's coordinate frame
  std::vector<Layer> layers;
  bool invert = false;        // white marks on black paper
};

// How --plotter draws a dot: as the style option pendots= says.
enum class PenDots { Auto, Loop, Tick };

// A drawing after the style stage: one MarkLayer per layer, inks filled in.
struct StyledDrawing {
  int width = 0, height = 0;  // map pixels, the marks' frame
  bool invert = false;
  std::vector<MarkLayer> layers;
  double penMm = 0;  // pen width of --plotter paths (pen=)
  PenDots penDots = PenDots::Auto;
};

}  // namespace stipple
