/* One ray (or swept sphere) through the reference ground, for the tests of its geometry. */
#ifndef MFP_GROUND_CAST_H
#define MFP_GROUND_CAST_H

#include "mfp.h"

/* The hit of r on g, starting from a cleared hit; hit is -1 (neither a hit nor a miss, so that any
   check of it fails) when mfp_ground_raycast itself refuses. */
mfp_hit ground_cast(mfp_ground *g, mfp_ray r);

/* A ray from (x, y, z) along dir, of the given radius and length, seeing every layer. */
mfp_ray ground_sweep(double x, double y, double z, mfp_vec3 dir, double radius, double length);

/* NULL when h is a hit that passes mfp's hit check for r (mfp.h, mfp_raycast_fn: distance in
   0..max_distance, point within radius + 1/256 m of the centre there, a non-zero normal facing the
   ray), judged in double; else what is wrong. */
const char *ground_hit_fault(const mfp_ray *r, const mfp_hit *h);

/* NULL when r hits g consistently (as above) at the given distance and point, each within
   `tolerance` m; else what differs, in a static buffer. */
const char *ground_hit_differs(mfp_ground *g, mfp_ray r, double distance, double px, double py, double pz,
                               double tolerance);

#endif
