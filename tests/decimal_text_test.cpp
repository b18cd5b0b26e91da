// writeFixed against printf("%.*f") byte for byte, and TextSink's pieces against their concatenation.
#include "util/decimal_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "util/text_sink.hpp"

namespace stipple {
namespace {

std::string printfFixed(double x, int decimals) {
  char buffer[400];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  return buffer;
}

std::string fixed(double x, int decimals) {
  char buffer[kMaxFixedChars];
  return std::string(buffer, writeFixed(buffer, x, decimals));
}

TEST(DecimalText, WritesWhatPrintfWritesOnRandomValues) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> exponent(-8, 12);
  for (int i = 0; i < 300000; ++i) {
    const double x = (random() & 1 ? -1 : 1) * std::pow(10.0, exponent(random));
    const int decimals = static_cast<int>(random() % 10);
    ASSERT_EQ(fixed(x, decimals), printfFixed(x, decimals)) << x << " at " << decimals;
  }
}

TEST(DecimalText, WritesWhatPrintfWritesAtTiesAndEdges) {
  // Exact binary halves at the rounding place (printf rounds them to even), values
  // just beside them, signed zeros and tiny negatives, and the non-finite.
  std::vector<double> values{0.0, -0.0, -1e-9, 1e-9, 0.5, 1.5, 2.5, -2.5, 1.03125, 0.00005, 0.00015, 1e9, 9999999999.99995,
                             1e10, 1e15, 1e300, -1e300, std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::denorm_min()};
  for (int k = 0; k < 4096; ++k) {
    const double tie = k / 1024.0 + 1.0 / 2048;  // a binary fraction: exactly k.5 in some decimal places
    values.push_back(tie);
    values.push_back(-tie);
    values.push_back(std::nextafter(tie, 0.0));
    values.push_back(std::nextafter(tie, 10.0));
    values.push_back(1234.0 + k / 32.0);
  }
  for (const double x : values)
    for (int decimals = 0; decimals <= 9; ++decimals) ASSERT_EQ(fixed(x, decimals), printfFixed(x, decimals)) << x << " at " << decimals;
  EXPECT_EQ(fixed(std::nan(""), 4), printfFixed(std::nan(""), 4));
}

TEST(DecimalText, ASinkHandsOnItsPiecesInOrderAcrossBufferBoundaries) {
  std::string handed, expected;
  size_t flushes = 0;
  TextSink sink(
      [&](std::string_view piece) {
        handed.append(piece);
        ++flushes;
      },
      1000);  // at least kMaxFixedChars
  for (int i = 0; i < 5000; ++i) {
    sink.fixed(i * 0.37, 2) << ',' << std::string(static_cast<size_t>(i % 7), 'x') << "\n";
    expected += printfFixed(i * 0.37, 2) + "," + std::string(static_cast<size_t>(i % 7), 'x') + "\n";
  }
  const std::string large(5000, 'L');  // larger than the buffer: handed on whole, in order
  sink << large;
  expected += large;
  sink << "end";
  expected += "end";
  EXPECT_EQ(handed.size() + 3, expected.size()) << "nothing is handed on before finish() but full buffers";
  sink.finish();
  EXPECT_EQ(handed, expected);
  EXPECT_GT(flushes, expected.size() / 1000);
  EXPECT_EQ(textOf([](TextSink& out) { out << "a" << 'b'; }), "ab");
}

}  // namespace
}  // namespace stipple
