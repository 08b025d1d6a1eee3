// A raycast callback whose every hit the fuzzer chooses: plausible contacts, misses, and the
// hostile kinds the library must survive (hits behind the origin or past max_distance, points
// off the ray, zero, tiny and backward normals, raw extremes, invalid hit flags, error returns,
// surface velocities up to the extremes); or, tame, plausible contacts only.
#ifndef MFP_FUZZ_HOSTILE_RAYCAST_H
#define MFP_FUZZ_HOSTILE_RAYCAST_H

#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <limits>

#include "mfp.h"

namespace fuzz {

struct HostileRaycast {
    FuzzedDataProvider *data;
    int calls = 0;      // raycast calls made
    bool tame = false;  // every hit a plausible contact, no failure: ground a walker's limbs
};

inline mfp_fixed any_fixed(FuzzedDataProvider &d) { return d.ConsumeIntegral<int32_t>(); }
inline mfp_fixed saturate(int64_t v) { return mfp_fixed(v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : v); }
inline mfp_fixed fixed_in(FuzzedDataProvider &d, double lo, double hi) {
    return d.ConsumeIntegralInRange<int32_t>(int32_t(lo * MFP_FIXED_ONE), int32_t(hi * MFP_FIXED_ONE));
}

// origin + direction * distance, rounded like the library's canonical points.
inline mfp_vec3 along(const mfp_ray &r, mfp_fixed distance) {
    auto at = [distance](mfp_fixed o, mfp_fixed dir) {
        const int64_t p = int64_t(dir) * distance;
        const int64_t step = p >= 0 ? (p + 32768) / 65536 : -((-p + 32768) / 65536);
        return saturate(int64_t(o) + step);
    };
    return mfp_vec3{at(r.origin.x, r.direction.x), at(r.origin.y, r.direction.y), at(r.origin.z, r.direction.z)};
}

// A contact on the ray, at a fuzzed distance, its normal facing back along the ray tilted by up to
// `tilt` per component.
inline void plausible_hit(FuzzedDataProvider &d, const mfp_ray &r, mfp_hit &h, double tilt) {
    const mfp_vec3 back = {-r.direction.x, -r.direction.y, -r.direction.z};
    h.hit = 1;
    h.distance = d.ConsumeIntegralInRange<int32_t>(0, r.max_distance > 0 ? r.max_distance : 0);
    h.point = along(r, h.distance);
    h.normal = {back.x + fixed_in(d, -tilt, tilt), back.y + fixed_in(d, -tilt, tilt), back.z + fixed_in(d, -tilt, tilt)};
}

inline void fill_hit(FuzzedDataProvider &d, const mfp_ray &r, mfp_hit &h) {
    h = mfp_hit{};
    const mfp_vec3 back = {-r.direction.x, -r.direction.y, -r.direction.z};
    switch (d.ConsumeIntegralInRange<int>(0, 9)) {
        case 0: return;  // a miss
        case 1: case 2: case 3: {  // a plausible contact, normal tilted by the fuzzer
            plausible_hit(d, r, h, 0.7);
            if (d.ConsumeBool())  // moving ground, plausible or extreme
                h.surface_velocity = d.ConsumeBool() ? mfp_vec3{fixed_in(d, -3, 3), fixed_in(d, -3, 3), fixed_in(d, -3, 3)}
                                                     : mfp_vec3{any_fixed(d), any_fixed(d), any_fixed(d)};
            return;
        }
        case 4:  // behind the origin or past the end
            h.hit = 1;
            h.distance = d.ConsumeBool() ? -d.ConsumeIntegralInRange<int32_t>(1, INT32_MAX)
                                         : saturate(int64_t(r.max_distance) + d.ConsumeIntegralInRange<int32_t>(1, 1 << 20));
            h.point = along(r, h.distance);
            h.normal = back;
            return;
        case 5:  // on the ray, but a zero, one-ulp, or backward normal
            h.hit = 1;
            h.distance = r.max_distance / 2;
            h.point = along(r, h.distance);
            h.normal = d.ConsumeBool() ? mfp_vec3{0, 0, 0}
                       : d.ConsumeBool() ? mfp_vec3{back.x ? 1 : 0, back.y ? 1 : 0, back.z ? 1 : 0}
                                         : r.direction;
            return;
        case 6:  // a point off the ray
            h.hit = 1;
            h.distance = r.max_distance / 2;
            h.point = along(r, h.distance);
            h.point.x = saturate(int64_t(h.point.x) + d.ConsumeIntegralInRange<int32_t>(-4096, 4096));
            h.normal = back;
            return;
        case 7:  // a hit flag other than 0/1
            h = mfp_hit{d.ConsumeIntegral<int32_t>(), r.max_distance / 2, along(r, r.max_distance / 2), back, mfp_vec3{}};
            return;
        default:  // every field raw
            h.hit = d.ConsumeIntegralInRange<int32_t>(0, 1);
            h.distance = any_fixed(d);
            h.point = {any_fixed(d), any_fixed(d), any_fixed(d)};
            h.normal = {any_fixed(d), any_fixed(d), any_fixed(d)};
            h.surface_velocity = {any_fixed(d), any_fixed(d), any_fixed(d)};
            return;
    }
}

// The mfp_raycast_fn: usually fills every hit; sometimes fails the step.
inline int32_t hostile_raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    HostileRaycast *self = static_cast<HostileRaycast *>(user);
    FuzzedDataProvider &d = *self->data;
    ++self->calls;
    if (self->tame) {
        for (int32_t i = 0; i < count; ++i) hits[i] = mfp_hit{}, plausible_hit(d, rays[i], hits[i], 0.3);
        return 0;
    }
    for (int32_t i = 0; i < count; ++i) fill_hit(d, rays[i], hits[i]);
    return d.ConsumeIntegralInRange<int>(0, 15) == 0 ? d.ConsumeIntegralInRange<int32_t>(1, INT32_MAX) : 0;
}

}  // namespace fuzz

#endif
