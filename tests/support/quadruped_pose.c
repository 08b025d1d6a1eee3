#include "quadruped_pose.h"

#include <math.h>

#include "ground_scene.h"
#include "test_world.h"

#define QP_PI 3.14159265358979323846

/* Each paw's place in the body frame: across (side) and along (forward). */
static const double kAcross[MFP_LIMB_COUNT] = {-0.15, 0.15, -0.15, 0.15};
static const double kAlong[MFP_LIMB_COUNT] = {-0.4, -0.4, 0.5, 0.5};

dvec body_forward(double yaw) { return dvec_make(sin(yaw * QP_PI / 180), 0, cos(yaw * QP_PI / 180)); }
dvec body_side(double yaw) { return dvec_make(cos(yaw * QP_PI / 180), 0, -sin(yaw * QP_PI / 180)); }

dvec slope_normal(double yaw, double pitch, double roll) {
    const dvec up = {0, 1, 0};
    dvec n = dvec_sub(up, dvec_scale(body_forward(yaw), tan(pitch * QP_PI / 180)));
    return dvec_unit(dvec_sub(n, dvec_scale(body_side(yaw), tan(roll * QP_PI / 180))));
}

void set_paw(mfp_frame_input *in, int limb, dvec normal, double x, double z, dvec forward) {
    const dvec ankle = {x, plane_height(normal, x, z) + 0.09, z};
    in->limbs[limb].foot_position = dvec_fixed(ankle);
    const dvec knee = dvec_add(dvec_add(ankle, dvec_make(0, 0.4, 0)), dvec_scale(forward, 0.3));
    in->limbs[limb].knee_position = dvec_fixed(knee);
    in->limbs[limb].hip_position = dvec_fixed(dvec_add(ankle, dvec_make(0, 0.8, 0)));
}

mfp_frame_input quadruped_on(dvec normal, double yaw, double dt) {
    const mfp_quat heading = quat_axis_angle(0, 1, 0, yaw);
    const dvec forward = body_forward(yaw), side = body_side(yaw);
    mfp_frame_input in = test_frame(dt, v3(0, 0, 0), heading);
    in.root_rotation = heading;
    dvec hips = {0, 0, 0};
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        const dvec at = dvec_add(dvec_scale(side, kAcross[l]), dvec_scale(forward, kAlong[l]));
        set_paw(&in, l, normal, at.x, at.z, forward);
        hips = dvec_add(hips, dvec_of(in.limbs[l].hip_position));
    }
    in.root_position = dvec_fixed(dvec_scale(hips, 1.0 / MFP_LIMB_COUNT));
    return in;
}
