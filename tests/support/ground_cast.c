#include "ground_cast.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "test_world.h"

mfp_hit ground_cast(mfp_ground *g, mfp_ray r) {
    mfp_hit h;
    memset(&h, 0, sizeof h);
    if (mfp_ground_raycast(&r, &h, 1, g) != 0) h.hit = -1;
    return h;
}

mfp_ray ground_sweep(double x, double y, double z, mfp_vec3 dir, double radius, double length) {
    mfp_ray r;
    memset(&r, 0, sizeof r);
    r.origin = v3(x, y, z);
    r.direction = dir;
    r.max_distance = fx(length);
    r.radius = fx(radius);
    r.layer_mask = 0xFFFFFFFFu;
    return r;
}

const char *ground_hit_fault(const mfp_ray *r, const mfp_hit *h) {
    if (h->hit != 1) return "not a hit";
    if (h->distance < 0 || h->distance > r->max_distance) return "distance outside 0..max_distance";
    double gap = 0, facing = 0, length = 0;
    const mfp_fixed o[3] = {r->origin.x, r->origin.y, r->origin.z}, d[3] = {r->direction.x, r->direction.y, r->direction.z};
    const mfp_fixed p[3] = {h->point.x, h->point.y, h->point.z}, n[3] = {h->normal.x, h->normal.y, h->normal.z};
    for (int i = 0; i < 3; ++i) {
        const double c = dbl(o[i]) + dbl(d[i]) * dbl(h->distance);
        gap += (dbl(p[i]) - c) * (dbl(p[i]) - c);
        facing += dbl(n[i]) * dbl(d[i]);
        length += dbl(n[i]) * dbl(n[i]);
    }
    if (sqrt(gap) > dbl(r->radius) + 1.0 / 256.0) return "point farther than radius + 1/256 m from the centre";
    if (!(length > 0) || facing > 0) return "normal zero or facing away";
    return NULL;
}

const char *ground_hit_differs(mfp_ground *g, mfp_ray r, double distance, double px, double py, double pz,
                               double tolerance) {
    static char message[160];
    const mfp_hit h = ground_cast(g, r);
    const char *fault = ground_hit_fault(&r, &h);
    if (fault) return fault;
    const double got[4] = {dbl(h.distance), dbl(h.point.x), dbl(h.point.y), dbl(h.point.z)};
    const double want[4] = {distance, px, py, pz};
    static const char *const names[4] = {"distance", "point.x", "point.y", "point.z"};
    for (int i = 0; i < 4; ++i)
        if (fabs(got[i] - want[i]) > tolerance) {
            snprintf(message, sizeof message, "%s %.6f, expected %.6f (off by %.6f m)", names[i], got[i], want[i],
                     got[i] - want[i]);
            return message;
        }
    return NULL;
}
