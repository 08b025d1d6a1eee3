#include "sole.h"

namespace mfp::core {
namespace {

// Points within this of the plane along its normal lie on it: 1 cm, far above rounding, far
// below a stair's rise.
constexpr fx kOnPlaneTolerance = kOne / 100;
// cos(89 degrees): below it U nearly lies in the plane, and the shift would be unbounded.
constexpr fx kMinUpAlongNormal = 1144;

// The point of a sphere resting at `rest` (its lowest point along U) nearest a plane of the
// given normal: its centre moved radius along -normal. For a ray, rest itself.
vec3 nearest_point(const LimbConfig &config, vec3 rest, vec3 normal) {
  const fx r = config.settings.foot_radius;
  if (r == 0) return rest;
  return sub(add(rest, scale(config.up, r)), scale(normal, r));
}

bool on_plane(const GroundPlane &plane, vec3 p) {
  const fx height = dot(sub(p, plane.point), plane.normal);
  return height <= kOnPlaneTolerance && height >= -kOnPlaneTolerance;
}

}  // namespace

bool ground_plane_under(const LimbConfig &config, vec3 rest, const Hit &foot, GroundPlane *out) {
  vec3 n;
  if (!normalize(foot.normal, &n)) return false;
  *out = GroundPlane{nearest_point(config, rest, n), n};
  return true;
}

bool rests_on_plane(const LimbConfig &config, const GroundPlane &plane, const Hit &toe, const Hit &side) {
  return toe.hit && side.hit && on_plane(plane, nearest_point(config, toe.point, plane.normal)) &&
         on_plane(plane, nearest_point(config, side.point, plane.normal));
}

vec3 sole_resting_ankle(const LimbConfig &config, const Frame &foot, const GroundPlane &plane, vec3 ankle) {
  const LimbSettings &s = config.settings;
  const fx up_along_normal = dot(config.up, plane.normal);
  if (up_along_normal < kMinUpAlongNormal) return ankle;
  // Heights over the plane: the heel's middle, then each corner's from the foot's axes.
  const vec3 heel = sub(ankle, scale(foot.y, s.foot_height));
  const int64_t heel_height = dot(sub(heel, plane.point), plane.normal);
  const int64_t toe_rise = mul_sat(s.foot_length, dot(foot.z, plane.normal));
  const int64_t side_rise = mul_sat(s.foot_half_width, abs(dot(foot.x, plane.normal)));
  const int64_t lowest = heel_height + (toe_rise < 0 ? toe_rise : 0) - side_rise;
  if (lowest == 0) return ankle;
  // Along U a point rises over the plane by up_along_normal per metre.
  const fx shift = saturate(div_round(-lowest * 65536, up_along_normal));
  return add(ankle, scale(config.up, shift));
}

}  // namespace mfp::core
