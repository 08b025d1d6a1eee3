// Fuzz target: the reference ground (mfp_ground_*) on its own. From the fuzzer's bytes it builds
// 1..8 planes, boxes, heightfields and meshes (ground_inputs.h), casts 1..64 rays and spheres,
// and checks, aborting with a message on the first violation:
// - every hit is one mfp's hit check accepts (mfp.h, mfp_hit): hit 1, distance within
//   0..max_distance, point within radius + 1/256 m of origin + direction * distance, normal
//   non-zero and not facing along the ray; a ray that must miss (radius negative or past
//   MFP_MAX_LENGTH, negative max_distance, zero direction) misses;
// - the hit is, bit for bit, the nearest of the shapes' own hits (each shape is on its own layer
//   and is cast alone) and reports that shape's velocity;
// - moving every shape and every origin by whole metres gives the same distance, normal and
//   velocity, and the point moved by exactly as much (the shape tests work relative to the
//   origin, so this holds bit for bit);
// - moving shapes by any delta and back restores every hit bit for bit;
// - every bad call is refused with a documented status and changes nothing.
#include <cstdio>
#include <cstring>
#include <vector>

#include "ground_inputs.h"

namespace {

using fuzz::cast;
using fuzz::expect_same;
using fuzz::fail;
using fuzz::FuzzedGround;
using fuzz::Hits;
using fuzz::Rays;
using fuzz::same;
using wide = __int128;  // exact products of raw values, as the contract's real-number rule needs

int64_t at(const mfp_vec3 &v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }
bool fits(int64_t v) { return v >= INT32_MIN && v <= INT32_MAX; }

bool must_miss(const mfp_ray &r) {
    const bool zero = r.direction.x == 0 && r.direction.y == 0 && r.direction.z == 0;
    return r.radius < 0 || r.radius > fuzz::kMaxLengthRaw || r.max_distance < 0 || zero;
}

// The contract of mfp_hit, in exact integers (raw units times 2^16, so nothing is rounded).
void check_hit(const mfp_ray &r, const mfp_hit &h, size_t probe) {
    if (h.hit == 0) return;
    if (h.hit != 1) fail("hit is neither 0 nor 1", h.hit);
    if (must_miss(r)) fail("a ray that must miss hit", long(probe));
    if (h.distance < 0 || h.distance > r.max_distance) fail("distance outside 0..max_distance", h.distance);
    wide off2 = 0, facing = 0;
    for (int i = 0; i < 3; ++i) {
        const wide centre = wide(at(r.origin, i)) * 65536 + wide(at(r.direction, i)) * h.distance;
        const wide off = wide(at(h.point, i)) * 65536 - centre;
        off2 += off * off;
        facing += wide(at(h.normal, i)) * at(r.direction, i);
    }
    const wide reach = (wide(r.radius) + MFP_FIXED_ONE / 256) * 65536;
    if (off2 > reach * reach)
        fail("point farther than radius + 1/256 m from origin + direction * distance", long(probe));
    if (h.normal.x == 0 && h.normal.y == 0 && h.normal.z == 0) fail("zero normal", long(probe));
    if (facing > 0) fail("normal faces along the ray", long(probe));
}

// Each shape cast alone (mask 1 << k) against the ground's hit: that must be, bit for bit, the
// own hit of a shape at the least distance (shapes at equal rounded distance may tie either way),
// and every own hit must report its shape's velocity.
void check_nearest(const FuzzedGround &fg, const Rays &rays, const Hits &hits) {
    std::vector<Hits> own;
    for (int k = 0; k < fg.count; ++k) {
        Rays alone = rays;
        for (mfp_ray &r : alone) r.layer_mask &= 1u << k;
        own.push_back(cast(fg, alone));
    }
    for (size_t i = 0; i < rays.size(); ++i) {
        check_hit(rays[i], hits[i], i);
        int64_t nearest = INT64_MAX;
        for (int k = 0; k < fg.count; ++k) {
            const mfp_hit &h = own[size_t(k)][i];
            check_hit(rays[i], h, i);
            if (!h.hit) continue;
            if (std::memcmp(&h.surface_velocity, &fg.velocity[k], sizeof h.surface_velocity) != 0)
                fail("surface_velocity is not the velocity of the shape hit", k);
            if (h.distance < nearest) nearest = h.distance;
        }
        bool found = nearest == INT64_MAX && !hits[i].hit;
        for (int k = 0; k < fg.count && !found; ++k)
            found = own[size_t(k)][i].hit && own[size_t(k)][i].distance == nearest && same(own[size_t(k)][i], hits[i]);
        if (!found) fail("the hit is not the nearest shape's own hit", long(i));
    }
}

// A bad call of each kind; each must be refused and change no hit.
void refuse_bad_calls(FuzzedDataProvider &d, FuzzedGround &fg, const Rays &rays, const Hits &hits) {
    const int count = d.ConsumeIntegralInRange<int>(0, 4);
    for (int n = 0; n < count; ++n) {
        int32_t shape = d.ConsumeBool() ? (d.ConsumeBool() ? -1 : fg.count) : d.ConsumeIntegral<int32_t>();
        if (shape >= 0 && shape < fg.count) shape = -1 - shape;  // no such shape
        mfp_vec3 v = fuzz::small_vector(d, 1);
        switch (d.ConsumeIntegralInRange<int>(0, 3)) {
            case 0: {  // a component past +-MFP_MAX_LENGTH, on shape 0 or on none
                v.y = d.ConsumeBool() ? d.ConsumeIntegralInRange<mfp_fixed>(fuzz::kMaxLengthRaw + 1, INT32_MAX)
                                      : d.ConsumeIntegralInRange<mfp_fixed>(INT32_MIN, -fuzz::kMaxLengthRaw - 1);
                const bool on_none = d.ConsumeBool();
                const mfp_status s = mfp_ground_set_velocity(fg.g, on_none ? shape : 0, v);
                if (s != (on_none ? MFP_ERR_INVALID_ARG : MFP_ERR_RANGE)) fail("a bad set_velocity was not refused", s);
                break;
            }
            case 1: {
                const bool null = d.ConsumeBool();
                const mfp_status s = mfp_ground_move_shape(null ? nullptr : fg.g, null ? 0 : shape, v);
                if (s != (null ? MFP_ERR_NULL : MFP_ERR_INVALID_ARG)) fail("a bad move_shape was not refused", s);
                break;
            }
            case 2:
                if (mfp_ground_set_velocity(nullptr, 0, v) != MFP_ERR_NULL)
                    fail("set_velocity(NULL) was not refused", 0);
                break;
            default: {  // the raycast's own bad arguments (a NULL, or a negative count): refused, no hit written
                Hits out = hits;
                const int32_t n_rays =
                    d.ConsumeBool() ? -d.ConsumeIntegralInRange<int32_t>(1, INT32_MAX) : int32_t(rays.size());
                const int null = d.ConsumeIntegralInRange<int>(n_rays < 0 ? -1 : 0, 2);
                const int32_t r =
                    mfp_ground_raycast(null == 0 ? nullptr : rays.data(), null == 1 ? nullptr : out.data(), n_rays,
                                       null == 2 ? nullptr : fg.g);
                if (r == 0) fail("a bad raycast call returned 0", null);
                expect_same(out, hits, "a refused raycast wrote a hit");
            }
        }
    }
    expect_same(cast(fg, rays), hits, "a refused call changed a hit");
}

// Moves every shape by delta. False, with every shape where it was, when one move is refused.
bool move_all(FuzzedGround &fg, mfp_vec3 delta) {
    for (int k = 0; k < fg.count; ++k) {
        const mfp_status s = mfp_ground_move_shape(fg.g, k, delta);
        if (s == MFP_OK) continue;
        if (s != MFP_ERR_RANGE) fail("a move_shape's status is not MFP_ERR_RANGE", s);
        for (int j = 0; j < k; ++j)
            if (mfp_ground_move_shape(fg.g, j, {-delta.x, -delta.y, -delta.z}) != MFP_OK)
                fail("a moved shape could not move back", j);
        return false;
    }
    return true;
}

// Every shape and every origin moved by the same whole metres: the same hits, points moved too.
void check_translation(FuzzedDataProvider &d, FuzzedGround &fg, const Rays &rays, const Hits &hits) {
    const int32_t range = d.ConsumeIntegralInRange<int>(0, 7) == 0 ? 32767 : 16;
    const mfp_vec3 delta = {d.ConsumeIntegralInRange<int32_t>(-range, range) * MFP_FIXED_ONE,
                            d.ConsumeIntegralInRange<int32_t>(-range, range) * MFP_FIXED_ONE,
                            d.ConsumeIntegralInRange<int32_t>(-range, range) * MFP_FIXED_ONE};
    if (!move_all(fg, delta)) return expect_same(cast(fg, rays), hits, "a refused move changed a hit");
    Rays moved = rays;
    std::vector<bool> comparable(rays.size());
    for (size_t i = 0; i < rays.size(); ++i) {
        mfp_ray &r = moved[i];
        comparable[i] = fits(int64_t(r.origin.x) + delta.x) && fits(int64_t(r.origin.y) + delta.y) &&
                        fits(int64_t(r.origin.z) + delta.z);
        if (comparable[i]) r.origin = {r.origin.x + delta.x, r.origin.y + delta.y, r.origin.z + delta.z};
    }
    const Hits after = cast(fg, moved);
    for (size_t i = 0; i < rays.size(); ++i) {
        check_hit(moved[i], after[i], i);
        // A hit whose point would leave Q16.16 on the other side is a miss there: not comparable.
        const mfp_hit &a = hits[i], &b = after[i];
        const bool a_fits = !a.hit || (fits(int64_t(a.point.x) + delta.x) && fits(int64_t(a.point.y) + delta.y) &&
                                       fits(int64_t(a.point.z) + delta.z));
        const bool b_fits = !b.hit || (fits(int64_t(b.point.x) - delta.x) && fits(int64_t(b.point.y) - delta.y) &&
                                       fits(int64_t(b.point.z) - delta.z));
        if (!comparable[i] || !a_fits || !b_fits) continue;
        mfp_hit expected = a;
        if (a.hit) expected.point = {a.point.x + delta.x, a.point.y + delta.y, a.point.z + delta.z};
        if (!same(b, expected)) fail("moving the ground and the origin by whole metres changed a hit", long(i));
    }
    if (!move_all(fg, {-delta.x, -delta.y, -delta.z})) fail("the ground could not move back", 0);
    expect_same(cast(fg, rays), hits, "moving the ground by whole metres and back changed a hit");
}

// Some shapes moved by any deltas (each refused move changing nothing), checked there, then
// moved back: every hit as it was, bit for bit.
void check_move_and_back(FuzzedDataProvider &d, FuzzedGround &fg, const Rays &rays, const Hits &hits) {
    std::vector<mfp_vec3> moved_by(size_t(fg.count), mfp_vec3{0, 0, 0});
    std::vector<bool> moved(size_t(fg.count));
    for (int k = 0; k < fg.count; ++k) {
        if (!d.ConsumeBool()) continue;
        const mfp_vec3 delta = d.ConsumeIntegralInRange<int>(0, 7) == 0
                                   ? mfp_vec3{d.ConsumeIntegralInRange<mfp_fixed>(-INT32_MAX, INT32_MAX),
                                              d.ConsumeIntegralInRange<mfp_fixed>(-INT32_MAX, INT32_MAX),
                                              d.ConsumeIntegralInRange<mfp_fixed>(-INT32_MAX, INT32_MAX)}
                                   : fuzz::small_vector(d, 5);
        const Hits before = cast(fg, rays);
        const mfp_status s = mfp_ground_move_shape(fg.g, k, delta);
        if (s == MFP_OK)
            moved_by[size_t(k)] = delta, moved[size_t(k)] = true;
        else if (s != MFP_ERR_RANGE)
            fail("a move_shape's status is not MFP_ERR_RANGE", s);
        else
            expect_same(cast(fg, rays), before, "a refused move changed a hit");
    }
    check_nearest(fg, rays, cast(fg, rays));
    for (int k = fg.count - 1; k >= 0; --k) {
        const mfp_vec3 &m = moved_by[size_t(k)];
        // Not one that never moved: a box may reach out of the world, and then no move is allowed.
        if (moved[size_t(k)] && mfp_ground_move_shape(fg.g, k, {-m.x, -m.y, -m.z}) != MFP_OK)
            fail("a moved shape could not move back", k);
    }
    expect_same(cast(fg, rays), hits, "moving shapes and back changed a hit");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *bytes, size_t size) {
    FuzzedDataProvider d(bytes, size);
    FuzzedGround fg;
    if (mfp_ground_create(nullptr, &fg.g) != MFP_OK) fail("ground_create failed", 0);
    fuzz::build_ground(d, fg);
    Rays rays(d.ConsumeIntegralInRange<size_t>(1, 64));
    for (mfp_ray &r : rays) r = fuzz::ray(d, fg);
    const Hits hits = cast(fg, rays);
    check_nearest(fg, rays, hits);
    refuse_bad_calls(d, fg, rays, hits);
    check_translation(d, fg, rays, hits);
    check_move_and_back(d, fg, rays, hits);
    mfp_ground_destroy(fg.g);
    return 0;
}
