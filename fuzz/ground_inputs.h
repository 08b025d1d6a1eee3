// The ground under test of the reference-ground fuzzer (fuzz_ground.cpp): shapes, velocities and
// rays chosen by the fuzzer (coordinates mostly within a few metres of the origin, sometimes at
// the edge of the world or anywhere in int32; now and then a call that must be refused: a bad
// layer, size, count, index, pointer or rotation), and the building of the ground from them, in
// which every refused add is checked to change nothing.
#ifndef MFP_FUZZ_GROUND_INPUTS_H
#define MFP_FUZZ_GROUND_INPUTS_H

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "fuzzed_inputs.h"

namespace fuzz {

constexpr int kMaxShapes = 8;
constexpr mfp_fixed kMaxLengthRaw = mfp_fixed(MFP_MAX_LENGTH) * MFP_FIXED_ONE;
constexpr mfp_fixed kWorldRaw = mfp_fixed(MFP_MAX_COORDINATE) * MFP_FIXED_ONE;

// A ground under test. Shape k is on layer k, so a ray with mask 1 << k sees it alone, and has a
// velocity no other shape has, so a hit's surface_velocity names the shape it came from.
struct FuzzedGround {
    mfp_ground *g = nullptr;
    int count = 0;
    mfp_vec3 velocity[kMaxShapes] = {};
    std::vector<mfp_vec3> edges;  // directions along the shapes' edges and faces, any length
};

// A coordinate: within +-4 m, at the edge of the world, or any int32.
inline mfp_fixed coordinate(FuzzedDataProvider &d) {
    switch (d.ConsumeIntegralInRange<int>(0, 15)) {
        case 0: return any_fixed(d);
        case 1: {  // both signs, within 4 m of the edge
            const mfp_fixed inside = kWorldRaw - d.ConsumeIntegralInRange<mfp_fixed>(0, 4 * MFP_FIXED_ONE);
            return d.ConsumeBool() ? inside : -inside;
        }
        default: return fixed_in(d, -4, 4);
    }
}
inline mfp_vec3 point(FuzzedDataProvider &d) { return {coordinate(d), coordinate(d), coordinate(d)}; }
inline mfp_vec3 small_vector(FuzzedDataProvider &d, double m) {
    return {fixed_in(d, -m, m), fixed_in(d, -m, m), fixed_in(d, -m, m)};
}

// The next shape's layer (its index), or 1 time in 16 one that must be refused.
inline int32_t layer(FuzzedDataProvider &d, const FuzzedGround &fg, bool *bad) {
    if (d.ConsumeIntegralInRange<int>(0, 15) != 0) return fg.count;
    *bad = true;
    return d.ConsumeBool() ? -d.ConsumeIntegralInRange<int32_t>(1, INT32_MAX)
                           : d.ConsumeIntegralInRange<int32_t>(32, INT32_MAX);
}

inline mfp_status add_plane(FuzzedDataProvider &d, FuzzedGround &fg, bool *bad) {
    const mfp_vec3 p = point(d);
    const mfp_vec3 n = d.ConsumeIntegralInRange<int>(0, 7) == 0 ? mfp_vec3{any_fixed(d), any_fixed(d), any_fixed(d)}
                                                                : small_vector(d, 1);
    fg.edges.push_back({saturate(int64_t(n.y) - n.z), saturate(int64_t(n.z) - n.x), saturate(int64_t(n.x) - n.y)});
    mfp_ground *g = d.ConsumeIntegralInRange<int>(0, 31) ? fg.g : nullptr;
    if (!g) *bad = true;
    return mfp_ground_add_plane(g, p, n, layer(d, fg, bad));
}

inline mfp_status add_box(FuzzedDataProvider &d, FuzzedGround &fg, bool *bad) {
    const mfp_vec3 c = point(d);
    mfp_vec3 h = {fixed_in(d, 0.01, 2), fixed_in(d, 0.01, 2), fixed_in(d, 0.01, 2)};
    if (d.ConsumeIntegralInRange<int>(0, 15) == 0) h.y = any_fixed(d);  // zero, negative, huge
    const mfp_quat q = rotation(d);
    // The box's x axis, rotated: its edges along x.
    const double n = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z + double(q.w) * q.w);
    if (n > 0) {
        const double w = q.w / n, y = q.y / n, z = q.z / n, x = q.x / n;
        fg.edges.push_back({mfp_fixed((1 - 2 * (y * y + z * z)) * 65536), mfp_fixed(2 * (x * y + w * z) * 65536),
                            mfp_fixed(2 * (x * z - w * y) * 65536)});
    }
    return mfp_ground_add_box(fg.g, c, h, q, layer(d, fg, bad));
}

inline mfp_status add_heightfield(FuzzedDataProvider &d, FuzzedGround &fg, bool *bad) {
    const mfp_vec3 origin = point(d);
    const mfp_fixed cell = d.ConsumeIntegralInRange<int>(0, 15) == 0 ? any_fixed(d) : fixed_in(d, 0.05, 1);
    const bool bad_size = d.ConsumeIntegralInRange<int>(0, 15) == 0;
    const int32_t columns =
        bad_size ? d.ConsumeIntegralInRange<int32_t>(-2, 1) : d.ConsumeIntegralInRange<int32_t>(2, 6);
    const int32_t rows = d.ConsumeIntegralInRange<int32_t>(2, 6);
    std::vector<mfp_fixed> heights(size_t(rows) * 6);
    for (mfp_fixed &y : heights) y = d.ConsumeIntegralInRange<int>(0, 31) == 0 ? any_fixed(d) : fixed_in(d, -1, 1);
    fg.edges.push_back({cell, 0, 0});
    fg.edges.push_back({0, 0, cell});
    fg.edges.push_back({cell, saturate(int64_t(heights[size_t(columns > 2 ? columns : 2) + 1]) - heights[0]), cell});
    const mfp_fixed *h = d.ConsumeIntegralInRange<int>(0, 31) ? heights.data() : nullptr;
    if (!h || bad_size) *bad = true;
    return mfp_ground_add_heightfield(fg.g, origin, cell, columns, rows, h, layer(d, fg, bad));
}

inline mfp_status add_triangles(FuzzedDataProvider &d, FuzzedGround &fg, bool *bad) {
    const mfp_vec3 centre = point(d);
    const int32_t vertex_count = d.ConsumeIntegralInRange<int32_t>(1, 8);
    std::vector<mfp_vec3> v(static_cast<size_t>(vertex_count));
    for (mfp_vec3 &p : v)
        p = d.ConsumeIntegralInRange<int>(0, 31) == 0 ? point(d)
                                                      : mfp_vec3{saturate(int64_t(centre.x) + fixed_in(d, -1.5, 1.5)),
                                                                 saturate(int64_t(centre.y) + fixed_in(d, -0.5, 0.5)),
                                                                 saturate(int64_t(centre.z) + fixed_in(d, -1.5, 1.5))};
    const bool bad_count = d.ConsumeIntegralInRange<int>(0, 15) == 0;
    const int32_t index_count =
        bad_count ? d.ConsumeIntegralInRange<int32_t>(-1, 13) : 3 * d.ConsumeIntegralInRange<int32_t>(1, 4);
    std::vector<int32_t> indices(13);
    for (int32_t &i : indices)
        i = d.ConsumeIntegralInRange<int>(0, 31) == 0 ? d.ConsumeIntegral<int32_t>()
                                                      : d.ConsumeIntegralInRange<int32_t>(0, vertex_count - 1);
    for (int k = 0; k + 1 < index_count && k < 12; ++k) {
        const mfp_vec3 &a = v[size_t(indices[k]) % v.size()], &b = v[size_t(indices[k + 1]) % v.size()];
        fg.edges.push_back({saturate(int64_t(b.x) - a.x), saturate(int64_t(b.y) - a.y), saturate(int64_t(b.z) - a.z)});
    }
    const mfp_vec3 *vp = d.ConsumeIntegralInRange<int>(0, 31) ? v.data() : nullptr;
    if (!vp || index_count < 3 || index_count % 3) *bad = true;
    return mfp_ground_add_triangles(fg.g, vp, vertex_count, indices.data(), index_count, layer(d, fg, bad));
}

// A velocity: plausible, or up to the limit of +-MFP_MAX_LENGTH m/s on each axis.
inline mfp_vec3 velocity(FuzzedDataProvider &d) {
    if (d.ConsumeIntegralInRange<int>(0, 7) == 0)
        return {d.ConsumeIntegralInRange<mfp_fixed>(-kMaxLengthRaw, kMaxLengthRaw),
                d.ConsumeIntegralInRange<mfp_fixed>(-kMaxLengthRaw, kMaxLengthRaw),
                d.ConsumeIntegralInRange<mfp_fixed>(-kMaxLengthRaw, kMaxLengthRaw)};
    return small_vector(d, 3);
}

// A direction: unit, down, one raw unit along an axis, any int32 components, along a shape's edge
// (nudged by a few raw units), or a unit one scaled by a power of two.
inline mfp_vec3 direction(FuzzedDataProvider &d, const FuzzedGround &fg) {
    mfp_vec3 v = small_vector(d, 1);
    const double n = std::sqrt(double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z);
    const mfp_vec3 unit =
        n < 1 ? mfp_vec3{0, -MFP_FIXED_ONE, 0}
              : mfp_vec3{mfp_fixed(std::lround(v.x * 65536.0 / n)), mfp_fixed(std::lround(v.y * 65536.0 / n)),
                         mfp_fixed(std::lround(v.z * 65536.0 / n))};
    switch (d.ConsumeIntegralInRange<int>(0, 9)) {
        case 0: return {0, -MFP_FIXED_ONE, 0};
        case 1: {
            const int axis = d.ConsumeIntegralInRange<int>(0, 2);
            const mfp_fixed one = d.ConsumeBool() ? 1 : -1;
            return {axis == 0 ? one : 0, axis == 1 ? one : 0, axis == 2 ? one : 0};
        }
        case 2: return {any_fixed(d), any_fixed(d), any_fixed(d)};
        case 3:
        case 4:
        case 5: {
            if (fg.edges.empty()) return unit;
            const mfp_vec3 e = fg.edges[d.ConsumeIntegralInRange<size_t>(0, fg.edges.size() - 1)];
            const int32_t nudge = d.ConsumeIntegralInRange<int32_t>(-4, 4), sign = d.ConsumeBool() ? 1 : -1;
            return {saturate(int64_t(sign) * e.x + nudge), saturate(int64_t(sign) * e.y - nudge),
                    saturate(int64_t(sign) * e.z)};
        }
        case 6: {
            const int shift = d.ConsumeIntegralInRange<int>(-16, 14);
            auto scale = [shift](mfp_fixed c) {
                return shift < 0 ? c / (1 << -shift) : saturate(int64_t(c) * (int64_t(1) << shift));
            };
            return {scale(unit.x), scale(unit.y), scale(unit.z)};
        }
        default: return unit;
    }
}

// A radius: a ray, 1 raw, a foot's 0.005..0.2 m, up to 64 m, or (must miss) negative or past 64 m.
inline mfp_fixed radius(FuzzedDataProvider &d) {
    switch (d.ConsumeIntegralInRange<int>(0, 9)) {
        case 0:
        case 1:
        case 2: return 0;
        case 3: return 1;
        case 4: return d.ConsumeBool() ? kMaxLengthRaw : d.ConsumeIntegralInRange<mfp_fixed>(1, kMaxLengthRaw);
        case 5:
            return d.ConsumeBool() ? -d.ConsumeIntegralInRange<mfp_fixed>(1, INT32_MAX)
                                   : d.ConsumeIntegralInRange<mfp_fixed>(kMaxLengthRaw + 1, INT32_MAX);
        default: return fixed_in(d, 0.005, 0.2);
    }
}

inline mfp_ray ray(FuzzedDataProvider &d, const FuzzedGround &fg) {
    mfp_ray r = {};
    r.origin =
        d.ConsumeIntegralInRange<int>(0, 15) == 0 ? mfp_vec3{any_fixed(d), any_fixed(d), any_fixed(d)} : point(d);
    r.direction = direction(d, fg);
    r.max_distance = d.ConsumeIntegralInRange<int>(0, 7) == 0 ? any_fixed(d) : fixed_in(d, 0, 12);
    r.radius = radius(d);
    r.layer_mask = d.ConsumeIntegralInRange<int>(0, 7) == 0 ? d.ConsumeIntegral<uint32_t>() : 0xFFFFFFFFu;
    r.character = d.ConsumeIntegral<int32_t>();  // the ground ignores these
    r.kind = d.ConsumeIntegral<int32_t>();
    return r;
}

// ---------------------------------------------------------------- building the ground under test

using Hits = std::vector<mfp_hit>;
using Rays = std::vector<mfp_ray>;

// A violated invariant: the message on stderr, then a trap the fuzzer reports with the input.
[[noreturn]] inline void fail(const char *what, long detail) {
    std::fprintf(stderr, "fuzz_ground invariant violated: %s (%ld)\n", what, detail);
    __builtin_trap();
}

inline bool same(const mfp_hit &a, const mfp_hit &b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline Hits cast(const FuzzedGround &fg, const Rays &rays) {
    Hits hits(rays.size());
    if (mfp_ground_raycast(rays.data(), hits.data(), int32_t(rays.size()), fg.g) != 0) fail("raycast failed", 0);
    return hits;
}

inline void expect_same(const Hits &now, const Hits &before, const char *what) {
    for (size_t i = 0; i < now.size(); ++i)
        if (!same(now[i], before[i])) fail(what, long(i));
}

// Rays and spheres down onto the few metres round the origin: a refused add must leave them as
// they were.
inline Rays witness_rays() {
    Rays rays;
    for (int x = -3; x <= 3; x += 2)
        for (int z = -3; z <= 3; z += 2)
            for (mfp_fixed radius : {0, MFP_FIXED_ONE / 20}) {
                mfp_ray r = {};
                r.origin = {x * MFP_FIXED_ONE, 6 * MFP_FIXED_ONE, z * MFP_FIXED_ONE};
                r.direction = {x * 4096, -MFP_FIXED_ONE, z * 4096};
                r.max_distance = 12 * MFP_FIXED_ONE;
                r.radius = radius;
                r.layer_mask = 0xFFFFFFFFu;
                rays.push_back(r);
            }
    return rays;
}

// Gives the shape just added (number fg.count) a velocity no other shape has, and counts it.
inline void give_velocity(FuzzedDataProvider &d, FuzzedGround &fg) {
    const int k = fg.count;
    mfp_vec3 v = velocity(d);
    for (int j = 0; j < k; ++j)
        if (std::memcmp(&v, &fg.velocity[j], sizeof v) == 0) {
            v.x = v.x == kMaxLengthRaw ? -kMaxLengthRaw : v.x + 1;
            j = -1;  // check against every shape again
        }
    if (mfp_ground_set_velocity(fg.g, k, v) != MFP_OK) fail("set_velocity refused a velocity in range", k);
    fg.velocity[k] = v;
    fg.count = k + 1;
}

// 1..8 shapes of any kind, with refused adds in between: each refused add leaves every hit as it
// was and adds no shape. When every add was refused, a plane.
inline void build_ground(FuzzedDataProvider &d, FuzzedGround &fg) {
    const Rays witness = witness_rays();
    const int wanted = d.ConsumeIntegralInRange<int>(1, kMaxShapes);
    for (int attempt = 0; attempt < 3 * kMaxShapes && fg.count < wanted && d.remaining_bytes() > 0; ++attempt) {
        const Hits before = cast(fg, witness);
        bool must_refuse = false;
        mfp_status s;
        switch (d.ConsumeIntegralInRange<int>(0, 3)) {
            case 0: s = add_plane(d, fg, &must_refuse); break;
            case 1: s = add_box(d, fg, &must_refuse); break;
            case 2: s = add_heightfield(d, fg, &must_refuse); break;
            default: s = add_triangles(d, fg, &must_refuse); break;
        }
        if (s != MFP_OK && s != MFP_ERR_NULL && s != MFP_ERR_INVALID_ARG && s != MFP_ERR_RANGE)
            fail("an add's status is not OK, NULL, INVALID_ARG or RANGE (memory cannot run out here)", s);
        if (s == MFP_OK) {
            if (must_refuse) fail("an add that must be refused was accepted", fg.count);
            give_velocity(d, fg);
            continue;
        }
        expect_same(cast(fg, witness), before, "a refused add changed a hit");
        if (mfp_ground_set_velocity(fg.g, fg.count, {0, 0, 0}) != MFP_ERR_INVALID_ARG)
            fail("a refused add added a shape", s);
    }
    if (fg.count > 0) return;
    if (mfp_ground_add_plane(fg.g, {0, 0, 0}, {0, MFP_FIXED_ONE, 0}, 0) != MFP_OK) fail("add_plane refused a floor", 0);
    give_velocity(d, fg);
}

}  // namespace fuzz

#endif
