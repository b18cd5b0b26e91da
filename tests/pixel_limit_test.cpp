#include "util/pixel_limit.hpp"

#include <gtest/gtest.h>

#include "util/error.hpp"

namespace stipple {
namespace {

struct Limit {
  explicit Limit(double pixels) { setPixelLimit(pixels); }
  ~Limit() { setPixelLimit(kDefaultPixelLimit); }
};

TEST(PixelLimit, RefusesAboveTheLimitNamingTheOption) {
  const Limit limit(1e6);
  EXPECT_NO_THROW(checkPixelLimit(1000, 1000, "x"));  // exactly the limit
  try {
    checkPixelLimit(1000, 1001, "filter resize");
    ADD_FAILURE() << "one pixel row over the limit";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "filter resize: 1000 x 1001 is 1.001 megapixels, more than the limit of 1 "
                           "(raise it with --max-megapixels)");
  }
}

TEST(PixelLimit, SidesPastTheIntegersDoNotWrap) {
  EXPECT_EQ(pixelLimit(), kDefaultPixelLimit);
  EXPECT_THROW(checkPixelLimit(65536, 65536, "x"), UserError);  // 2^32: 0 in 32-bit arithmetic
  EXPECT_THROW(checkPixelLimit(1, 3e9, "x"), UserError);
  EXPECT_THROW(checkPixelLimit(1e300, 1e300, "x"), UserError);  // inf
}

}  // namespace
}  // namespace stipple
