#pragma once
// Where a map sits in the tiling: what the filters (crop, resize) move and the sampler reads.
#include "core/geometry.hpp"

namespace stipple {

// Where a map sits in the fixed tiling. The root tile depends only on
// `referenceSize`, and `origin` is the position of the map's pixel (0, 0) in
// the reference frame, so a crop or a tile of an image, sampled with the full
// image's domain, sees exactly the full image's points.
struct SamplingDomain {
  double referenceSize = 0;  // max(width, height) of the full image
  Vec2 origin;

  static SamplingDomain forImage(int width, int height) {
    return {static_cast<double>(width > height ? width : height), {0, 0}};
  }
};

}  // namespace stipple
