#include "body_tilt.h"

#include <math.h>

#include "probe.h"
#include "svg/geometry.h"

namespace sim {
namespace {

using namespace svg_detail;

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

// The slope, as an angle in degrees, along the unit `along` of the plane
// normal to n, in the frame whose up is U: the height gained along U per
// metre along `along`.
double slope_of_plane(const V3 &n, const V3 &along, const V3 &up) {
  return atan2(-dot(n, along), dot(n, up)) * kDegreesPerRadian;
}

}  // namespace

V3 mean_limb_up(const CharacterFrame &frame, const CharacterSpec &spec) {
  V3 sum;
  for (const mfp_limb_def &def : spec.limbs) sum = add(sum, unit(dv(frame.limbs[def.limb].up)));
  return unit(sum);
}

V3 animated_spine(const CharacterFrame &frame, const CharacterSpec &spec) {
  return rotate(dq(frame.root_rotation), unit(dv(spec.limbs[0].forward)));
}

BodyTilt measure_body_tilt(mfp_ground *ground, const CharacterFrame &frame, const CharacterSpec &spec) {
  BodyTilt out;
  if (spec.limbs.empty()) return out;
  const V3 up = mean_limb_up(frame, spec);
  if (len(up) == 0) return out;
  const V3 flat_spine = flatten(animated_spine(frame, spec), up);
  if (len(flat_spine) < 1.0 / 256) return out;
  const V3 f = unit(flat_spine);
  const V3 s = cross(up, f);

  V3 points[MFP_LIMB_COUNT];
  int n = 0;
  for (const mfp_limb_def &def : spec.limbs) {
    const LimbFrame &lf = frame.limbs[def.limb];
    mfp_hit hit;
    if (!(lf.flags & MFP_FLAG_ACTIVE) || !probe_down(ground, dv(lf.ik), unit(dv(lf.up)), &hit)) continue;
    points[n++] = dv(hit.point);
  }
  if (n < 3) return out;

  // Least squares: height h = a + b x + c y over the points (x along f, y
  // along s, h along U), about their centroid (so a drops out).
  V3 centroid;
  for (int i = 0; i < n; ++i) centroid = add(centroid, mul(points[i], 1.0 / n));
  double sxx = 0, sxy = 0, syy = 0, sxh = 0, syh = 0;
  for (int i = 0; i < n; ++i) {
    const V3 p = sub(points[i], centroid);
    const double x = dot(p, f), y = dot(p, s), h = dot(p, up);
    sxx += x * x, sxy += x * y, syy += y * y, sxh += x * h, syh += y * h;
  }
  const double det = sxx * syy - sxy * sxy;
  if (!(det > 1e-6 * (sxx + syy) * (sxx + syy))) return out;  // the points are in a line
  const double b = (sxh * syy - syh * sxy) / det, c = (syh * sxx - sxh * sxy) / det;
  out.ground_pitch = atan(b) * kDegreesPerRadian;
  out.ground_roll = atan(c) * kDegreesPerRadian;

  const V3 body_up = rotate(dq(frame.body_rotation), up);
  out.body_pitch = slope_of_plane(body_up, f, up);
  out.body_roll = slope_of_plane(body_up, s, up);
  out.measured = true;
  return out;
}

}  // namespace sim
