// DiscCoverage (the dots of every PNG): a disc's samples add up to its area, overlapping
// discs count once, a disc is cut at the grid's edge, and many dots keep their ink.
#include "render/disc_coverage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace stipple {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSamplesPerPixel = DiscCoverage::kSamples * DiscCoverage::kSamples;

double coveredArea(const DiscCoverage& c) {
  double samples = 0;
  for (int y = 0; y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x) samples += c.samplesCovered(x, y);
  return samples / kSamplesPerPixel;
}

TEST(DiscCoverage, ADiscCoversItsArea) {
  for (const double r : {0.3, 1.0, 1.7, 4.2, 10.0}) {
    DiscCoverage c(32, 32);
    c.add(15.37, 16.81, r);
    // The samples are a grid of 1/8 px: the area is off by about the perimeter times 1/16 px at most.
    EXPECT_NEAR(coveredArea(c), kPi * r * r, 2 * kPi * r / 16 + 0.05) << r;
  }
}

TEST(DiscCoverage, APixelInsideADiscIsCoveredWholeAndOneFarOffNotAtAll) {
  DiscCoverage c(16, 16);
  c.add(8, 8, 3);
  EXPECT_EQ(c.samplesCovered(7, 7), 64);
  EXPECT_EQ(c.samplesCovered(8, 8), 64);
  EXPECT_EQ(c.samplesCovered(2, 8), 0);
  EXPECT_EQ(c.samplesCovered(8, 12), 0);
}

TEST(DiscCoverage, OverlappingDiscsAreTheirUnion) {
  DiscCoverage once(32, 32), twice(32, 32);
  once.add(10.2, 11.7, 3.3);
  twice.add(10.2, 11.7, 3.3);
  twice.add(10.2, 11.7, 3.3);
  twice.add(10.4, 11.7, 1.0);  // inside the first
  EXPECT_DOUBLE_EQ(coveredArea(twice), coveredArea(once));
}

TEST(DiscCoverage, ADiscAtTheEdgeKeepsOnlyItsPartOnTheGrid) {
  DiscCoverage c(20, 20);
  c.add(0, 10, 4);  // half of it is left of the grid
  EXPECT_NEAR(coveredArea(c), kPi * 16 / 2, 0.5);
  DiscCoverage corner(20, 20);
  corner.add(20, 20, 4);  // a quarter on the grid
  EXPECT_NEAR(coveredArea(corner), kPi * 16 / 4, 0.4);
  DiscCoverage off(20, 20);
  off.add(-10, 30, 4);
  EXPECT_EQ(coveredArea(off), 0);
}

// Small dots far apart at random positions: the mean coverage is their area, as a viewer
// sees it (a biased rasteriser loses or adds ink here, as Cairo's antialiasing did).
TEST(DiscCoverage, SmallDotsKeepTheirInkOnAverage) {
  for (const double r : {0.2, 0.45, 0.8}) {
    DiscCoverage c(400, 400);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> offset(0, 1);
    for (int y = 0; y < 400; y += 4)
      for (int x = 0; x < 400; x += 4) c.add(x + 1.5 + offset(random), y + 1.5 + offset(random), r);
    const double dots = 100.0 * 100.0;
    EXPECT_NEAR(coveredArea(c) / (dots * kPi * r * r), 1.0, 0.01) << r;
  }
}

TEST(DiscCoverage, AlphaIsTheShareOfSamplesInBytes) {
  DiscCoverage c(8, 8);
  c.add(4, 4, 2.5);
  std::vector<unsigned char> alpha(8 * 10, 7);
  c.toAlpha(alpha.data(), 10);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(alpha[y * 10 + x], (c.samplesCovered(x, y) * 255 + 32) / 64);
  EXPECT_EQ(alpha[3 * 10 + 3], 255);
  EXPECT_EQ(alpha[0], 0);
  EXPECT_EQ(alpha[8], 7);  // past the row's width: the stride's padding is left alone
}

}  // namespace
}  // namespace stipple
