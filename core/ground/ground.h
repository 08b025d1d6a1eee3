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
  vec3 velocity;  // reported by every hit on the shape; 0 unless set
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

// The number of shapes added so far; shapes are numbered 0.. in that order.
inline int32_t ground_shape_count(const Ground &g) { return (int32_t)g.shapes.size; }

// Sets the velocity that hits on shape `shape` (< ground_shape_count) report.
void ground_set_velocity(Ground *g, int32_t shape, vec3 velocity);

// Whether every corner of the box lies within +-kMaxCoordinate, as a move keeps it (so a box
// that is added may also be moved and moved back).
bool box_inside_world(const Box &b);

// Moves shape `shape` (< ground_shape_count) by delta, its bounds with it.
// False, with the shape unmoved, when any of its points would leave
// +-kMaxCoordinate: a plane's point; a box's centre and corners (as rounded
// to Q16.16); every vertex of a heightfield or a mesh.
bool ground_move_shape(Ground *g, int32_t shape, vec3 delta);

// The nearest-hit query itself is ground_raycast.h's.

}  // namespace mfp::core
