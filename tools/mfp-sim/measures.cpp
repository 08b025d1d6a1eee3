#include "measures.h"

#include "probe.h"
#include "svg/geometry.h"

namespace sim {
namespace {

using svg_detail::Quat;
using svg_detail::V3;

// The FK heading frame's forward: R * forward flattened onto the plane
// normal to up; the root's Q * forward when that is degenerate; else any
// perpendicular of up.
V3 heading_forward(const Quat &fk, const Quat &root, const V3 &forward, const V3 &up) {
  const V3 candidates[2] = {svg_detail::rotate(fk, forward), svg_detail::rotate(root, forward)};
  for (const V3 &c : candidates) {
    const V3 flat = svg_detail::flatten(c, up);
    if (svg_detail::len(flat) > 1.0 / 256) return svg_detail::unit(flat);
  }
  const V3 axis = fabs(up.x) < 0.5 ? V3{1, 0, 0} : V3{0, 0, 1};
  return svg_detail::unit(svg_detail::cross(up, axis));
}

}  // namespace

SoleMeasure measure_sole(mfp_ground *ground, const LimbFrame &limb, const mfp_limb_def &def, mfp_quat root_rotation) {
  using namespace svg_detail;
  SoleMeasure out;
  const V3 up = unit(dv(limb.up));
  const Quat fk = dq(limb.fk_rotation), placed = dq(limb.ik_rotation);
  const V3 fy = heading_forward(fk, dq(root_rotation), unit(dv(def.forward)), up);
  const V3 right = cross(up, fy);
  // The rotation the placement added to the animation, applied to the heading frame.
  const Quat added = mul(placed, conjugate(fk));
  const V3 sole_forward = rotate(added, fy), sole_up = rotate(added, up), sole_right = rotate(added, right);
  const V3 heel = sub(dv(limb.ik), mul(sole_up, d(def.foot_height)));
  const double along[2] = {0, d(def.foot_length)};
  const double side[2] = {-d(def.foot_half_width), d(def.foot_half_width)};
  double deepest = 0, lowest_gap = 0;
  for (double a : along) {
    for (double s : side) {
      const V3 corner = add(heel, add(mul(sole_forward, a), mul(sole_right, s)));
      mfp_hit hit;
      if (!probe_down(ground, corner, up, &hit)) continue;
      // Height of the ground over the corner along up, then its distance to the surface.
      const double over = dot(sub(dv(hit.point), corner), up);
      const double depth = over * dot(unit(dv(hit.normal)), up);
      if (!out.measured || depth > deepest) deepest = depth;
      if (!out.measured || -depth < lowest_gap) lowest_gap = -depth;
      out.measured = true;
    }
  }
  out.sink = deepest > 0 ? deepest : 0;
  out.gap = lowest_gap > 0 ? lowest_gap : 0;
  return out;
}

mfp_vec3 surface_velocity_under(mfp_ground *ground, mfp_vec3 point, mfp_vec3 up) {
  mfp_hit hit;
  if (!probe_down(ground, svg_detail::dv(point), svg_detail::unit(svg_detail::dv(up)), &hit)) return mfp_vec3{};
  return hit.surface_velocity;
}

void measure_motion(const Scenario &s, RunRecord *r) {
  using namespace svg_detail;
  const double dt = d(s.dt);
  for (size_t c = 0; c < s.characters.size(); ++c) {
    for (const mfp_limb_def &def : s.characters[c].limbs) {
      const int l = def.limb;
      bool in_plant = false;
      V3 anchor, anchor_shift;
      for (size_t f = 0; f < r->frames.size(); ++f) {
        if (c >= r->frames[f].size()) break;
        LimbFrame &lf = r->frames[f][c].limbs[l];
        const V3 up = unit(dv(lf.up));
        lf.pop = 0;
        if (f > 0 && c < r->frames[f - 1].size()) {
          const LimbFrame &prev = r->frames[f - 1][c].limbs[l];
          const double placed = dot(sub(dv(lf.ik), dv(prev.ik)), up), animated = dot(sub(dv(lf.fk), dv(prev.fk)), up);
          lf.pop = fabs(placed - animated) / dt;
        }
        lf.stretched = lf.solve_leg && lf.ik_weight > 0 && !(lf.flags & MFP_FLAG_REACHED);
        // A plant holds while planted and fully placed; its drift is the
        // placed ankle's motion less the surface's, normal to up.
        const bool holding =
            (lf.flags & MFP_FLAG_PLANTED) && lf.ik_weight == MFP_FIXED_ONE && lf.plant_weight == MFP_FIXED_ONE;
        if (holding && !in_plant) anchor = dv(lf.ik), anchor_shift = dv(lf.surface_shift);
        lf.skate = holding ? len(flatten(sub(sub(dv(lf.ik), anchor), sub(dv(lf.surface_shift), anchor_shift)), up)) : 0;
        in_plant = holding;
      }
    }
  }
}

}  // namespace sim
