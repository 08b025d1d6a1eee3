/* An independent double-precision sphere sweep, for checking the reference ground's (mfp_ground_raycast
   with radius > 0): brute force over every face, edge and vertex of a shape, with the textbook
   formulas (ray against plane, cylinder and sphere), nothing shared with the library's integer code.

   The sphere's centre travels o + d * t, t in [0, tmax], d as given (any length). A sweep reports
   the first contact: t, the point touched and the normal there (unit, toward the centre). A shape
   the sphere touches at t = 0 is not hit: GSO_TOUCHING. */
#ifndef MFP_GROUND_SPHERE_ORACLE_H
#define MFP_GROUND_SPHERE_ORACLE_H

enum { GSO_TOUCHING = -1, GSO_MISS = 0, GSO_HIT = 1 };

typedef struct gso_sweep {
    double o[3], d[3], r, tmax;
} gso_sweep;

typedef struct gso_hit {
    double t;
    double point[3];
    double normal[3];
} gso_hit;

/* The first contact, *best updated when nearer than best->t (set best->t to tmax + 1 or more
   before the first call). Each returns GSO_TOUCHING, GSO_MISS or GSO_HIT. */
int gso_plane(const gso_sweep *s, const double point[3], const double normal[3], gso_hit *best);
int gso_triangle(const gso_sweep *s, const double a[3], const double b[3], const double c[3], gso_hit *best);
/* A box: centre, half extents, and its rotation as a quaternion (x, y, z, w), any length. */
int gso_box(const gso_sweep *s, const double centre[3], const double half[3], const double q[4], gso_hit *best);

#endif
