#include "pelvis_geometry.h"

#include <math.h>

double offset_for_leg_length(dvec d, dvec up, double length) {
    const double along = dvec_dot(d, up);
    const double across_sq = dvec_dot(d, d) - along * along;
    return along - sqrt(length * length - across_sq);
}
