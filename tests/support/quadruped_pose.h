/* The quadruped of the body alignment tests and the slopes it stands on. Feet 0, 1 behind, hands
   2, 3 in front; the body faces `yaw` degrees about +Y (0: +Z). Each FK ankle is 0.09 m above the
   ground (so the foot ray finds it: the placed ankle is 0.1 above its contact), its hip 0.8 above
   it and its knee bent 0.3 forward (thigh and calf 0.5 m each); the root is the hips' centre. */
#ifndef MFP_QUADRUPED_POSE_H
#define MFP_QUADRUPED_POSE_H

#include "double_quat.h"
#include "mfp.h"

/* The body's forward and side (+X turned by yaw) in the level plane. */
dvec body_forward(double yaw);
dvec body_side(double yaw);

/* The unit normal of the ground through the origin that rises `pitch` degrees along the body's
   forward and `roll` degrees along its side. */
dvec slope_normal(double yaw, double pitch, double roll);

/* The pose on that ground, with steps of dt seconds. */
mfp_frame_input quadruped_on(dvec normal, double yaw, double dt);

/* Moves one limb's FK leg (ankle, knee, hip as above) over (x, z) of that ground; the root stays. */
void set_paw(mfp_frame_input *in, int limb, dvec normal, double x, double z, dvec forward);

#endif
