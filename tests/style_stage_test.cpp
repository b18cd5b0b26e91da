// The style stage: marks made a piece of points at a time are the marks of the whole
// layer, and the options that need every mark keep the whole-layer path.
#include <gtest/gtest.h>

#include <cstring>

#include "drawing_fixtures.hpp"
#include "pipeline/style_stage.hpp"
#include "test_support.hpp"

namespace stipple {
namespace {

bool sameBits(const Mark& a, const Mark& b) { return std::memcmp(&a, &b, sizeof(Mark)) == 0; }

OutputOptions dotsWith(std::vector<std::string> styleOptions) {
  OutputOptions options;
  options.styleOptions = std::move(styleOptions);
  return options;
}

// Two inks, each of several pieces (2^16 points a piece), the second map darker.
struct TwoInks {
  ImportanceMap cyan = fixtures::photoLikeMap(400, 300), magenta = fixtures::photoLikeMap(400, 300);
  Drawing drawing;
  TwoInks() {
    cyan.name = "cyan", magenta.name = "magenta";
    for (int y = 0; y < magenta.height(); ++y)
      for (int x = 0; x < magenta.width(); ++x) magenta.values.at(x, y) *= 1.5f;
    drawing = fixtures::drawingOf(cyan, 150000, true);
    drawing.layers.push_back(fixtures::sampledLayer(magenta, 70000, false));
  }
};

// Dots, and squares at orient=fixed (their marks need the points alone: StyleInfo::bandNeeds).
TEST(MarkPieces, GiveTheMarksOfTheWholeLayerInOrder) {
  TwoInks inks;
  OutputOptions squares = dotsWith({"border=1"});
  squares.style = "squares";
  for (const OutputOptions& options : {dotsWith({"border=1"}), squares}) {
    const PreparedStyle style(options);
    ASSERT_TRUE(style.drawsInPieces(inks.drawing)) << options.style;
    const StyledDrawing whole = style.apply(inks.drawing);
    MarkPieces pieces(style, inks.drawing);
    const StyledDrawing empty = pieces.layersWithoutMarks();
    ASSERT_EQ(empty.layers.size(), 2u);
    const NextMarks next = pieces.next();
    for (size_t i = 0; i < 2; ++i) {
      EXPECT_TRUE(empty.layers[i].marks.empty());
      EXPECT_EQ(empty.layers[i].name, whole.layers[i].name);
      EXPECT_EQ(empty.layers[i].shape, whole.layers[i].shape);
      std::vector<Mark> marks, piece;
      size_t pieceCount = 0;
      while (next(i, piece)) {
        marks.insert(marks.end(), piece.begin(), piece.end());
        ++pieceCount;
      }
      EXPECT_GE(pieceCount, 2u);
      ASSERT_EQ(marks.size(), whole.layers[i].marks.size());
      for (size_t k = 0; k < marks.size(); ++k)
        ASSERT_TRUE(sameBits(marks[k], whole.layers[i].marks[k]))
            << options.style << ", layer " << i << ", mark " << k;
    }
  }
}

TEST(MarkPieces, WriteTheBytesOfTheWholeDrawing) {
  TwoInks inks;
  for (const std::string ext : {".csv", ".svg", ".png"}) {
    const PreparedStyle style(dotsWith({}));
    const std::string wholePath = testing::temporaryPath("whole" + ext), piecesPath = testing::temporaryPath("pieces" + ext);
    writeStyled(style.apply(inks.drawing), wholePath, OutputOptions{});
    const DrawingReport report = writeStyled(Drawing(inks.drawing), style, piecesPath, OutputOptions{});
    EXPECT_EQ(report.marks, 220000u) << ext;
    EXPECT_EQ(testing::readFile(piecesPath), testing::readFile(wholePath)) << ext;
  }
}

TEST(MarkPieces, NotForOptionsThatNeedEveryMarkNorStylesThatReadTheMap) {
  TwoInks inks;
  EXPECT_FALSE(PreparedStyle(dotsWith({"modulate=0.5"})).drawsInPieces(inks.drawing));
  EXPECT_FALSE(PreparedStyle(dotsWith({"calibrate=1"})).drawsInPieces(inks.drawing));
  EXPECT_TRUE(PreparedStyle(dotsWith({"modulate=0"})).drawsInPieces(inks.drawing));
  OutputOptions ellipses;
  ellipses.style = "ellipses";
  EXPECT_FALSE(PreparedStyle(ellipses).drawsInPieces(inks.drawing));
  OutputOptions squares = dotsWith({"orient=edge"});  // the structure tensor of the whole map, once
  squares.style = "squares";
  EXPECT_FALSE(PreparedStyle(squares).drawsInPieces(inks.drawing));
  inks.drawing.layers[1].map = nullptr;  // no map: toneArea's own rule, not the totals
  EXPECT_FALSE(PreparedStyle(dotsWith({})).drawsInPieces(inks.drawing));
}

}  // namespace
}  // namespace stipple
