// Fixed-point unit quaternions (x, y, z, w), Hamilton convention: q * v * q^-1
// rotates v; a * b applies b first.
#pragma once

#include "math/vec3.h"

namespace mfp::core {

struct quat {
  fx x, y, z, w;
};

constexpr quat kIdentity = {0, 0, 0, kOne};

inline bool operator==(quat a, quat b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }

inline quat conjugate(quat q) { return {-q.x, -q.y, -q.z, q.w}; }
inline int64_t dot_raw(quat a, quat b) {
  return (int64_t)a.x * b.x + (int64_t)a.y * b.y + (int64_t)a.z * b.z + (int64_t)a.w * b.w;
}

// Product, renormalised so chains of products do not drift.
quat mul(quat a, quat b);

// a * b unrounded: Q32.32 components (x, y, z, w).
void mul_raw(quat a, quat b, int64_t out[4]);

// a * b for a wide a (x, y, z, w: any scale, components within +-2^35), normalised and rounded
// once: a turn kept in more precision than Q16.16 until it is applied.
quat mul_wide(const int64_t a[4], quat b);

// Rotates v (any magnitude up to +-2^30 raw) by the unit quaternion q.
vec3 rotate(quat q, vec3 v);

// False for the zero quaternion.
bool normalize(quat q, quat *out);

// Normalised linear interpolation along the shorter arc; t in 0..1.
quat nlerp(quat a, quat b, fx t);

// An orthonormal, right-handed frame: a rotation's matrix columns (x = y cross z).
struct Frame {
  vec3 x, y, z;
};

// The rotation taking frame `from` onto frame `to`: the matrix to * from^T, in Q32.32, and one
// quaternion from it (Shepperd's method: no square root beyond the normalise), so the frames'
// own rounding is absorbed by its one normalisation.
quat rotation_between(const Frame &from, const Frame &to);

// The same rotation unnormalised, for frames whose axes are not unit but equally long within each
// frame (components below 2^29): q is Shepperd's candidate (x, y, z, w) for the matrix
// to * from^T, `one` that matrix's scale (the product of the two frames' axis lengths, in its
// units); q's components are within 8 * one.
void rotation_between_raw(const Frame &from, const Frame &to, int64_t one, int64_t q[4]);

// rotation_between(from, to) * r, rounded once.
quat rotation_between(const Frame &from, const Frame &to, quat r);

}  // namespace mfp::core
