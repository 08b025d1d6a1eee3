#include "double_quat.h"

#include <math.h>

#define DQ_PI 3.14159265358979323846

dvec dvec_of(mfp_vec3 v) {
    return dvec_make(mfp_fixed_to_double(v.x), mfp_fixed_to_double(v.y), mfp_fixed_to_double(v.z));
}

mfp_vec3 dvec_fixed(dvec v) {
    mfp_vec3 r = {mfp_fixed_from_double(v.x), mfp_fixed_from_double(v.y), mfp_fixed_from_double(v.z)};
    return r;
}

dvec dvec_make(double x, double y, double z) {
    dvec r = {x, y, z};
    return r;
}
dvec dvec_add(dvec a, dvec b) { return dvec_make(a.x + b.x, a.y + b.y, a.z + b.z); }
dvec dvec_sub(dvec a, dvec b) { return dvec_make(a.x - b.x, a.y - b.y, a.z - b.z); }
dvec dvec_scale(dvec a, double s) { return dvec_make(a.x * s, a.y * s, a.z * s); }
dvec dvec_cross(dvec a, dvec b) {
    return dvec_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
double dvec_dot(dvec a, dvec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double dvec_length(dvec a) { return sqrt(dvec_dot(a, a)); }
dvec dvec_unit(dvec a) { return dvec_scale(a, 1 / dvec_length(a)); }

static dquat dquat_make(dvec v, double w) {
    dquat q = {v.x, v.y, v.z, w};
    return q;
}
static dvec dquat_vector(dquat q) { return dvec_make(q.x, q.y, q.z); }

static dquat dquat_normalised(dquat q) {
    double n = sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    return dquat_make(dvec_scale(dquat_vector(q), 1 / n), q.w / n);
}

dquat dquat_of(mfp_quat q) {
    dquat r = {mfp_fixed_to_double(q.x), mfp_fixed_to_double(q.y), mfp_fixed_to_double(q.z),
               mfp_fixed_to_double(q.w)};
    return dquat_normalised(r);
}

mfp_quat dquat_fixed(dquat q) {
    mfp_quat r = {mfp_fixed_from_double(q.x), mfp_fixed_from_double(q.y), mfp_fixed_from_double(q.z),
                  mfp_fixed_from_double(q.w)};
    return r;
}

dquat dquat_identity(void) { return dquat_make(dvec_make(0, 0, 0), 1); }

dquat dquat_mul(dquat a, dquat b) {
    dvec av = dquat_vector(a), bv = dquat_vector(b);
    dvec v = dvec_add(dvec_add(dvec_scale(bv, a.w), dvec_scale(av, b.w)), dvec_cross(av, bv));
    return dquat_make(v, a.w * b.w - dvec_dot(av, bv));
}

dquat dquat_conj(dquat q) { return dquat_make(dvec_scale(dquat_vector(q), -1), q.w); }

dvec dquat_rotate(dquat q, dvec v) {
    dquat r = dquat_mul(dquat_mul(q, dquat_make(v, 0)), dquat_conj(q));
    return dquat_vector(r);
}

dquat dquat_between(dvec from, dvec to) {
    return dquat_normalised(dquat_make(dvec_cross(from, to), 1 + dvec_dot(from, to)));
}

double dquat_angle_deg(dquat q) { return 2 * atan2(dvec_length(dquat_vector(q)), fabs(q.w)) * 180 / DQ_PI; }

dvec dquat_axis(dquat q) { return dvec_scale(dvec_unit(dquat_vector(q)), q.w < 0 ? -1 : 1); }

double dquat_turn_deg(dquat a, dquat b) { return dquat_angle_deg(dquat_mul(b, dquat_conj(a))); }
