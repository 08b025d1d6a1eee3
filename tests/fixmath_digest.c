/* Digests of the libfixmath functions mfp and its tests call (fix16_div, fix16_mul, fix16_sadd,
 * fix16_ssub, fix16_smul), over dense and random inputs: one line per function, its XXH64 of every
 * result as little-endian bytes, and the number of inputs.
 *
 * Windows and WebAssembly have no libfixmath package, so make builds fix16.c there from Debian's
 * upstream source; tests/check-fixmath.sh runs this program built that way (under wine or node)
 * and built against the system's library natively, and requires the same lines. The inputs:
 * - dense: every pair with both operands in -2048..2048 raw (the smallest magnitudes, where
 *   rounding decides most results);
 * - edges: every pair of 64 values around the range's ends, 0, 1.0, the powers of two and 16.0
 *   (where fix16_div changes method);
 * - random: 4 M pairs of random magnitude (a random 32-bit value shifted right by 0..31) and
 *   sign, from a fixed xorshift seed. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define XXH_INLINE_ALL
#include <libfixmath/fix16.h>
#include <xxhash.h>

typedef fix16_t (*binary_fn)(fix16_t, fix16_t);

enum { kDense = 2048, kRandomPairs = 4 * 1000 * 1000, kEdgeCount = 64 };

/* Results are hashed in blocks: little-endian bytes, never raw memory. */
typedef struct {
    XXH64_state_t *state;
    unsigned char block[4096];
    size_t used;
    uint64_t count;
} digest;

static void digest_add(digest *d, fix16_t value) {
    const uint32_t v = (uint32_t)value;
    for (int i = 0; i < 4; ++i) d->block[d->used++] = (unsigned char)(v >> (8 * i));
    if (d->used == sizeof d->block) {
        XXH64_update(d->state, d->block, d->used);
        d->used = 0;
    }
    d->count++;
}

static uint64_t xorshift(uint64_t *s) {
    uint64_t x = *s;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return *s = x;
}

static int32_t random_operand(uint64_t *s) {
    const uint64_t r = xorshift(s);
    const uint32_t magnitude = (uint32_t)r >> (unsigned)((r >> 32) % 32);
    return (r >> 40) & 1 ? (int32_t)(0u - magnitude) : (int32_t)magnitude;
}

static void edges(int32_t *out) {
    int n = 0;
    const int32_t fixed[] = {INT32_MIN, INT32_MIN + 1, INT32_MAX, INT32_MAX - 1, 0, 1, -1,
                             0x10000, -0x10000, 0xFFFFF, 0x100000, 0x100001, -0x100000, 0x7FFF, 0x8000};
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; ++i) out[n++] = fixed[i];
    for (int bit = 1; n < kEdgeCount; bit += 2) {
        out[n++] = (int32_t)(1u << (bit % 31)) + 1;
        if (n < kEdgeCount) out[n++] = -(int32_t)(1u << (bit % 31)) - 1;
    }
}

static void run(const char *name, binary_fn f) {
    digest d = {XXH64_createState(), {0}, 0, 0};
    XXH64_reset(d.state, 0);
    for (int32_t a = -kDense; a <= kDense; ++a)
        for (int32_t b = -kDense; b <= kDense; ++b) digest_add(&d, f(a, b));
    int32_t e[kEdgeCount];
    edges(e);
    for (int i = 0; i < kEdgeCount; ++i)
        for (int j = 0; j < kEdgeCount; ++j) digest_add(&d, f(e[i], e[j]));
    uint64_t seed = 0x9E3779B97F4A7C15u;
    for (int i = 0; i < kRandomPairs; ++i) {
        const int32_t a = random_operand(&seed);
        digest_add(&d, f(a, random_operand(&seed)));
    }
    XXH64_update(d.state, d.block, d.used);
    printf("%s %016llx %llu\n", name, (unsigned long long)XXH64_digest(d.state), (unsigned long long)d.count);
    XXH64_freeState(d.state);
}

int main(void) {
    run("fix16_div", fix16_div);
    run("fix16_mul", fix16_mul);
    run("fix16_sadd", fix16_sadd);
    run("fix16_ssub", fix16_ssub);
    run("fix16_smul", fix16_smul);
    return 0;
}
