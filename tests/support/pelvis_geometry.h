/* The pelvis offset's closed form (mfp.h above mfp_pelvis_def), in double, for expectations. */
#ifndef MFP_PELVIS_GEOMETRY_H
#define MFP_PELVIS_GEOMETRY_H

#include "double_quat.h"

/* The s with |d - s up| = length on the hip's side, for d = hip - target and a unit up: how far
   the hip must move down along up (negative: up) for the leg to be that long. */
double offset_for_leg_length(dvec d, dvec up, double length);

#endif
