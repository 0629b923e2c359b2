#pragma once
// Decimal text -> binary32 for the console's numbers, without libc's strtof
// (newlib's pulls in its multi-precision code and malloc) and without double
// arithmetic (soft-float on the Cortex-M4F).
//
// Syntax (the standard decimal float, whole word): optional sign, digits with
// an optional fraction (1, 1., 1.5, .5), optional exponent e or E with an
// optional sign and digits (2.5E2, 1e-3). Nothing else: no nan, inf, hex,
// thousands separators or trailing characters.
//
// Rounding: to nearest, ties to even, from the first 19 significant digits
// (the rest only as "more than shown") scaled by 10^e in 64-bit fixed point,
// truncating at most once per power of ten. That is strtof's answer unless
// the exact value lies within about 2^-55 (relative) of a point halfway
// between two floats, where it may be one unit in the last place off: in
// practice only such a halfway point written out with more than 19
// significant digits (tests/fc_firmware/console/decimal_test.cpp checks
// against strtof: every float's %.9g text, random decimals of up to 40
// digits, halfway points of up to 19 digits).
#include <cstddef>
#include <cstdint>

namespace fc::console {

enum class DecimalStatus : uint8_t {
  ok,
  not_decimal,   // not the syntax above
  out_of_range,  // magnitude above FLT_MAX once rounded
  too_small,     // not zero, but below FLT_MIN (it would lose digits or become 0)
};

// Parses exactly s[0, n); out is written only when ok.
DecimalStatus parse_decimal(const char* s, size_t n, float& out);

}  // namespace fc::console
