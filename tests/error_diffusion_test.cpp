// Error diffusion: the kernels are the published ones, and diffusion keeps the ink.
#include "methods/error_diffusion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "util/error.hpp"

namespace stipple {
namespace {

bool isBinary(const cv::Mat& m) { return cv::countNonZero((m != 0) & (m != 1)) == 0; }

TEST(ErrorDiffusion, KernelsSumToOneButAtkinsonsThreeQuarters) {
  ASSERT_EQ(diffusionKernels().size(), 7u);
  for (const DiffusionKernel& k : diffusionKernels())
    EXPECT_NEAR(k.total(), k.name == "atkinson" ? 0.75 : 1.0, 1e-12) << k.name;
}

TEST(ErrorDiffusion, KernelsOnlyReachPixelsNotYetVisited) {
  for (const DiffusionKernel& k : diffusionKernels()) {
    for (int c = 0; c <= k.originColumn; ++c) EXPECT_EQ(k.at(0, c), 0) << k.name;
    for (double w : k.weights) EXPECT_GE(w, 0) << k.name;
  }
}

TEST(ErrorDiffusion, FloydSteinbergIsSevenThreeFiveOneSixteenths) {
  const DiffusionKernel& fs = findDiffusionKernel("floyd-steinberg");
  EXPECT_EQ(fs.at(0, 2), 7.0 / 16);
  EXPECT_EQ(fs.at(1, 0), 3.0 / 16);
  EXPECT_EQ(fs.at(1, 1), 5.0 / 16);
  EXPECT_EQ(fs.at(1, 2), 1.0 / 16);
}

TEST(ErrorDiffusion, MeanOfConstantGreyIsKeptWithinOnePixel) {
  const int w = 37, h = 23;  // odd sizes: every border case of every kernel
  for (const DiffusionKernel& k : diffusionKernels()) {
    if (k.total() < 1) continue;  // Atkinson drops a quarter of the error by design
    for (bool serpentine : {false, true})
      for (double g : {0.02, 0.1, 0.25, 0.5, 0.73, 0.9, 0.99}) {
        const cv::Mat dots = diffuseError(cv::Mat(h, w, CV_32FC1, cv::Scalar(g)), k, {serpentine});
        EXPECT_TRUE(isBinary(dots)) << k.name;
        EXPECT_LE(std::abs(cv::mean(dots)[0] - g), 1.0 / (w * h)) << k.name << " g=" << g << " serp=" << serpentine;
      }
  }
}

TEST(ErrorDiffusion, LocalMeanFollowsARamp) {
  const int w = 256, h = 64;
  cv::Mat ramp(h, w, CV_32FC1);
  for (int x = 0; x < w; ++x) ramp.col(x).setTo((x + 0.5) / w);
  for (const DiffusionKernel& k : diffusionKernels()) {
    const cv::Mat dots = diffuseError(ramp, k);
    for (int x0 = 0; x0 < w; x0 += 32) {
      const cv::Rect band(x0, 0, 32, h);
      const double tolerance = k.total() < 1 ? 0.1 : 0.03;
      EXPECT_NEAR(cv::mean(dots(band))[0], cv::mean(ramp(band))[0], tolerance) << k.name << " at " << x0;
    }
  }
}

// A colour ink diffused where black already is: no dot goes on a dark pixel,
// and dark pixels count as full darkness, so dots and black together keep the
// mean (not the mean plus black's share) and the dots fall only where needed.
TEST(ErrorDiffusion, PixelsAlreadyDarkGetNoDotAndCountAsDark) {
  const int w = 64, h = 48;
  const cv::Mat grey(h, w, CV_32FC1, cv::Scalar(0.6));
  cv::Mat black(h, w, CV_32FC1, cv::Scalar(0));
  for (int y = 0; y < h; ++y)
    for (int x = (y % 2) * 2; x < w; x += 4) black.at<float>(y, x) = 1;  // a quarter of the pixels
  DiffusionOptions options;
  options.alreadyDark = &black;
  const cv::Mat dots = diffuseError(grey, findDiffusionKernel("floyd-steinberg"), options);
  EXPECT_EQ(cv::countNonZero(dots.mul(black)), 0) << "no dot on black";
  const double dark = (cv::sum(dots)[0] + cv::sum(black)[0]) / (w * h);
  EXPECT_NEAR(dark, 0.6, 2.0 / (w * h));  // the last pixels' error has nowhere to go
}

TEST(ErrorDiffusion, WhiteAndBlackStayPure) {
  for (const DiffusionKernel& k : diffusionKernels()) {
    EXPECT_EQ(cv::countNonZero(diffuseError(cv::Mat(20, 20, CV_32FC1, cv::Scalar(0)), k)), 0) << k.name;
    EXPECT_EQ(cv::countNonZero(diffuseError(cv::Mat(20, 20, CV_32FC1, cv::Scalar(1)), k)), 400) << k.name;
  }
}

TEST(ErrorDiffusion, UserKernelFromJsonMatchesTheBuiltIn) {
  const DiffusionKernel k =
      parseDiffusionKernel(R"({"name": "my-fs", "origin": 1, "weights": [[0,0,7],[3,5,1]], "divisor": 16})", "k.json");
  EXPECT_EQ(k.name, "my-fs");
  EXPECT_EQ(k.weights, findDiffusionKernel("floyd-steinberg").weights);
  cv::Mat grey(31, 17, CV_32FC1);
  cv::randu(grey, 0, 1);
  EXPECT_EQ(cv::countNonZero(diffuseError(grey, k) != diffuseError(grey, findDiffusionKernel("floyd-steinberg"))), 0);
}

TEST(ErrorDiffusion, BadUserKernelsAreOneLineUserErrors) {
  for (const char* text : {"not json", R"({"origin": 0})", R"({"origin": 0, "weights": [[1, 0]]})",
                           R"({"origin": 0, "weights": [[0, 1], [1]]})", R"({"origin": 5, "weights": [[0, 1]]})",
                           R"({"origin": 0, "weights": [[0, 2]]})", R"({"origin": 0, "weights": [[0, 1]], "divisor": 0})",
                           R"({"name": "../x", "origin": 0, "weights": [[0, 1]]})"}) {
    try {
      parseDiffusionKernel(text, "bad.json");
      ADD_FAILURE() << "accepted " << text;
    } catch (const UserError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
    }
  }
}

TEST(ErrorDiffusion, UnknownKernelNamesTheKnownOnes) {
  try {
    findDiffusionKernel("floyd");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("floyd-steinberg"), std::string::npos);
  }
}

}  // namespace
}  // namespace stipple
