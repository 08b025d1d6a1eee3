// A solid oriented box. A ray that starts inside it (or on its surface,
// heading out) does not hit it; a ray that touches an edge or a corner does.
#pragma once

#include "nearest.h"
#include "math/quat.h"
#include "ray_query.h"
#include "math/vec3.h"

namespace mfp::core {

constexpr int64_t kAxisOne = (int64_t)1 << 27;  // the axes' unit

struct Box {
  vec3 center;      // within +-2^30 raw
  int64_t half[3];  // half extents, Q16.16 times 2^27 (the axes' scale)
  wide3 axis[3];    // the rotated x, y, z axes, unit with 27 fraction bits
};

// center within +-2^30 raw; half extents in (0, 2^30] raw; rotation any
// non-zero quaternion: the box is rotated by q / |q|, computed exactly (not
// from a rounded unit quaternion) so faces far from the centre stay put.
// False otherwise.
bool make_box(vec3 center, vec3 half_extents, quat rotation, Box *out);

// A parameter t = num / den, den > 0 (num and den in the same units).
struct Fraction {
  int64_t num, den;
};

// a < b exactly: num and den are below 2^60 and 2^45, so the cross products
// need 128 bits.
bool less(Fraction a, Fraction b);

// Where a ray meets a box: the parameter it enters at, and the face it enters
// through (its axis, and the sign of its outward normal along it).
struct SlabEntry {
  Fraction enter;
  int face;
  int64_t face_sign;
};

enum class BoxEntry { kMiss, kInside, kEnters };

// The ray against the box grown by `grow` on every half extent (in their
// units, 2^27 per raw unit; 0 for the box itself). kEnters fills *out;
// kInside (the origin inside, or on the surface heading out) fills it too,
// with a negative entry.
BoxEntry enter_box(const Box &b, const RayQuery &q, int64_t grow, SlabEntry *out);

// The eight corners, raw and rounded: corner k is centre + sum over axes a of
// (bit a of k ? +1 : -1) * half[a] * axis[a].
void box_corners(const Box &b, int64_t out[8][3]);

// Slab test with exact rational parameters. At an edge or corner, where the
// ray enters several faces at once, the normal is the first axis's face (x,
// then y, then z).
void intersect(const Box &b, const RayQuery &q, Nearest *best);

}  // namespace mfp::core
