// The reference ground: shapes on layers 0..31 and the nearest-hit query.
//
// Shapes are kept in the order they were added; a ray tests each shape whose
// layer is in its mask, in that order, and keeps a hit only when it is
// strictly nearer, so at equal distance the first shape added wins.
#pragma once

#include <stdint.h>

#include "allocator.h"
#include "array.h"
#include "box.h"
#include "heightfield.h"
#include "mesh.h"
#include "plane.h"
#include "ray.h"

namespace mfp::core {

enum ShapeKind : uint8_t { kShapePlane, kShapeBox, kShapeHeightfield, kShapeMesh };

struct ShapeRef {
  uint8_t kind;   // ShapeKind
  uint8_t layer;  // 0..31
  int32_t index;  // into the array of that kind
};

struct Ground {
  Allocator allocator;
  Array<ShapeRef> shapes;
  Array<Plane> planes;
  Array<Box> boxes;
  Array<Heightfield> heightfields;
  Array<Mesh> meshes;
};

void ground_init(Ground *g, const Allocator &a);
// Frees every shape and array.
void ground_release(Ground *g);

// Each returns false, with the ground unchanged, when the allocator fails.
// The heightfield and mesh versions take ownership of h / m only on success.
bool ground_add(Ground *g, const Plane &p, int32_t layer);
bool ground_add(Ground *g, const Box &b, int32_t layer);
bool ground_add(Ground *g, const Heightfield &h, int32_t layer);
bool ground_add(Ground *g, const Mesh &m, int32_t layer);

// The nearest hit within max_distance among the layers in the ray's mask,
// kMiss if none. The hit satisfies the raycast contract: 0 <= distance <=
// max_distance, point = origin + direction * distance rounded, unit normal
// with dot(normal, direction) < 0. A hit whose point does not fit in Q16.16
// is a miss.
Hit ground_raycast(const Ground &g, const Ray &ray);

}  // namespace mfp::core
