#include "heading.h"

namespace mfp::core {
namespace {

// A projection shorter than 1/256 of the unit forward (within ~0.2 degrees of
// U) gives no reliable heading.
constexpr fx kMinProjection = kOne / 256;

bool project_heading(vec3 up, vec3 direction, vec3 *out) {
  vec3 flat = reject(direction, up);
  if (length_below(flat, kMinProjection)) return false;
  return normalize(flat, out);
}

}  // namespace

HeadingFrame heading_frame(vec3 up, vec3 forward, quat foot_rotation, quat root_rotation) {
  HeadingFrame h;
  h.up = up;
  if (!project_heading(up, rotate(foot_rotation, forward), &h.forward) &&
      !project_heading(up, rotate(root_rotation, forward), &h.forward))
    h.forward = any_perpendicular(up);
  // up and forward are orthonormal, so their cross product is unit already (to its rounding,
  // which rotation_between's normalisation absorbs where the frame becomes a rotation).
  h.right = cross(up, h.forward);
  return h;
}

}  // namespace mfp::core
