// Integer square roots, correctly rounded, with no tables and no state.
//
// The vector code takes lengths of Q32.32 sums of squares: the square root of
// a Q32.32 value is a Q16.16 value, so isqrt_round(sum) is a length with one
// rounding. This stands in for no libfixmath function (fix16_sqrt takes a
// Q16.16 argument and is not correctly rounded at halves; we never call it).
#pragma once

#include <stdint.h>

namespace mfp::core {

// floor(sqrt(v)) for every 64-bit v.
uint32_t isqrt_floor(uint64_t v);

// sqrt(v) rounded to the nearest integer (exact halves cannot occur).
// Returns a 33-bit value for v near 2^64, hence uint64_t.
uint64_t isqrt_round(uint64_t v);

}  // namespace mfp::core
