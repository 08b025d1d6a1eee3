// Shared by vec3 and quat normalisation: scales a vector of 64-bit raw
// components by a power of two so its largest component lands in
// [2^29, 2^30], then multiplies by a reciprocal square root of the sum of
// squares (isqrt.h rsqrt_q30) and rounds once.
#pragma once

#include "fixed.h"

namespace mfp::core {

// Normalises the n components of v in place to Q16.16 (n = 3 or 4).
// Returns false when every component is zero.
bool normalize_components(int64_t *v, int n, int32_t *out);

// normalize_components' first step alone: v times a power of two (rounded half away from zero
// when it is a division) so that its largest component lies in [2^29, 2^30]. False when every
// component is zero.
bool scale_components(const int64_t *v, int n, int64_t *out);

// n / d rounded half away from zero, d > 0.
int64_t div_round(int64_t n, int64_t d);

}  // namespace mfp::core
