/* Vectors and unit quaternions in double, for expectations that are worked out
   independently of the library's fixed-point rotations (body alignment, the turned leg chain). */
#ifndef MFP_DOUBLE_QUAT_H
#define MFP_DOUBLE_QUAT_H

#include "mfp.h"

typedef struct dvec {
    double x, y, z;
} dvec;

typedef struct dquat { /* unit; q * v * conj(q) rotates v, as mfp_quat */
    double x, y, z, w;
} dquat;

dvec dvec_of(mfp_vec3 v);
mfp_vec3 dvec_fixed(dvec v); /* rounded to nearest */
dvec dvec_make(double x, double y, double z);
dvec dvec_add(dvec a, dvec b);
dvec dvec_sub(dvec a, dvec b);
dvec dvec_scale(dvec a, double s);
dvec dvec_cross(dvec a, dvec b);
double dvec_dot(dvec a, dvec b);
double dvec_length(dvec a);
dvec dvec_unit(dvec a);

/* The library's quaternion, normalised. */
dquat dquat_of(mfp_quat q);
mfp_quat dquat_fixed(dquat q);
dquat dquat_identity(void);
dquat dquat_mul(dquat a, dquat b);
dquat dquat_conj(dquat q);
dvec dquat_rotate(dquat q, dvec v);
/* The shortest rotation taking the unit vector `from` onto the unit vector `to` (not opposite). */
dquat dquat_between(dvec from, dvec to);
/* Its angle in degrees, 0..180: 2 atan2(|v|, |w|), well conditioned at small angles. */
double dquat_angle_deg(dquat q);
/* Its unit axis, for the sign of w that makes the angle at most 180 (q not the identity). */
dvec dquat_axis(dquat q);
/* The angle in degrees of the rotation from a to b (of b * conj(a)). */
double dquat_turn_deg(dquat a, dquat b);

#endif
