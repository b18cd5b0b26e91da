#include "compare/colour_difference.hpp"

#include <lcms2.h>

#include <stdexcept>

#include "io/image_input.hpp"

namespace stipple {

namespace {

// sRGB (encoded, doubles in [0, 1]) to CIE L*a*b* (D50, the ICC connection space).
class SrgbToLab {
 public:
  SrgbToLab() {
    cmsHPROFILE srgb = cmsCreate_sRGBProfile();
    cmsHPROFILE lab = cmsCreateLab4Profile(nullptr);
    transform_ = cmsCreateTransform(srgb, TYPE_RGB_DBL, lab, TYPE_Lab_DBL, INTENT_RELATIVE_COLORIMETRIC, 0);
    cmsCloseProfile(srgb);
    cmsCloseProfile(lab);
    if (!transform_) throw std::runtime_error("Little CMS cannot make an sRGB to Lab transform");
  }
  ~SrgbToLab() { cmsDeleteTransform(transform_); }
  SrgbToLab(const SrgbToLab&) = delete;
  SrgbToLab& operator=(const SrgbToLab&) = delete;

  cmsCIELab operator()(const LinearRgb& linear) const {
    double encoded[3];
    for (int c = 0; c < 3; ++c) encoded[c] = linearToSrgb(linear[c]);
    cmsCIELab lab;
    cmsDoTransform(transform_, encoded, &lab, 1);
    return lab;
  }

 private:
  cmsHTRANSFORM transform_ = nullptr;
};

}  // namespace

double deltaE2000(const LinearRgb& a, const LinearRgb& b) {
  static const SrgbToLab toLab;
  const cmsCIELab labA = toLab(a), labB = toLab(b);
  return cmsCIE2000DeltaE(&labA, &labB, 1, 1, 1);
}

}  // namespace stipple
