/* The sole of a placed foot, from the output alone, for tests that hold it to the ground: the
   rectangle foot_height under the ankle along the foot's up, from the ankle to foot_length along
   its forward and foot_half_width to each side. For an FK foot rotation that is a yaw about +Y
   (the limb's up), the placed foot's axes are ik_rotation applied to +X (right), +Y (up) and +Z
   (forward). Double precision, independent of the library's own rules. */
#ifndef MFP_SOLE_GEOMETRY_H
#define MFP_SOLE_GEOMETRY_H

#include "mfp.h"

typedef struct sole_size {
    double height, length, half_width; /* foot_height, foot_length, foot_half_width */
} sole_size;

/* The four corners: heel left, heel right, toe left, toe right. */
void sole_corners(const mfp_limb_output *o, sole_size size, double corners[4][3]);

/* The lowest and highest of the corners' signed heights over the plane through point with unit
   normal (positive on the normal's side). */
void sole_heights_over_plane(const mfp_limb_output *o, sole_size size, const double point[3], const double normal[3],
                             double *lowest, double *highest);

#endif
