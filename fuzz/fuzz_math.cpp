// Fuzz target: fixed-point maths and conversions against double, within their stated bounds.
// - mfp_fixed_from_double / _from_float: v * 65536 rounded half away from zero, saturated, NaN -> 0
//   (exact); mfp_fixed_to_double exact; mfp_fixed_to_float the nearest float.
// - core mul: the exact product rounded (within half an ulp), or fix16_mul's overflow marker.
// - isqrt_round: within half a unit of the real square root.
// - sin_deg, cos_deg: within 1 ulp; tan_deg within trig.h's bounds, saturating at the poles.
// - normalize(vec3): each component within half an ulp of v / |v| (plus 2^-12 ulp, vec3.h).
#include <cmath>
#include <cstring>

#include <fuzzer/FuzzedDataProvider.h>

#include "math/fixed.h"
#include "math/isqrt.h"
#include "mfp.h"
#include "output_checks.h"
#include "math/trig.h"
#include "math/vec3.h"

namespace {

using fuzz::violation;
const double kUlp = 1.0 / 65536;

// x rounded half away from zero and clamped to int32 (x finite or infinite).
int32_t round_saturate(double x) {
    if (x >= 2147483647.0) return INT32_MAX;
    if (x <= -2147483648.0) return INT32_MIN;
    // std::round rounds half away from zero exactly. floor(|x| + 0.5), as this once read, does
    // not: for the largest double below 0.5 the sum rounds up to 1 (regressions/math/
    // just-below-half-an-ulp, where the library's 0 was right).
    return int32_t(std::round(x));  // |x| < 2^31
}

void conversions(FuzzedDataProvider &d) {
    const uint64_t bits = d.ConsumeIntegral<uint64_t>();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    const int32_t want = std::isnan(v) ? 0 : round_saturate(v * 65536);
    if (mfp_fixed_from_double(v) != want) violation("mfp_fixed_from_double", want);
    const uint32_t fbits = d.ConsumeIntegral<uint32_t>();
    float f;
    std::memcpy(&f, &fbits, sizeof f);
    const int32_t want_f = std::isnan(f) ? 0 : round_saturate(double(f) * 65536);
    if (mfp_fixed_from_float(f) != want_f) violation("mfp_fixed_from_float", want_f);
    const int32_t raw = d.ConsumeIntegral<int32_t>();
    if (mfp_fixed_to_double(raw) != raw * kUlp) violation("mfp_fixed_to_double", raw);
    if (mfp_fixed_to_float(raw) != float(raw * kUlp)) violation("mfp_fixed_to_float", raw);
}

void multiply(FuzzedDataProvider &d) {
    const int32_t a = d.ConsumeIntegral<int32_t>() >> d.ConsumeIntegralInRange<int>(0, 31);
    const int32_t b = d.ConsumeIntegral<int32_t>() >> d.ConsumeIntegralInRange<int>(0, 31);
    const double exact = double(a) * double(b) / 65536;  // relative error 2^-53
    const mfp::core::fx got = mfp::core::mul(a, b);
    if (std::fabs(exact) >= 2147483647.5) {
        if (got != fix16_overflow) violation("mul overflow not reported", got);
        return;
    }
    if (std::fabs(got - exact) > 0.5 + std::fabs(exact) * 0x1p-52) violation("mul not within half an ulp", got);
}

void square_root(FuzzedDataProvider &d) {
    const uint64_t v = d.ConsumeIntegral<uint64_t>() >> d.ConsumeIntegralInRange<int>(0, 63);
    const double root = std::sqrt(double(v));  // within 2^-20 of the true root for v < 2^64
    const double got = double(mfp::core::isqrt_round(v));
    if (std::fabs(got - root) > 0.5 + 1e-5) violation("isqrt_round not within half a unit", long(v >> 32));
}

void trigonometry(FuzzedDataProvider &d) {
    const mfp::core::fx degrees = d.ConsumeIntegral<int32_t>();
    const double radians = degrees * kUlp * (M_PI / 180);
    const double s = std::sin(radians), c = std::cos(radians), t = std::tan(radians);
    if (std::fabs(mfp::core::sin_deg(degrees) * kUlp - s) > kUlp * 1.0001) violation("sin_deg", degrees);
    if (std::fabs(mfp::core::cos_deg(degrees) * kUlp - c) > kUlp * 1.0001) violation("cos_deg", degrees);
    // tan_deg's bounds (trig.h): 1 ulp within 89 degrees of a multiple of 180, then 2e-5 relative.
    const mfp::core::fx tan = mfp::core::tan_deg(degrees);
    const int64_t reduced = ((int64_t(degrees) % (180 << 16)) + (180 << 16)) % (180 << 16);  // [0, 180)
    const bool near_zero = reduced <= (89 << 16) || reduced >= (91 << 16);
    if (std::fabs(t) < 32767) {
        const double error = std::fabs(tan * kUlp - t);
        if (near_zero ? error > kUlp * 1.0001 : error > 2e-5 * std::fabs(t) + kUlp) violation("tan_deg", degrees);
    } else if (reduced == (90 << 16)) {  // the pole itself: double's sign there is rounding noise
        if (tan != INT32_MAX && tan != INT32_MIN) violation("tan_deg at the pole does not saturate", degrees);
    } else if (std::fabs(t) > 32768 && tan != (t > 0 ? INT32_MAX : INT32_MIN)) {
        violation("tan_deg does not saturate", degrees);
    }
}

void normalisation(FuzzedDataProvider &d) {
    const int shift = d.ConsumeIntegralInRange<int>(0, 31);
    const mfp::core::vec3 v = {d.ConsumeIntegral<int32_t>() >> shift, d.ConsumeIntegral<int32_t>() >> shift,
                               d.ConsumeIntegral<int32_t>() >> shift};
    mfp::core::vec3 n;
    const bool ok = mfp::core::normalize(v, &n);
    if (v.x == 0 && v.y == 0 && v.z == 0) {
        if (ok) violation("a zero vector normalised", 0);
        return;
    }
    if (!ok) violation("a non-zero vector did not normalise", v.x);
    const double len = std::sqrt(double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z);
    const double want[3] = {v.x / len, v.y / len, v.z / len}, got[3] = {n.x * kUlp, n.y * kUlp, n.z * kUlp};
    for (int i = 0; i < 3; ++i)
        if (std::fabs(got[i] - want[i]) > kUlp * (0.5 + 1.0 / 4096)) {
            std::fprintf(stderr, "normalize(%d, %d, %d) = (%d, %d, %d)\n", v.x, v.y, v.z, n.x, n.y, n.z);
            violation("normalize not within half an ulp", i);
        }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *bytes, size_t size) {
    FuzzedDataProvider d(bytes, size);
    while (d.remaining_bytes() > 0) {
        switch (d.ConsumeIntegralInRange<int>(0, 4)) {
            case 0: conversions(d); break;
            case 1: multiply(d); break;
            case 2: square_root(d); break;
            case 3: trigonometry(d); break;
            default: normalisation(d); break;
        }
    }
    return 0;
}
