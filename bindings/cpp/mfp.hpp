// mfp C++ binding: header-only RAII wrappers over the C ABI (mfp.h), C++17.
//
//   mfp::Ground ground;
//   ground.add_plane(mfp::Vec3(), mfp::Vec3::from_float(0, 1, 0));
//   mfp::Context context(ground);                       // or mfp::Context context([&](mfp::RaySpan rays, mfp::HitSpan hits) {...});
//   mfp::Character hero(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT), mfp::LimbDef(MFP_LIMB_RIGHT_FOOT)});
//   mfp::FrameInput in;                                 // fill the FK pose each frame
//   mfp::FrameOutput out = hero.step(in);
//
// Errors are exceptions: every failing status throws mfp::Error (status() and its name), and the
// failed call changed nothing. A raycaster's exception is caught before it can reach C and is
// rethrown by the step that ran it. Objects are move-only and own their handles; a Character keeps
// its context alive, so destruction order does not matter. The one exception is the reference
// Ground, which must outlive a Context built on it.
//
// The types derive from the C structs (Vec3 is an mfp_vec3, LimbDef an mfp_limb_def at its
// defaults, ...), so C code and this binding share data freely. Fixed is Q16.16 with integer-only,
// saturating operators. GLM conversions are in <mfp/glm.hpp>.
#ifndef MFP_HPP
#define MFP_HPP

#include "mfp/character.hpp"
#include "mfp/context.hpp"
#include "mfp/error.hpp"
#include "mfp/fixed.hpp"
#include "mfp/ground.hpp"
#include "mfp/solve.hpp"
#include "mfp/values.hpp"

#endif
