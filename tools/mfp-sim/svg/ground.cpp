// The picture's ground and its vertical rays (ground.h).
#include "ground.h"

#include <stdio.h>
#include <string.h>

#include <algorithm>

#include "geometry.h"

namespace sim {
namespace svg_detail {
namespace {

// Within the coordinates mfp accepts.
double clamp_coord(double v) { return std::max(-16000.0, std::min(16000.0, v)); }

}  // namespace

mfp_ground *build_terrain_ground(const Scenario &s, std::string *note) {
  mfp_ground *g = nullptr;
  mfp_status st = mfp_ground_create(nullptr, &g);
  if (st != MFP_OK) {
    *note = std::string("terrain not drawn: mfp_ground_create: ") + mfp_status_name(st);
    return nullptr;
  }
  for (size_t i = 0; i < s.ground.size(); ++i) {
    const Shape &sh = s.ground[i];
    switch (sh.kind) {
      case ShapeKind::kPlane: st = mfp_ground_add_plane(g, sh.point, sh.vector, sh.layer); break;
      case ShapeKind::kBox: st = mfp_ground_add_box(g, sh.point, sh.vector, sh.rotation, sh.layer); break;
      case ShapeKind::kHeightfield:
        if (sh.columns < 0 || sh.rows < 0 || (int64_t)sh.columns * sh.rows != (int64_t)sh.heights.size())
          st = MFP_ERR_INVALID_ARG;
        else
          st = mfp_ground_add_heightfield(g, sh.point, sh.cell, sh.columns, sh.rows, sh.heights.data(), sh.layer);
        break;
      case ShapeKind::kMesh:
        if (sh.vertices.size() > 0x7FFFFFFF || sh.indices.size() > 0x7FFFFFFF)
          st = MFP_ERR_INVALID_ARG;
        else
          st = mfp_ground_add_triangles(g, sh.vertices.data(), (int32_t)sh.vertices.size(), sh.indices.data(),
                                        (int32_t)sh.indices.size(), sh.layer);
        break;
    }
    if (st != MFP_OK) {
      char buf[160];
      snprintf(buf, sizeof buf, "terrain not drawn: ground shape %zu: %s", i, mfp_status_name(st));
      *note = buf;
      mfp_ground_destroy(g);
      return nullptr;
    }
  }
  return g;
}

void ground_heights(mfp_ground *g, uint32_t mask, const std::vector<double> &xs, const std::vector<double> &zs,
                    double top, double bottom, std::vector<double> *ys, std::vector<bool> *hit) {
  const size_t n = xs.size();
  ys->assign(n, 0);
  hit->assign(n, false);
  if (!g || n == 0) return;
  top = clamp_coord(top);
  bottom = clamp_coord(bottom);
  std::vector<mfp_ray> rays(n);
  std::vector<mfp_hit> hits(n);
  for (size_t i = 0; i < n; ++i) {
    mfp_ray &r = rays[i];
    memset(&r, 0, sizeof r);
    r.origin = {mfp_fixed_from_double(clamp_coord(xs[i])), mfp_fixed_from_double(top),
                mfp_fixed_from_double(clamp_coord(zs[i]))};
    r.direction = {0, -MFP_FIXED_ONE, 0};
    r.max_distance = mfp_fixed_from_double(std::max(0.0, top - bottom));
    r.layer_mask = mask;
    r.kind = MFP_RAY_FOOT;
  }
  if (mfp_ground_raycast(rays.data(), hits.data(), (int32_t)n, g) != 0) return;
  for (size_t i = 0; i < n; ++i) {
    (*hit)[i] = hits[i].hit == 1;
    (*ys)[i] = d(hits[i].point.y);
  }
}

}  // namespace svg_detail
}  // namespace sim
