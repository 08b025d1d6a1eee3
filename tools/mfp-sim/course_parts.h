// What the built-in course's files share (course.cpp, course_bipeds.cpp):
// metres to fixed point, the shapes and characters they are built of, and
// the bipeds' lane, whose frames follow the bipeds' walk.
#pragma once

#include "scenario.h"

namespace sim {
namespace course_detail {

// Metres (a compile-time double) to fixed point; the course is constant.
constexpr mfp_fixed m(double v) { return (mfp_fixed)(v * 65536.0 + (v >= 0 ? 0.5 : -0.5)); }
constexpr mfp_vec3 v3(double x, double y, double z) { return {m(x), m(y), m(z)}; }

inline Shape box(double x0, double x1, double y0, double y1, double z0, double z1, int layer = 0) {
  Shape s;
  s.kind = ShapeKind::kBox;
  s.layer = layer;
  s.point = v3((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2);
  s.vector = v3((x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2);
  return s;
}

// A quad from z0 to z1 across x in [-1, 1], heights given at its corners.
inline Shape quad(double z0, double z1, double y_left0, double y_right0, double y_left1, double y_right1) {
  Shape s;
  s.kind = ShapeKind::kMesh;
  s.vertices = {v3(-1, y_left0, z0), v3(1, y_right0, z0), v3(1, y_right1, z1), v3(-1, y_left1, z1)};
  s.indices = {0, 1, 2, 0, 2, 3};
  return s;
}

inline CharacterSpec character(const char *name, int limbs) {
  CharacterSpec c;
  c.name = name;
  mfp_pelvis_def_default(&c.pelvis);
  for (int l = 0; l < limbs; ++l) {
    mfp_limb_def d;
    mfp_limb_def_default(&d, l);
    d.auto_extra_ray_distance = 1;  // long rays on the ground, short in the air
    d.extra_ray_distance_max = m(0.4);
    c.limbs.push_back(d);
  }
  return c;
}

constexpr double kSpeed = 1.0;  // the bipeds', m/s
constexpr double kStartZ = -1.0;

// The frame at which the bipeds reach z.
inline int32_t frame_at(double z) { return (int32_t)((z - kStartZ) / kSpeed * 60.0 + 0.5); }

// The bipeds' lane (x in [-1, 1], along +z): its ground, the two bipeds
// (characters 0 and 1: Mec's defaults and the 2.0 settings) and their
// segments. s->frames must be set.
void add_biped_lane(Scenario *s);

// A character standing still across two stairs of the lane with the 2.0
// settings, and its segment.
void add_stander(Scenario *s);

}  // namespace course_detail
}  // namespace sim
