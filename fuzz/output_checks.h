// What every successful step must give, whatever the input: documented ranges, unit rotations,
// known flags, and absent limbs zeroed. A violation aborts the fuzzer with a message.
#ifndef MFP_FUZZ_OUTPUT_CHECKS_H
#define MFP_FUZZ_OUTPUT_CHECKS_H

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "mfp.h"

namespace fuzz {

[[noreturn]] inline void violation(const char *what, long value) {
    std::fprintf(stderr, "fuzz invariant violated: %s (%ld)\n", what, value);
    std::abort();
}

// Every status a function may return: MFP_OK and the documented errors.
inline void check_status(mfp_status s) {
    if (s > 0 || s < MFP_ERR_IN_STEP) violation("undocumented status", s);
}

// |q|^2 within 1% of 1 (the library normalises in Q16.16: a few ulps off, never more).
inline void check_unit(const mfp_quat &q, const char *what) {
    const int64_t n = int64_t(q.x) * q.x + int64_t(q.y) * q.y + int64_t(q.z) * q.z + int64_t(q.w) * q.w;
    const int64_t one = int64_t(MFP_FIXED_ONE) * MFP_FIXED_ONE;
    if (n < one - one / 100 || n > one + one / 100) violation(what, long(n >> 16));
}

inline void check_weight(mfp_fixed w, const char *what) {
    if (w < 0 || w > MFP_FIXED_ONE) violation(what, w);
}

// limbs_present: a bit per limb id the character has.
inline void check_output(const mfp_frame_output &out, uint32_t limbs_present) {
    const int32_t known_flags = MFP_FLAG_ACTIVE | MFP_FLAG_GROUNDED | MFP_FLAG_PLANTED | MFP_FLAG_TOE_HIT |
                                MFP_FLAG_SIDE_HIT | MFP_FLAG_REACHED;
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        const mfp_limb_output &o = out.limbs[l];
        if (!(limbs_present >> l & 1)) {
            const unsigned char *bytes = reinterpret_cast<const unsigned char *>(&o);
            for (size_t i = 0; i < sizeof o; ++i)
                if (bytes[i]) violation("an absent limb's output is not zeroed", l);
            continue;
        }
        check_weight(o.ik_weight, "ik_weight outside 0..1");
        check_weight(o.plant_weight, "plant_weight outside 0..1");
        if (o.flags & ~known_flags) violation("unknown flag", o.flags);
        check_unit(o.ik_rotation, "ik_rotation not unit");
        check_unit(o.thigh_rotation, "thigh_rotation not unit");
        check_unit(o.calf_rotation, "calf_rotation not unit");
        const mfp_vec3 &n = o.contact_normal;
        const int64_t n2 = int64_t(n.x) * n.x + int64_t(n.y) * n.y + int64_t(n.z) * n.z;
        const int64_t one = int64_t(MFP_FIXED_ONE) * MFP_FIXED_ONE;
        // Before the first contact the normal is zero; after it, unit.
        if (n2 != 0 && (n2 < one - one / 100 || n2 > one + one / 100)) violation("contact_normal not unit", long(n2 >> 16));
        if ((o.flags & MFP_FLAG_GROUNDED) && n2 == 0) violation("grounded without a contact normal", l);
    }
}

// body_rotation (mfp.h, "Body alignment"): the identity, exactly, unless the pelvis aligns the
// body; then a unit rotation at most align_limit degrees from the identity, within 0.05 degrees
// (the limit's half-angle sine and cosine, and the axis, are Q16.16 values).
// A step's body_rotation, against the character's pelvis definition.
inline void check_body_rotation(const mfp_quat &q, const mfp_character *ch) {
    mfp_pelvis_def pelvis;
    mfp_pelvis_def_default(&pelvis);
    if (mfp_get_pelvis_def(ch, &pelvis) != MFP_OK) violation("get_pelvis_def failed", 0);
    if (!pelvis.align_body) {
        if (q.x != 0 || q.y != 0 || q.z != 0 || q.w != MFP_FIXED_ONE) violation("body_rotation turned with align_body off", q.w);
        return;
    }
    check_unit(q, "body_rotation not unit");
    const double v = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z);
    const double degrees = 2 * std::atan2(v, std::fabs(double(q.w))) * 180 / 3.14159265358979323846;
    const double limit = pelvis.align_limit / double(MFP_FIXED_ONE);
    if (degrees > limit + 0.05) violation("body_rotation past align_limit (millidegrees over)", long((degrees - limit) * 1000));
}

}  // namespace fuzz

#endif
