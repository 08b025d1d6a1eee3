/* cmocka checks of reference-ground hits, for the swept-sphere tests: include after cmocka.h.
   Distances and points within 1/1024 m (TOL); see ground_cast.h for what is checked. */
#ifndef MFP_GROUND_CHECKS_H
#define MFP_GROUND_CHECKS_H

#include <math.h>

#include "ground_cast.h"
#include "test_world.h"

#define TOL (1.0 / 1024.0)

/* Fails the test with the reason, if any. */
static inline void check(const char *fault) {
    if (fault) fail_msg("%s", fault);
}
static inline void assert_near(double got, double want) {
    if (fabs(got - want) > TOL) fail_msg("%.6f, expected %.6f (off by %.6f m)", got, want, got - want);
}
static inline mfp_vec3 down(void) { return v3(0, -1, 0); }

#define assert_consistent(r, h) check(ground_hit_fault((r), (h)))
#define assert_hit_at(g, r, d, x, y, z) check(ground_hit_differs((g), (r), (d), (x), (y), (z), TOL))

#endif
