// The built-in course of mfp-sim: flat ground, a 15 degree ramp, a step up
// and a gap, built from the reference ground's primitives.
#pragma once

#include "mfp.h"

namespace sim {

struct Segment {
  const char *name;
  mfp_fixed z_begin, z_end;  // along the walk
};

constexpr int kSegmentCount = 5;
extern const Segment kSegments[kSegmentCount];

// Adds the course to g. MFP_OK or the first failing call's status.
mfp_status build_course(mfp_ground *g);

// The segment containing z, or -1.
int segment_at(mfp_fixed z);

// Ground height under (x, z) by a downward ray from 4 m up; false over the gap.
bool ground_height(mfp_ground *g, mfp_fixed x, mfp_fixed z, mfp_fixed *y);

}  // namespace sim
