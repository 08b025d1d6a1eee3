#include "ground_build.h"

namespace sim {

mfp_ground *build_ground(const std::vector<Shape> &shapes, std::string *error) {
  mfp_ground *g = nullptr;
  if (mfp_ground_create(nullptr, &g) != MFP_OK) {
    *error = "cannot create the ground";
    return nullptr;
  }
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Shape &s = shapes[i];
    mfp_status st = MFP_OK;
    switch (s.kind) {
      case ShapeKind::kPlane: st = mfp_ground_add_plane(g, s.point, s.vector, s.layer); break;
      case ShapeKind::kBox: st = mfp_ground_add_box(g, s.point, s.vector, s.rotation, s.layer); break;
      case ShapeKind::kHeightfield:
        st = mfp_ground_add_heightfield(g, s.point, s.cell, s.columns, s.rows, s.heights.data(), s.layer);
        break;
      case ShapeKind::kMesh:
        st = mfp_ground_add_triangles(g, s.vertices.data(), (int32_t)s.vertices.size(), s.indices.data(),
                                      (int32_t)s.indices.size(), s.layer);
        break;
    }
    const bool moving = s.velocity.x != 0 || s.velocity.y != 0 || s.velocity.z != 0;
    if (st == MFP_OK && moving) st = mfp_ground_set_velocity(g, (int32_t)i, s.velocity);
    if (st != MFP_OK) {
      *error = "ground[" + std::to_string(i) + "]: " + mfp_status_name(st);
      mfp_ground_destroy(g);
      return nullptr;
    }
  }
  return g;
}

}  // namespace sim
