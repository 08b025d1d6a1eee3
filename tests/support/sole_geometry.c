#include "sole_geometry.h"

#include "test_world.h"

void sole_corners(const mfp_limb_output *o, sole_size size, double corners[4][3]) {
    static const double right[3] = {1, 0, 0}, up[3] = {0, 1, 0}, forward[3] = {0, 0, 1};
    double x[3], y[3], z[3];
    rotate_d(o->ik_rotation, right, x);
    rotate_d(o->ik_rotation, up, y);
    rotate_d(o->ik_rotation, forward, z);
    const double ankle[3] = {dbl(o->ik_position.x), dbl(o->ik_position.y), dbl(o->ik_position.z)};
    for (int c = 0; c < 4; ++c) {
        const double along = c >= 2 ? size.length : 0, side = c % 2 ? size.half_width : -size.half_width;
        for (int i = 0; i < 3; ++i) corners[c][i] = ankle[i] - y[i] * size.height + z[i] * along + x[i] * side;
    }
}

void sole_heights_over_plane(const mfp_limb_output *o, sole_size size, const double point[3], const double normal[3],
                             double *lowest, double *highest) {
    double corners[4][3];
    sole_corners(o, size, corners);
    for (int c = 0; c < 4; ++c) {
        double h = 0;
        for (int i = 0; i < 3; ++i) h += (corners[c][i] - point[i]) * normal[i];
        if (c == 0 || h < *lowest) *lowest = h;
        if (c == 0 || h > *highest) *highest = h;
    }
}
