// docs/DESIGN.md, "Heading": the limb's heading frame from the animation.
#pragma once

#include "math/quat.h"

namespace mfp::core {

// Right-handed: right = up x forward, so (right, up, forward) is a rotation's
// columns (x, y, z).
struct HeadingFrame {
  vec3 up;       // U
  vec3 forward;  // fy: the animated foot forward, in the plane normal to U
  vec3 right;    // r = U x fy
};

// fy = R * f projected on the plane normal to U. When the foot points along
// U (a degenerate projection), the root's forward Q * f is used; when that is
// degenerate too, a fixed perpendicular of U, so the frame always exists.
HeadingFrame heading_frame(vec3 up, vec3 forward, quat foot_rotation, quat root_rotation);

// The frame as a rotation's columns (right, up, forward).
inline Frame axes(const HeadingFrame &f) { return Frame{f.right, f.up, f.forward}; }

}  // namespace mfp::core
