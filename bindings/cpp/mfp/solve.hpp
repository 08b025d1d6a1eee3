// mfp C++ binding: the closed-form two-bone IK on its own.
#ifndef MFP_CPP_SOLVE_HPP
#define MFP_CPP_SOLVE_HPP

#include "error.hpp"

namespace mfp {

// Solves hip -> knee -> ankle toward in.target (see mfp_solve_two_bone for the rules and the
// rotations' convention). Throws Error for out-of-range input or a zero-length bone.
inline mfp_two_bone_output solve_two_bone(const mfp_two_bone_input &in) {
    mfp_two_bone_output out{};
    detail::check(mfp_solve_two_bone(&in, &out), "mfp_solve_two_bone");
    return out;
}

// MFP_VERSION_MAJOR << 16 | MINOR << 8 | PATCH of the library actually linked.
inline uint32_t version() noexcept { return mfp_version(); }

}  // namespace mfp

#endif
