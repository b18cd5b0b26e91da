#include "compare/compare_images.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "compare/cairo_png.hpp"

namespace stipple {

namespace {

constexpr int kLabelHeight = 20, kGap = 8;

struct SheetPanel {  // one labelled picture of the contact sheet
  cv::Mat darkness;
  std::string label;
};

cv::Mat centreCrop(const cv::Mat& image) {
  const int w = std::min(image.cols, kSheetTile), h = std::min(image.rows, kSheetTile);
  return image(cv::Rect((image.cols - w) / 2, (image.rows - h) / 2, w, h));
}

std::string labelFor(const MethodRow& row) {
  char text[96];
  std::snprintf(text, sizeof text, "%s  %.2f dB", row.name.c_str(), row.error.shiftedPsnr);
  return text;
}

void drawPanel(cairo_t* cr, const SheetPanel& tile, double x, double y) {
  const cv::Mat crop = centreCrop(tile.darkness).clone();
  SurfacePtr image = surfaceFromDarkness(crop);
  cairo_set_source_surface(cr, image.get(), x, y);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, x + 2, y + crop.rows + kLabelHeight - 6);
  cairo_show_text(cr, tile.label.c_str());
}

}  // namespace

void writeRenderings(const std::vector<MethodRow>& rows, const std::string& folder) {
  for (const MethodRow& row : rows) {
    SurfacePtr surface = surfaceFromDarkness(row.halftone);
    writeSurfacePng(surface.get(), (std::filesystem::path(folder) / (row.name + ".png")).string());
  }
}

void writeContactSheet(const cv::Mat& original, const std::vector<MethodRow>& rows, const std::string& path) {
  std::vector<SheetPanel> tiles{{original, "original"}};
  for (const MethodRow& row : rows) tiles.push_back({row.halftone, labelFor(row)});
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(tiles.size()))));
  const int tileRows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  const int w = std::min(original.cols, kSheetTile), h = std::min(original.rows, kSheetTile);
  const int cellW = std::max(w, 160) + kGap, cellH = h + kLabelHeight + kGap;
  SurfacePtr sheet = whiteSurface(columns * cellW + kGap, tileRows * cellH + kGap);
  ContextPtr cr = contextFor(sheet.get());
  cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr.get(), 12);
  for (size_t i = 0; i < tiles.size(); ++i) {
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    drawPanel(cr.get(), tiles[i], kGap + col * cellW, kGap + row * cellH);
  }
  writeSurfacePng(sheet.get(), path);
}

}  // namespace stipple
