// mfp C++ binding: the closed-form two-bone IK on its own.
#ifndef MFP_CPP_SOLVE_HPP
#define MFP_CPP_SOLVE_HPP

#include "result.hpp"

namespace mfp {

// Solves hip -> knee -> ankle toward in.target (see mfp_solve_two_bone for the rules and the
// rotations' convention). Fails for out-of-range input or a zero-length bone.
inline Result<mfp_two_bone_output> try_solve_two_bone(const mfp_two_bone_input &in) {
    mfp_two_bone_output out{};
    const mfp_status status = mfp_solve_two_bone(&in, &out);
    return detail::outcome(status, "mfp_solve_two_bone", out);
}

#if MFP_CPP_EXCEPTIONS
// try_solve_two_bone's throwing form: Error on failure.
inline mfp_two_bone_output solve_two_bone(const mfp_two_bone_input &in) { return try_solve_two_bone(in).value(); }
#endif

// MFP_VERSION_MAJOR << 16 | MINOR << 8 | PATCH of the library actually linked.
inline uint32_t version() noexcept { return mfp_version(); }

}  // namespace mfp

#endif
