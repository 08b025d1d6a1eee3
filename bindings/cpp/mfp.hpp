// mfp C++ binding: header-only RAII wrappers over the C ABI (mfp.h), C++17.
//
//   mfp::Ground ground;
//   ground.add_plane(mfp::Vec3(), mfp::Vec3::from_float(0, 1, 0));
//   mfp::Context context(ground);                       // or mfp::Context context([&](mfp::RaySpan rays, mfp::HitSpan hits) {...});
//   mfp::Character hero(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT), mfp::LimbDef(MFP_LIMB_RIGHT_FOOT)});
//   mfp::FrameInput in;                                 // fill the FK pose each frame
//   mfp::FrameOutput out = hero.step(in);
//
// Errors: every fallible call has a try_ form returning mfp::Result<T> (mfp::Status when there is
// no value): ok(), status(), name() and the failing C function(), and the failed call changed
// nothing. With exceptions on (MFP_CPP_EXCEPTIONS, detected from the compiler) each also has a
// throwing form, the API above, which throws mfp::Error for a failing status; built with
// -fno-exceptions only the try_ forms exist (constructors become try_create factories):
//
//   mfp::Result<mfp::Context> context = mfp::Context::try_create(ground);
//   if (!context) return report(context.function(), context.name());
//
// A raycaster fails the step by throwing (caught before it can reach C, and rethrown by the step
// that ran it) or by returning false. Objects are move-only and own their handles; a Character
// keeps its context alive and a Context the Ground it casts into, so destruction order does not
// matter.
//
// A crowd steps on an engine's job system with Context::step_many(batch, parallel_for) (and
// step_begin(batch, rays, parallel_for), OpenStep::end(hits, parallel_for)): any callable
// void(int32_t count, mfp::Job job) that runs job over [0, count) on its threads; bit-identical to
// the serial step.
//
// Engines that batch their own ray casts step in two phases: Context::step_begin (or
// Character::step_begin) hands out the rays and returns an OpenStep, which end(hits) finishes and
// whose destructor cancels an unended step. mfp::Context(mfp::two_phase_only) has no raycaster.
//
// The types derive from the C structs (Vec3 is an mfp_vec3, LimbDef an mfp_limb_def at its
// defaults, ...), so C code and this binding share data freely. Fixed is Q16.16 with integer-only,
// saturating operators. GLM conversions are in <mfp/glm.hpp>.
#ifndef MFP_HPP
#define MFP_HPP

#include "mfp/character.hpp"
#include "mfp/config.hpp"
#include "mfp/context.hpp"
#include "mfp/context_core.hpp"
#include "mfp/error.hpp"
#include "mfp/fixed.hpp"
#include "mfp/ground.hpp"
#include "mfp/open_step.hpp"
#include "mfp/parallel.hpp"
#include "mfp/result.hpp"
#include "mfp/solve.hpp"
#include "mfp/values.hpp"

#endif
