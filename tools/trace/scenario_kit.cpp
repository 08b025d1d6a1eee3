// The golden scenarios' shared parts (scenario_kit.h).
#include "scenario_kit.h"

#include <math.h>
#include <string.h>

#include <memory>

namespace trace {

mfp_fixed f(double v) { return mfp_fixed_from_double(v); }
mfp_vec3 v3(double x, double y, double z) { return mfp_vec3{f(x), f(y), f(z)}; }
mfp_quat yaw(double degrees, double ax, double ay, double az) {
  double h = degrees * M_PI / 360;
  return mfp_quat{f(ax * sin(h)), f(ay * sin(h)), f(az * sin(h)), f(cos(h))};
}

void box(mfp_ground *g, double x0, double x1, double y0, double y1, double z0, double z1, int layer) {
  mfp_ground_add_box(g, v3((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2), v3((x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2),
                     kIdentity, layer);
}

bool quad(mfp_ground *g, mfp_vec3 a, mfp_vec3 b, mfp_vec3 c, mfp_vec3 d) {
  const mfp_vec3 corners[4] = {a, b, c, d};
  const int32_t triangles[6] = {0, 1, 2, 0, 2, 3};
  return mfp_ground_add_triangles(g, corners, 4, triangles, 6, 0) == MFP_OK;
}

double ground_height(mfp_ground *g, double x, double z, double fallback) {
  mfp_ray ray = {};
  ray.origin = v3(x, 10, z);
  ray.direction = {0, -MFP_FIXED_ONE, 0};
  ray.max_distance = f(20);
  ray.layer_mask = 1;  // layer 0: the walkable course
  mfp_hit hit = {};
  if (mfp_ground_raycast(&ray, &hit, 1, g) != 0 || !hit.hit) return fallback;
  return mfp_fixed_to_double(hit.point.y);
}

mfp_limb_def limb_def(int limb) {
  mfp_limb_def d;
  mfp_limb_def_default(&d, limb);
  d.auto_extra_ray_distance = 1;
  d.extra_ray_distance_max = f(0.4);
  return d;
}

CharacterSetup character(int limbs, void (*tune)(mfp_limb_def *)) {
  CharacterSetup c;
  mfp_pelvis_def_default(&c.pelvis);
  for (int l = 0; l < limbs; ++l) {
    c.limbs.push_back(limb_def(l));
    if (tune) tune(&c.limbs.back());
  }
  return c;
}

mfp_frame_input empty_input() {
  mfp_frame_input in;
  memset(&in, 0, sizeof in);
  in.struct_size = sizeof in;
  in.dt = 1092;  // 1/60 s
  in.root_rotation = kIdentity;
  return in;
}


void walk(const Gait &g, mfp_ground *ground, double t, double *root_y, mfp_frame_input *in) {
  static const double kOffsets[4] = {0, 0.5, 0.25, 0.75};
  const double z = g.z0 + g.speed * t;
  *root_y = ground_height(ground, g.x, z, *root_y);
  in->root_position = v3(g.x, *root_y, z);
  const double stride = g.speed * g.period / 2;
  for (int l = 0; l < g.limbs; ++l) {
    double p = fmod(t / g.period + kOffsets[l] + g.phase, 1.0);
    double local, lift = 0;
    const double stance_end = stride / 2 - stride * (1 - g.slide);
    if (p < 0.5) {
      local = stride / 2 - stride * (1 - g.slide) * (2 * p);
    } else {
      double s = 2 * p - 1;
      local = stance_end + (stride / 2 - stance_end) * s;
      lift = 4 * g.lift * s * (1 - s);
    }
    const double side = (l % 2 ? 1 : -1) * (l < 2 ? 0.12 : 0.15), ahead = l < 2 ? 0 : 0.6;
    mfp_limb_pose &pose = in->limbs[l];
    pose.foot_position = v3(g.x + side, *root_y + 0.08 + lift, z + local + ahead);
    pose.foot_rotation = yaw(g.yaw_amp * sin(2 * M_PI * t / g.period + l));
    pose.knee_position = v3(g.x + side, *root_y + 0.5 + lift / 2, z + local / 2 + ahead + 0.05);
    pose.hip_position = v3(g.x + side, *root_y + g.hip, z + ahead);
  }
}

std::function<void(int, std::vector<mfp_frame_input> *)> walking(std::vector<Gait> gaits, mfp_ground *ground) {
  auto root_y = std::make_shared<std::vector<double>>(gaits.size(), 0.0);
  return [gaits, ground, root_y](int frame, std::vector<mfp_frame_input> *inputs) {
    for (size_t i = 0; i < gaits.size(); ++i) {
      mfp_frame_input in = empty_input();
      walk(gaits[i], ground, frame / 60.0, &(*root_y)[i], &in);
      (*inputs)[i] = in;
    }
  };
}

}  // namespace trace
