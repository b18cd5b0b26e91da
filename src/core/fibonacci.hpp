#pragma once
// Fibonacci numbers and the Fibonacci number system of F-codes
// (docs/penrose-sampling.md, section 2).
#include <array>
#include <bit>
#include <cstdint>
#include <string_view>

namespace stipple {

// F_1 = F_2 = 1. F_93 is the largest Fibonacci number that fits in 64 bits.
inline constexpr int kLargestFibonacciIndex = 93;

constexpr std::array<uint64_t, kLargestFibonacciIndex + 1> makeFibonacciTable() {
  std::array<uint64_t, kLargestFibonacciIndex + 1> f{};
  f[0] = 0;
  f[1] = 1;
  for (int i = 2; i <= kLargestFibonacciIndex; ++i) f[i] = f[i - 1] + f[i - 2];
  return f;
}
inline constexpr auto kFibonacci = makeFibonacciTable();

constexpr uint64_t fibonacci(int i) { return kFibonacci[static_cast<size_t>(i)]; }

// A point born at level L has a value below F_{2L+2}; that must fit in 64 bits.
// 45 levels: far past any image (tile scale at level 45 is 1e-9 of the root's).
inline constexpr int kDeepestLevel = (kLargestFibonacciIndex - 2) / 2;

// Value of the digit pair prepended at level L (section 2): "10" -> F_{2L+1},
// "01" -> F_{2L}, "00" -> 0.
enum class DigitPair : uint8_t { Zero = 0b00, TenHigh = 0b10, OneLow = 0b01 };

constexpr uint64_t digitPairValue(DigitPair pair, int level) {
  switch (pair) {
    case DigitPair::TenHigh: return fibonacci(2 * level + 1);
    case DigitPair::OneLow: return fibonacci(2 * level);
    default: return 0;
  }
}

// Value of an F-code written most significant digit first, e.g. "1001": Σ d_i·F_{i+1}.
constexpr uint64_t fcodeValue(std::string_view digits) {
  uint64_t value = 0;
  const size_t n = digits.size();
  for (size_t k = 0; k < n; ++k)
    if (digits[k] == '1') value += fibonacci(static_cast<int>(n - k) + 1);
  return value;
}

// Local level k(T): the largest k with F_{2k} <= T, 0 when T < 1 (or NaN),
// from the table rather than a logarithm, which drifts at level boundaries
// (section 5). Since φ² > 2, an octave [2^e, 2^(e+1)) holds at most one F_{2k}:
// T's binary exponent gives the level of 2^e, and one comparison the rest.
// (The corrector asks for it once per point; a search loop cost 4 times more.)
namespace detail {
constexpr int localLevelBySearch(double threshold) {
  int k = 0;
  while (k < kDeepestLevel && static_cast<double>(fibonacci(2 * (k + 1))) <= threshold) ++k;
  return k;
}
inline constexpr int kOctaves = 64;  // 2^64 > F_90 = F_{2·kDeepestLevel}
inline constexpr auto kLevelOfOctave = [] {
  std::array<uint8_t, kOctaves> t{};
  double power = 1;
  for (int e = 0; e < kOctaves; ++e, power *= 2) t[static_cast<size_t>(e)] = static_cast<uint8_t>(localLevelBySearch(power));
  return t;
}();
}  // namespace detail

constexpr int localLevel(double threshold) {
  if (!(threshold >= 1)) return 0;
  const int octave = static_cast<int>(std::bit_cast<uint64_t>(threshold) >> 52) - 1023;  // T >= 1: positive, normal
  if (octave >= detail::kOctaves) return kDeepestLevel;
  const int k = detail::kLevelOfOctave[static_cast<size_t>(octave)];
  return k + (k < kDeepestLevel && static_cast<double>(fibonacci(2 * k + 2)) <= threshold);
}

}  // namespace stipple
