#pragma once
// Numbers as fixed-point decimal text, fast: what printf("%.*f") writes, byte
// for byte, without its format parsing and locale, for writers of millions of
// numbers (CSV, SVG). Most values take an integer path; the few near a
// rounding tie, and very large or non-finite ones, go through std::to_chars,
// which is specified to match printf.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace stipple {

// The longest text writeFixed produces for |x| < 1e308 with up to 9 decimals.
inline constexpr int kMaxFixedChars = 330;

// "00" to "99", for writing two digits at once.
inline constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// Writes x with `decimals` (0..9) digits after the point at `out`, as
// printf("%.*f", decimals, x) would; returns the end. Needs kMaxFixedChars of room.
inline char* writeFixed(char* out, double x, int decimals) {
  static constexpr double kScale[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
  if (decimals >= 0 && decimals <= 9) {
    // Scaled below 1e10, the product is within 2e-6 of the exact one (a relative
    // 2^-53; floor and the difference are exact), so a fraction more than 1e-5 from
    // one half rounds as printf's exact decimal expansion (half to even) does.
    const double scaled = std::fabs(x) * kScale[decimals];
    if (!(scaled < 1e10)) return std::to_chars(out, out + kMaxFixedChars, x, std::chars_format::fixed, decimals).ptr;
    const double whole = std::floor(scaled);
    const double fraction = scaled - whole;
    if (std::fabs(fraction - 0.5) > 1e-5) {
      uint64_t units = static_cast<uint64_t>(whole) + (fraction > 0.5 ? 1 : 0);
      if (std::signbit(x)) *out++ = '-';  // printf keeps the sign of -0.0001 at %.2f: "-0.00"
      // Digits from the last, two at a time (half the divisions of one at a time).
      char digits[24];
      char* first = digits + sizeof digits;
      while (units >= 100) {
        first -= 2;
        std::memcpy(first, kDigitPairs + 2 * (units % 100), 2);
        units /= 100;
      }
      if (units >= 10) {
        first -= 2;
        std::memcpy(first, kDigitPairs + 2 * units, 2);
      } else {
        *--first = static_cast<char>('0' + units);
      }
      while (digits + sizeof digits - first <= decimals) *--first = '0';  // at least one digit before the point
      const long n = digits + sizeof digits - first;
      std::memcpy(out, first, static_cast<size_t>(n - decimals));
      out += n - decimals;
      if (decimals > 0) {
        *out++ = '.';
        std::memcpy(out, first + n - decimals, static_cast<size_t>(decimals));
        out += decimals;
      }
      return out;
    }
  }
  return std::to_chars(out, out + kMaxFixedChars, x, std::chars_format::fixed, decimals).ptr;
}

}  // namespace stipple
