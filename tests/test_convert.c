/* The C layer's float/double <-> Q16.16 conversions (mfp.h "conversion").
 *
 * The library converts by bit manipulation. The oracle here is ordinary
 * double arithmetic, which is exact for everything it is used for: scaling by
 * 65536 or 1/65536 is exact (no double in play underflows or loses bits when
 * scaled up; a raw int32 over 65536 is exact), round_half_away (below:
 * floor and an exact subtraction, not libm's round()) is exact and rounds
 * halves away from zero, and (float) of an exact double rounds once,
 * to nearest even. (That needs IEEE double evaluation and round-to-nearest,
 * as on x86-64 SSE and the other targets; x87's wider intermediates change
 * none of these exact results. Do not build this test with -ffast-math: the
 * library does not care, but the oracle's isnan and rounding would.)
 *
 * Mismatches are counted and the first few printed, then asserted to be
 * zero, so every sweep can fail. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mfp.h"

/* ------------------------------------------------------------ utilities */

static uint64_t rng_state;

static uint64_t rng_next(void) { /* splitmix64 */
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static uint64_t dbits(double d) {
    uint64_t b;
    memcpy(&b, &d, sizeof b);
    return b;
}
static double from_dbits(uint64_t b) {
    double d;
    memcpy(&d, &b, sizeof d);
    return d;
}
static uint32_t fbits(float f) {
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}
static float from_fbits(uint32_t b) {
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

/* x rounded to an integer, halves away from zero, exactly. Not C99 round():
 * mingw-w64's rounds 0.49999999999999994 (the largest double below one half)
 * up to 1, as floor(x + 0.5) would. floor is exact, and so is |x| - floor(|x|):
 * a double's fractional part is itself a double. */
static double round_half_away(double x) {
    const double a = fabs(x);
    double r = floor(a);
    if (a - r >= 0.5) r += 1.0;
    return copysign(r, x);
}

/* round_half_away(x) saturated to int32; NaN -> 0. */
static int32_t oracle_round_sat(double x) {
    double r;
    if (isnan(x)) return 0;
    r = round_half_away(x);
    if (r >= 2147483647.0) return INT32_MAX;
    if (r <= -2147483648.0) return INT32_MIN;
    return (int32_t)r;
}
static int32_t oracle_from_double(double v) { return oracle_round_sat(v * 65536.0); }
static int32_t oracle_from_float(float v) { return oracle_round_sat((double)v * 65536.0); }
/* Would saturate, or is not finite: the checked variant's MFP_ERR_RANGE. */
static int oracle_out_of_range(double v) {
    double r;
    if (isnan(v) || isinf(v)) return 1;
    r = round_half_away(v * 65536.0);
    return r > 2147483647.0 || r < -2147483648.0;
}
static double oracle_to_double(int32_t v) { return (double)v / 65536.0; }
static float oracle_to_float(int32_t v) { return (float)((double)v / 65536.0); }

static long mismatches;

static void report(const char *what, const char *fmt, ...) {
    if (mismatches++ < 10) {
        va_list ap;
        va_start(ap, fmt);
        fprintf(stderr, "MISMATCH %s: ", what);
        vfprintf(stderr, fmt, ap);
        fprintf(stderr, "\n");
        va_end(ap);
    }
}

/* Every check on one double. */
static void check_double(double v) {
    int32_t want = oracle_from_double(v);
    int32_t got = mfp_fixed_from_double(v);
    int32_t out = 0x5A5A5A5A;
    mfp_status st;
    if (got != want)
        report("from_double", "v=%a (bits %016llx): want %ld got %ld", v, (unsigned long long)dbits(v),
               (long)want, (long)got);
    st = mfp_fixed_from_double_checked(v, &out);
    if (oracle_out_of_range(v)) {
        if (st != MFP_ERR_RANGE || out != 0x5A5A5A5A)
            report("from_double_checked", "v=%a: want RANGE, out untouched; got %ld, out %ld", v, (long)st,
                   (long)out);
    } else if (st != MFP_OK || out != want) {
        report("from_double_checked", "v=%a: want OK %ld; got %ld, out %ld", v, (long)want, (long)st, (long)out);
    }
}

static void check_float(float v) {
    int32_t want = oracle_from_float(v);
    int32_t got = mfp_fixed_from_float(v);
    if (got != want)
        report("from_float", "v=%a (bits %08lx): want %ld got %ld", (double)v, (unsigned long)fbits(v), (long)want,
               (long)got);
}

/* Every check on one raw fixed value, round trips included. */
static void check_raw(int32_t v) {
    double d = mfp_fixed_to_double(v);
    float f = mfp_fixed_to_float(v);
    double want_d = oracle_to_double(v);
    float want_f = oracle_to_float(v);
    int32_t back = 0x5A5A5A5A;
    if (dbits(d) != dbits(want_d))
        report("to_double", "v=%ld: want %a got %a", (long)v, want_d, d);
    if (fbits(f) != fbits(want_f))
        report("to_float", "v=%ld: want %a got %a", (long)v, (double)want_f, (double)f);
    if (mfp_fixed_from_double(d) != v)
        report("double round trip", "v=%ld: got %ld", (long)v, (long)mfp_fixed_from_double(d));
    if (mfp_fixed_from_double_checked(d, &back) != MFP_OK || back != v)
        report("checked round trip", "v=%ld: got %ld", (long)v, (long)back);
    /* float keeps 24 bits: the round trip is the identity below 2^24 raw,
       and the correctly rounded float's conversion above. */
    {
        int32_t fb = mfp_fixed_from_float(f);
        int32_t want_fb = (v > -(1 << 24) && v < (1 << 24)) ? v : oracle_from_float(want_f);
        if (fb != want_fb) report("float round trip", "v=%ld: want %ld got %ld", (long)v, (long)want_fb, (long)fb);
    }
    check_double(d);
    check_float(f);
}

/* ------------------------------------------------------- literal values */

static void test_from_double_literals(void **state) {
    static const struct {
        double v;
        int32_t want;
        mfp_status checked;
    } cases[] = {
        {0.0, 0, MFP_OK},
        {-0.0, 0, MFP_OK},
        {1.0, 65536, MFP_OK},
        {-1.0, -65536, MFP_OK},
        {0x1p-17, 1, MFP_OK},                  /* 0.5 ulp: away from zero */
        {-0x1p-17, -1, MFP_OK},
        {0x1.fffffffffffffp-18, 0, MFP_OK},    /* just below 0.5 ulp */
        {-0x1.fffffffffffffp-18, 0, MFP_OK},
        {0x1.0000000000001p-17, 1, MFP_OK},
        {0x1.8p-16, 2, MFP_OK},                /* 1.5 ulp */
        {-0x1.8p-16, -2, MFP_OK},
        {0x1.4p-15, 3, MFP_OK},                /* 2.5 ulp: not to even */
        {-0x1.4p-15, -3, MFP_OK},
        {0.1, 6554, MFP_OK},                   /* 6553.6 */
        {-0.1, -6554, MFP_OK},
        {32767.0, 32767 * 65536, MFP_OK},
        {0x1.fffffffp+14, INT32_MAX - 3, MFP_OK},     /* (2^31 - 4) / 2^16 */
        {0x1.fffffffcp+14, INT32_MAX, MFP_OK},        /* (2^31 - 1) / 2^16 */
        {2147483647.0 / 65536.0, INT32_MAX, MFP_OK},
        {2147483647.25 / 65536.0, INT32_MAX, MFP_OK},
        {0x1.fffffffdfffffp+14, INT32_MAX, MFP_OK},  /* just below (2^31 - 0.5) / 2^16 */
        {2147483647.5 / 65536.0, INT32_MAX, MFP_ERR_RANGE}, /* rounds to 2^31 */
        {32768.0, INT32_MAX, MFP_ERR_RANGE},
        {-32768.0, INT32_MIN, MFP_OK},
        {-2147483648.25 / 65536.0, INT32_MIN, MFP_OK},
        {-0x1.00000000fffffp+15, INT32_MIN, MFP_OK}, /* just above -(2^31 + 0.5) / 2^16 */
        {-2147483648.5 / 65536.0, INT32_MIN, MFP_ERR_RANGE},
        {-32769.0, INT32_MIN, MFP_ERR_RANGE},
        {0x1p52, INT32_MAX, MFP_ERR_RANGE},
        {-0x1p63, INT32_MIN, MFP_ERR_RANGE},
        {1e300, INT32_MAX, MFP_ERR_RANGE},
        {-1e300, INT32_MIN, MFP_ERR_RANGE},
        {DBL_MAX, INT32_MAX, MFP_ERR_RANGE},
        {-DBL_MAX, INT32_MIN, MFP_ERR_RANGE},
        {DBL_MIN, 0, MFP_OK},
        {-DBL_MIN, 0, MFP_OK},
        {0x1p-1074, 0, MFP_OK},                /* smallest subnormal */
        {-0x1p-1074, 0, MFP_OK},
        {0x0.fffffffffffffp-1022, 0, MFP_OK},  /* largest subnormal */
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        int32_t out = 0x5A5A5A5A;
        mfp_status st = mfp_fixed_from_double_checked(cases[i].v, &out);
        int32_t want = cases[i].want;
        if (mfp_fixed_from_double(cases[i].v) != want || st != cases[i].checked ||
            out != (st == MFP_OK ? want : 0x5A5A5A5A)) {
            fprintf(stderr, "case %zu: v=%a want %ld/%ld got %ld/%ld out %ld\n", i, cases[i].v, (long)want,
                    (long)cases[i].checked, (long)mfp_fixed_from_double(cases[i].v), (long)st, (long)out);
            fail();
        }
        /* The literal table and the oracle agree too. */
        assert_int_equal(oracle_from_double(cases[i].v), want);
        assert_int_equal(oracle_out_of_range(cases[i].v), cases[i].checked == MFP_ERR_RANGE);
    }
}

static void test_non_finite(void **state) {
    static const uint64_t nans[] = {
        0x7FF8000000000000ull, 0xFFF8000000000000ull, 0x7FF0000000000001ull, 0xFFF0000000000001ull,
        0x7FF4000000000000ull, 0x7FFFFFFFFFFFFFFFull, 0xFFFFFFFFFFFFFFFFull, 0x7FF0000080000000ull,
        0x7FF00000FFFFFFFFull, 0x7FF8000000000001ull,
    };
    static const uint32_t fnans[] = {
        0x7FC00000u, 0xFFC00000u, 0x7F800001u, 0xFF800001u, 0x7FA00000u, 0x7FFFFFFFu, 0xFFFFFFFFu, 0x7F800100u,
    };
    size_t i;
    int32_t out;
    (void)state;
    for (i = 0; i < sizeof nans / sizeof nans[0]; ++i) {
        double v = from_dbits(nans[i]);
        out = 77;
        assert_int_equal(mfp_fixed_from_double(v), 0);
        assert_int_equal(mfp_fixed_from_double_checked(v, &out), MFP_ERR_RANGE);
        assert_int_equal(out, 77);
    }
    for (i = 0; i < sizeof fnans / sizeof fnans[0]; ++i) assert_int_equal(mfp_fixed_from_float(from_fbits(fnans[i])), 0);
    /* Random NaN payloads, both signs. */
    for (i = 0; i < 20000; ++i) {
        uint64_t payload = rng_next() & 0x000FFFFFFFFFFFFFull;
        uint32_t fpayload = (uint32_t)rng_next() & 0x007FFFFFu;
        if (!payload) payload = 1;
        if (!fpayload) fpayload = 1;
        out = 77;
        assert_int_equal(mfp_fixed_from_double(from_dbits(0x7FF0000000000000ull | payload | (rng_next() << 63))), 0);
        assert_int_equal(mfp_fixed_from_double_checked(from_dbits(0x7FF0000000000000ull | payload), &out),
                         MFP_ERR_RANGE);
        assert_int_equal(out, 77);
        assert_int_equal(mfp_fixed_from_float(from_fbits(0x7F800000u | fpayload | ((uint32_t)rng_next() << 31))), 0);
    }
    assert_int_equal(mfp_fixed_from_double(INFINITY), INT32_MAX);
    assert_int_equal(mfp_fixed_from_double(-INFINITY), INT32_MIN);
    assert_int_equal(mfp_fixed_from_float(INFINITY), INT32_MAX);
    assert_int_equal(mfp_fixed_from_float(-INFINITY), INT32_MIN);
    out = 77;
    assert_int_equal(mfp_fixed_from_double_checked(INFINITY, &out), MFP_ERR_RANGE);
    assert_int_equal(mfp_fixed_from_double_checked(-INFINITY, &out), MFP_ERR_RANGE);
    assert_int_equal(out, 77);
}

static void test_checked_null(void **state) {
    int32_t out = 3;
    (void)state;
    assert_int_equal(mfp_fixed_from_double_checked(1.0, NULL), MFP_ERR_NULL);
    assert_int_equal(mfp_fixed_from_double_checked(0.0, NULL), MFP_ERR_NULL);
    assert_int_equal(mfp_fixed_from_double_checked(-32768.0, NULL), MFP_ERR_NULL);
    assert_int_equal(mfp_fixed_from_double_checked(1.0, &out), MFP_OK);
    assert_int_equal(out, 65536);
}

static void test_from_float_literals(void **state) {
    (void)state;
    assert_int_equal(mfp_fixed_from_float(0.0f), 0);
    assert_int_equal(mfp_fixed_from_float(-0.0f), 0);
    assert_int_equal(mfp_fixed_from_float(1.0f), 65536);
    assert_int_equal(mfp_fixed_from_float(-2.5f), -163840);
    assert_int_equal(mfp_fixed_from_float(0x1p-17f), 1);
    assert_int_equal(mfp_fixed_from_float(-0x1p-17f), -1);
    assert_int_equal(mfp_fixed_from_float(0x1.fffffep-18f), 0);
    assert_int_equal(mfp_fixed_from_float(0x1.4p-15f), 3);
    assert_int_equal(mfp_fixed_from_float(-0x1.4p-15f), -3);
    assert_int_equal(mfp_fixed_from_float(0.1f), 6554); /* 0.1f * 65536 = 6553.600...1 */
    assert_int_equal(mfp_fixed_from_float(32767.998f), INT32_MAX - 127); /* 0x1.fffffep14 -> 2^31 - 128 */
    assert_int_equal(mfp_fixed_from_float(32768.0f), INT32_MAX);
    assert_int_equal(mfp_fixed_from_float(-32768.0f), INT32_MIN);
    assert_int_equal(mfp_fixed_from_float(-32768.004f), INT32_MIN);
    assert_int_equal(mfp_fixed_from_float(FLT_MAX), INT32_MAX);
    assert_int_equal(mfp_fixed_from_float(-FLT_MAX), INT32_MIN);
    assert_int_equal(mfp_fixed_from_float(FLT_MIN), 0);
    assert_int_equal(mfp_fixed_from_float(0x1p-149f), 0);
    assert_int_equal(mfp_fixed_from_float(-0x1p-149f), 0);
    /* 123.456f = 16181625 * 2^-17: times 65536 an exact half, away from zero */
    assert_int_equal(mfp_fixed_from_float(123.456f), 8090813);
}

static void test_to_literals(void **state) {
    (void)state;
    assert_true(dbits(mfp_fixed_to_double(0)) == 0); /* +0.0 */
    assert_true(fbits(mfp_fixed_to_float(0)) == 0);
    assert_true(mfp_fixed_to_double(65536) == 1.0);
    assert_true(mfp_fixed_to_double(1) == 0x1p-16);
    assert_true(mfp_fixed_to_double(-1) == -0x1p-16);
    assert_true(mfp_fixed_to_double(INT32_MIN) == -32768.0);
    assert_true(mfp_fixed_to_double(INT32_MAX) == 32767.9999847412109375);
    assert_true(mfp_fixed_to_float(INT32_MAX) == 32768.0f);             /* rounds up into the next binade */
    assert_true(mfp_fixed_to_float(INT32_MIN) == -32768.0f);
    assert_true(mfp_fixed_to_float(0x01000001) == 256.0f);              /* tie below: to even (down) */
    assert_true(mfp_fixed_to_float(0x01000003) == 0x1.000004p+8f);      /* tie: to even (up) */
    assert_true(mfp_fixed_to_float(0x01000002) == 0x1.000002p+8f);      /* exact */
    assert_true(mfp_fixed_to_float(0x02000003) == 0x1.000002p+9f);      /* 3/4 ulp: up */
    assert_true(mfp_fixed_to_float(0x02000001) == 512.0f);              /* 1/4 ulp: down */
    assert_true(mfp_fixed_to_float(-0x01000003) == -0x1.000004p+8f);
    assert_true(mfp_fixed_to_float(6554) == (float)(6554.0 / 65536.0));
}

/* ------------------------------------------------------------- sweeps */

/* Every raw value stepping by a prime over the whole int32 range, plus the
   neighbourhoods of 0, the extremes, powers of two and float rounding
   boundaries. */
static void test_raw_sweep(void **state) {
    int64_t v;
    int i, k;
    (void)state;
    mismatches = 0;
    for (v = INT32_MIN; v <= INT32_MAX; v += 2053) check_raw((int32_t)v);
    for (v = INT32_MAX; v >= INT32_MIN; v -= 65521) check_raw((int32_t)v);
    for (i = -70000; i <= 70000; ++i) check_raw(i);
    for (i = 0; i < 4096; ++i) {
        check_raw(INT32_MIN + i);
        check_raw(INT32_MAX - i);
    }
    for (k = 0; k < 31; ++k) {
        int64_t p = (int64_t)1 << k;
        for (i = -300; i <= 300; ++i) {
            int64_t a = p + i, b = -p + i;
            if (a >= INT32_MIN && a <= INT32_MAX) check_raw((int32_t)a);
            if (b >= INT32_MIN && b <= INT32_MAX) check_raw((int32_t)b);
        }
    }
    for (i = 0; i < 300000; ++i) check_raw((int32_t)(uint32_t)rng_next());
    assert_int_equal(mismatches, 0);
}

/* Uniformly random bit patterns: mostly huge or tiny magnitudes, plus
   NaNs, infinities and subnormals. */
static void test_random_bits(void **state) {
    int i;
    uint64_t b;
    (void)state;
    mismatches = 0;
    for (i = 0; i < 400000; ++i) {
        check_double(from_dbits(rng_next()));
        check_float(from_fbits((uint32_t)rng_next()));
    }
    /* Every 2^32 float bit pattern stepping by a prime. */
    for (b = 0; b <= 0xFFFFFFFFull; b += 4001) check_float(from_fbits((uint32_t)b));
    /* Subnormals and zeros. */
    for (i = 0; i < 20000; ++i) {
        uint64_t m = rng_next() & 0x000FFFFFFFFFFFFFull;
        check_double(from_dbits(m));
        check_double(from_dbits(m | 0x8000000000000000ull));
        check_float(from_fbits((uint32_t)m & 0x007FFFFFu));
        check_float(from_fbits(((uint32_t)m & 0x007FFFFFu) | 0x80000000u));
    }
    /* Every double exponent, random mantissa: the exponent boundaries. */
    for (b = 0; b < 2048; ++b) {
        for (i = 0; i < 16; ++i) {
            uint64_t m = (i == 0) ? 0 : (i == 1) ? 0x000FFFFFFFFFFFFFull : (rng_next() & 0x000FFFFFFFFFFFFFull);
            check_double(from_dbits((b << 52) | m));
            check_double(from_dbits((b << 52) | m | 0x8000000000000000ull));
            if (b < 256) {
                uint32_t fm = (uint32_t)m & 0x007FFFFFu;
                if (i == 1) fm = 0x007FFFFFu;
                check_float(from_fbits(((uint32_t)b << 23) | fm));
                check_float(from_fbits(((uint32_t)b << 23) | fm | 0x80000000u));
            }
        }
    }
    assert_int_equal(mismatches, 0);
}

/* Values in and around the representable range, exact halves and their
   neighbours one ulp either side, and the saturation boundaries. */
static void test_in_range_values(void **state) {
    int i, j;
    (void)state;
    mismatches = 0;
    for (i = 0; i < 300000; ++i) {
        /* raw in about +-2^32, with a random fraction of random width */
        int64_t k = (int64_t)(rng_next() >> 31) - ((int64_t)1 << 32);
        int width = (int)(rng_next() % 40);
        double frac = (double)(rng_next() >> (64 - width - 1)) / (double)((uint64_t)1 << width) / 2.0;
        double x = (double)k + frac;
        double v = x / 65536.0;
        check_double(v);
        check_double(nextafter(v, INFINITY));
        check_double(nextafter(v, -INFINITY));
        check_float((float)v);
        check_float(nextafterf((float)v, INFINITY));
        check_float(nextafterf((float)v, -INFINITY));
    }
    /* Exact halves, small and large, and one ulp either side. */
    for (i = 0; i < 200000; ++i) {
        int64_t k = (int64_t)(rng_next() >> 31) - ((int64_t)1 << 32);
        double v;
        if (i & 1) k >>= (int)(rng_next() % 32);
        v = ((double)k + 0.5) / 65536.0;
        check_double(v);
        check_double(nextafter(v, INFINITY));
        check_double(nextafter(v, -INFINITY));
        if (k > -(1 << 23) && k < (1 << 23)) {
            float f = (float)v; /* exact */
            check_float(f);
            check_float(nextafterf(f, INFINITY));
            check_float(nextafterf(f, -INFINITY));
        }
    }
    /* Near +-32768 (raw +-2^31): every representable neighbourhood. */
    {
        static const double centers[] = {2147483647.5, 2147483647.0, 2147483648.0, -2147483648.5, -2147483648.0,
                                         -2147483649.0, 2147483646.5, -2147483647.5};
        for (i = 0; i < (int)(sizeof centers / sizeof centers[0]); ++i) {
            double up = centers[i] / 65536.0, down = up;
            for (j = 0; j < 3000; ++j) {
                check_double(up);
                check_double(down);
                up = nextafter(up, INFINITY);
                down = nextafter(down, -INFINITY);
            }
        }
        for (i = 0; i < 2; ++i) {
            float up = i ? -32768.0f : 32768.0f, down = up;
            for (j = 0; j < 3000; ++j) {
                check_float(up);
                check_float(down);
                up = nextafterf(up, INFINITY);
                down = nextafterf(down, -INFINITY);
            }
        }
    }
    /* Every float in [64, 256), where raw values have exact halves, in steps of 7. */
    {
        uint32_t b;
        for (b = fbits(64.0f); b < fbits(256.0f); b += 7) {
            check_float(from_fbits(b));
            check_float(from_fbits(b | 0x80000000u));
        }
    }
    assert_int_equal(mismatches, 0);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_from_double_literals), cmocka_unit_test(test_non_finite),
        cmocka_unit_test(test_checked_null),         cmocka_unit_test(test_from_float_literals),
        cmocka_unit_test(test_to_literals),          cmocka_unit_test(test_raw_sweep),
        cmocka_unit_test(test_random_bits),          cmocka_unit_test(test_in_range_values),
    };
    rng_state = 0x6D66702D636F6E76ull; /* fixed seed: reproducible */
    return cmocka_run_group_tests(tests, NULL, NULL);
}
