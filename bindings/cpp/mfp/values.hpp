// mfp C++ binding: vectors, quaternions and the definition and frame structs with their defaults.
//
// Each type here derives from its C struct and adds nothing but constructors and accessors, so it
// has the struct's layout and passes wherever the C type is expected (a Vec3 is an mfp_vec3).
#ifndef MFP_CPP_VALUES_HPP
#define MFP_CPP_VALUES_HPP

#include <cstring>

#include "fixed.hpp"

namespace mfp {

// A position or direction in metres (mfp_vec3).
struct Vec3 : mfp_vec3 {
    constexpr Vec3() noexcept : mfp_vec3{0, 0, 0} {}
    constexpr Vec3(const mfp_vec3 &v) noexcept : mfp_vec3(v) {}
    constexpr Vec3(Fixed x_, Fixed y_, Fixed z_) noexcept : mfp_vec3{x_.raw(), y_.raw(), z_.raw()} {}
    // Each component converted with Fixed::from_float.
    static Vec3 from_float(float x_, float y_, float z_) noexcept {
        return Vec3(Fixed::from_float(x_), Fixed::from_float(y_), Fixed::from_float(z_));
    }
    static Vec3 from_double(double x_, double y_, double z_) noexcept {
        return Vec3(Fixed::from_double(x_), Fixed::from_double(y_), Fixed::from_double(z_));
    }
    constexpr Fixed fx() const noexcept { return Fixed::from_raw(x); }
    constexpr Fixed fy() const noexcept { return Fixed::from_raw(y); }
    constexpr Fixed fz() const noexcept { return Fixed::from_raw(z); }
    friend constexpr bool operator==(const mfp_vec3 &a, const Vec3 &b) noexcept {
        return a.x == b.x && a.y == b.y && a.z == b.z;
    }
};

// A unit rotation quaternion (mfp_quat): q * v * conj(q) rotates v. Components are x, y, z, w in
// that order, as in mfp.h (GLM's constructor takes w first: see glm.hpp for the conversions).
struct Quat : mfp_quat {
    constexpr Quat() noexcept : mfp_quat{0, 0, 0, MFP_FIXED_ONE} {}  // identity
    constexpr Quat(const mfp_quat &q) noexcept : mfp_quat(q) {}
    constexpr Quat(Fixed x_, Fixed y_, Fixed z_, Fixed w_) noexcept
        : mfp_quat{x_.raw(), y_.raw(), z_.raw(), w_.raw()} {}
    static constexpr Quat identity() noexcept { return Quat(); }
    friend constexpr bool operator==(const mfp_quat &a, const Quat &b) noexcept {
        return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
    }
};

// A limb definition with every field at its documented default (mfp_limb_def_default); 2.0's
// foot_radius .. transition_curve default to 0, Mec's placement.
struct LimbDef : mfp_limb_def {
    explicit LimbDef(int32_t limb_id) noexcept { mfp_limb_def_default(this, limb_id); }
    LimbDef(const mfp_limb_def &def) noexcept : mfp_limb_def(def) {}
};

// A pelvis definition at its defaults (mfp_pelvis_def_default); 2.0's max_offset (0: no cap),
// damp_time (0.15 s), align_body (off), align_speed (90 deg/s) and align_limit (30 deg) keep 1.x's
// pelvis. With align_body on, mfp_frame_output.body_rotation turns the body toward the ground under
// the grounded limbs (see mfp.h, "Body alignment").
struct PelvisDef : mfp_pelvis_def {
    PelvisDef() noexcept { mfp_pelvis_def_default(this); }
    PelvisDef(const mfp_pelvis_def &def) noexcept : mfp_pelvis_def(def) {}
};

// One frame's FK pose: struct_size set, dt 1/60 s, the root and every joint at the origin, every
// rotation the identity. Fill root_position, root_rotation and limbs[id] from the animation.
struct FrameInput : mfp_frame_input {
    FrameInput() noexcept {
        std::memset(static_cast<mfp_frame_input *>(this), 0, sizeof(mfp_frame_input));
        struct_size = sizeof(mfp_frame_input);
        dt = MFP_FIXED_ONE / 60;
        root_rotation = Quat();
        for (mfp_limb_pose &pose : limbs) pose.foot_rotation = Quat();
    }
    FrameInput(const mfp_frame_input &in) noexcept : mfp_frame_input(in) {}
};

// A ray the library asks to be cast, and the engine's answer to it (see mfp_ray, mfp_hit). A ray
// with radius > 0 is a sphere the engine must sweep (a PhysX sweep, a Unity SpherecastCommand);
// a hit's surface_velocity is the hit body's velocity at the contact, 0 for static ground.
using Ray = mfp_ray;
using Hit = mfp_hit;

// One frame's result: all zero but struct_size until a step writes it. body_rotation (2.0) is the
// world-space delta to left-multiply onto the pelvis/spine root, turning it about the input's
// root_position: the identity unless the pelvis definition's align_body; the leg solve's thigh and
// calf rotations already include it.
struct FrameOutput : mfp_frame_output {
    FrameOutput() noexcept {
        std::memset(static_cast<mfp_frame_output *>(this), 0, sizeof(mfp_frame_output));
        struct_size = sizeof(mfp_frame_output);
    }
};

static_assert(sizeof(Vec3) == sizeof(mfp_vec3) && sizeof(Quat) == sizeof(mfp_quat), "layout kept");
static_assert(sizeof(FrameInput) == sizeof(mfp_frame_input) && sizeof(FrameOutput) == sizeof(mfp_frame_output),
              "layout kept");
static_assert(sizeof(LimbDef) == sizeof(mfp_limb_def) && sizeof(PelvisDef) == sizeof(mfp_pelvis_def), "layout kept");
// The struct_size each type carries (its sizeof) is one a 2.x library accepts: at least the 2.0 size.
static_assert(sizeof(LimbDef) >= MFP_SIZE_2_0_LIMB_DEF && sizeof(PelvisDef) >= MFP_SIZE_2_0_PELVIS_DEF &&
                  sizeof(FrameInput) >= MFP_SIZE_2_0_FRAME_INPUT && sizeof(FrameOutput) >= MFP_SIZE_2_0_FRAME_OUTPUT,
              "struct_size accepted");

}  // namespace mfp

#endif
