#include "course.h"

namespace sim {
namespace {

constexpr mfp_fixed m(double metres) { return (mfp_fixed)(metres * 65536.0 + (metres >= 0 ? 0.5 : -0.5)); }

// 15 degrees over 3 m rises 3 * tan(15) = 0.80385 m.
constexpr mfp_fixed kRampTop = m(0.80385);

}  // namespace

const Segment kSegments[kSegmentCount] = {
    {"flat", m(-1.0), m(3.0)},       {"ramp 15deg", m(3.0), m(6.0)}, {"landing", m(6.0), m(7.5)},
    {"step +0.15", m(7.5), m(10.0)}, {"gap 0.9m", m(10.0), m(14.0)},
};

int segment_at(mfp_fixed z) {
  for (int i = 0; i < kSegmentCount; ++i)
    if (z >= kSegments[i].z_begin && z < kSegments[i].z_end) return i;
  return -1;
}

mfp_status build_course(mfp_ground *g) {
  const mfp_quat identity = {0, 0, 0, MFP_FIXED_ONE};
  // Slabs 1 m thick whose top faces are the walking surfaces.
  struct Slab {
    double z0, z1, top;
  };
  const Slab slabs[] = {{-1.0, 3.0, 0.0}, {6.0, 7.5, 0.80385}, {7.5, 10.0, 0.95385}, {10.9, 14.0, 0.95385}};
  for (const Slab &s : slabs) {
    mfp_vec3 centre = {0, m(s.top - 0.5), m((s.z0 + s.z1) / 2)};
    mfp_vec3 half = {m(1.0), m(0.5), m((s.z1 - s.z0) / 2)};
    mfp_status st = mfp_ground_add_box(g, centre, half, identity, 0);
    if (st != MFP_OK) return st;
  }
  // The ramp: two triangles from (x, 0, 3) up to (x, top, 6).
  const mfp_vec3 ramp[4] = {{m(-1), 0, m(3)}, {m(1), 0, m(3)}, {m(1), kRampTop, m(6)}, {m(-1), kRampTop, m(6)}};
  const int32_t indices[6] = {0, 1, 2, 0, 2, 3};
  mfp_status st = mfp_ground_add_triangles(g, ramp, 4, indices, 6, 0);
  return st;
}

bool ground_height(mfp_ground *g, mfp_fixed x, mfp_fixed z, mfp_fixed *y) {
  mfp_ray ray = {};
  ray.origin = {x, m(4.0), z};
  ray.direction = {0, -MFP_FIXED_ONE, 0};
  ray.max_distance = m(8.0);
  ray.layer_mask = 0xFFFFFFFFu;
  mfp_hit hit = {};
  if (mfp_ground_raycast(&ray, &hit, 1, g) != 0 || !hit.hit) return false;
  *y = hit.point.y;
  return true;
}

}  // namespace sim
