// A pose the C++ binding's suites step: one left foot over a flat floor at y = 0.
#ifndef MFP_CPP_TESTS_STANDING_POSE_HPP
#define MFP_CPP_TESTS_STANDING_POSE_HPP

#include <mfp.hpp>

// The left foot's ankle 0.08 m over the floor, its knee and hip straight above it (a straight leg
// 0.95 m to the hip); root at the origin, identity rotations, dt 1/60 s.
inline mfp::FrameInput standing_pose() {
    mfp::FrameInput in;
    mfp_limb_pose &pose = in.limbs[MFP_LIMB_LEFT_FOOT];
    pose.foot_position = mfp::Vec3::from_double(0, 0.08, 0);
    pose.knee_position = mfp::Vec3::from_double(0, 0.5, 0);
    pose.hip_position = mfp::Vec3::from_double(0, 0.95, 0);
    return in;
}

#endif
