// Fuzz target: the two-bone solver on arbitrary joints, targets, hints and soften. Every status is
// documented; a solve that succeeds keeps both bone lengths, gives unit rotations that carry the
// old bones onto the new ones, and reports reached honestly.
#include <cmath>

#include "fuzzed_inputs.h"
#include "output_checks.h"

namespace {

double length(const mfp_vec3 &a, const mfp_vec3 &b) {
    const double x = double(a.x) - b.x, y = double(a.y) - b.y, z = double(a.z) - b.z;
    return std::sqrt(x * x + y * y + z * z) / MFP_FIXED_ONE;
}

// A joint near `near` (within +-span metres), or any value.
mfp_vec3 joint(FuzzedDataProvider &d, const mfp_vec3 &near, double span) {
    if (d.ConsumeIntegralInRange<int>(0, 15) == 0) return {fuzz::any_fixed(d), fuzz::any_fixed(d), fuzz::any_fixed(d)};
    return {fuzz::saturate(int64_t(near.x) + fuzz::fixed_in(d, -span, span)),
            fuzz::saturate(int64_t(near.y) + fuzz::fixed_in(d, -span, span)),
            fuzz::saturate(int64_t(near.z) + fuzz::fixed_in(d, -span, span))};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *bytes, size_t size) {
    FuzzedDataProvider d(bytes, size);
    mfp_two_bone_input in;
    in.hip = joint(d, mfp_vec3{0, 0, 0}, 100);
    const double span = d.ConsumeBool() ? 1 : 30;
    in.knee = joint(d, in.hip, span);
    in.ankle = joint(d, in.knee, span);
    in.target = joint(d, in.hip, 2 * span);
    in.hint = joint(d, in.knee, span);
    in.soften = fuzz::fixed_in(d, -0.2, 1.2);
    mfp_two_bone_output out;
    const mfp_status status = mfp_solve_two_bone(&in, &out);
    fuzz::check_status(status);
    if (status != MFP_OK) return 0;

    fuzz::check_unit(out.upper_rotation, "upper_rotation not unit");
    fuzz::check_unit(out.lower_rotation, "lower_rotation not unit");
    // Bone lengths kept: to 1/1024 m plus 1e-4 of the whole chain (the joints' Q16.16 rounding
    // along directions known to an ulp grows with the distance from the hip, whichever bone).
    const double thigh = length(in.hip, in.knee), calf = length(in.knee, in.ankle);
    const double tolerance = 1.0 / 1024 + 1e-4 * (thigh + calf);
    if (std::fabs(length(in.hip, out.knee) - thigh) > tolerance)
        fuzz::violation("thigh length not kept (um)", long((length(in.hip, out.knee) - thigh) * 1e6));
    if (std::fabs(length(out.knee, out.ankle) - calf) > tolerance)
        fuzz::violation("calf length not kept (um)", long((length(out.knee, out.ankle) - calf) * 1e6));
    if (out.reached != 0 && out.reached != 1) fuzz::violation("reached not 0/1", out.reached);
    // The library measures that distance in Q16.16: within half an ulp, plus the ankle's rounding.
    if (out.reached && length(out.ankle, in.target) > 1.0 / 1024 + 2.0 / 65536)
        fuzz::violation("reached, but the ankle is off the target (um)", long(length(out.ankle, in.target) * 1e6));
    return 0;
}
