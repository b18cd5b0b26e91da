// The drawing on the sheet: its size from --width/--height, the page, or the
// map's pixels at 96 dpi, fitted (aspect kept) and centred; a drawing larger than the page's
// area inside the margins is refused rather than cropped.
#include <cmath>
#include <cstdio>

#include "render/scene.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

struct SizeMm {
  double width = 0, height = 0;
};

std::string mm(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", std::round(value * 10) / 10);
  return text;
}

std::string mm(SizeMm size) { return mm(size.width) + " x " + mm(size.height) + " mm"; }

void checkLength(const std::optional<double>& value, const char* what, bool allowZero) {
  if (value && !(std::isfinite(*value) && (*value > 0 || (allowZero && *value == 0))))
    throw UserError(std::string(what) + " must be " + (allowZero ? "non-negative" : "positive") + ", not " + mm(*value));
}

// The box the drawing is fitted into: the asked width and/or height (one
// alone takes the map's aspect), else `fallback`.
SizeMm askedBox(int width, int height, const OutputOptions& o, SizeMm fallback) {
  const double aspect = static_cast<double>(height) / width;
  if (o.widthMm && o.heightMm) return {*o.widthMm, *o.heightMm};
  if (o.widthMm) return {*o.widthMm, *o.widthMm * aspect};
  if (o.heightMm) return {*o.heightMm / aspect, *o.heightMm};
  return fallback;
}

}  // namespace

Page pageFor(int width, int height, const OutputOptions& o) {
  if (width <= 0 || height <= 0) throw UserError("cannot draw an empty image");
  checkLength(o.widthMm, "the width", false);
  checkLength(o.heightMm, "the height", false);
  checkLength(o.marginMm, "the margin", true);
  if (o.page) {
    checkLength(o.page->width, "the page width", false);
    checkLength(o.page->height, "the page height", false);
  }
  const double margin = o.marginMm.value_or(o.page ? kDefaultMarginMm : 0);
  SizeMm sheet, box;
  if (o.page) {
    sheet = {o.page->width, o.page->height};
    const SizeMm area{sheet.width - 2 * margin, sheet.height - 2 * margin};
    if (area.width <= 0 || area.height <= 0)
      throw UserError("a margin of " + mm(margin) + " mm leaves no room on a " + mm(sheet) + " page");
    box = askedBox(width, height, o, area);
    const double scale = std::min(box.width / width, box.height / height);
    const SizeMm drawing{width * scale, height * scale};
    constexpr double kSlackMm = 1e-6;  // --width 190mm on A4 with 10 mm margins fits exactly
    if (drawing.width > area.width + kSlackMm || drawing.height > area.height + kSlackMm)
      throw UserError("the drawing (" + mm(drawing) + ") does not fit inside the margins of the " + mm(sheet) +
                      " page (" + mm(area) + "): lower --width/--height or --margin");
  } else {
    // Unsized, the drawing is the map's pixels at 96 dpi (CSS pixels); --dpi is the PNG's resolution.
    box = askedBox(width, height, o, {width / kUnsizedDpi * 25.4, height / kUnsizedDpi * 25.4});
    sheet = {box.width + 2 * margin, box.height + 2 * margin};
  }
  const double scale = std::min(box.width / width, box.height / height);
  Page page{width, height, sheet.width, sheet.height, scale,
            {(sheet.width - width * scale) / 2, (sheet.height - height * scale) / 2}};
  page.physical = o.widthMm || o.heightMm || o.page || o.marginMm;
  return page;
}

}  // namespace stipple
