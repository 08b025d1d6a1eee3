/* Reading version-1 traces (mfp 1.x's; TRACE_FORMAT.md, "Version 1"), for
   mfp-trace-upgrade only: every other reader takes version 2. Version 1
   differs in five records, each read here by trace_io.h's shared decoder
   with 1.x's layout: a limb definition has 1.x's 27 fields (2.0's six take
   their defaults), a pelvis definition 1.x's five (2.0's five take theirs),
   a raw hit has no surface velocity, the rays hash leaves radius out, and
   the output hash leaves body_rotation out. The state hashes are 1.x's,
   which 2.0 cannot compute. */
#ifndef MFP_TRACE_V1_H
#define MFP_TRACE_V1_H

#include "trace_io.h"

#define TRACE_VERSION_1 1

/* A 1.x limb definition: 2.0's fields stay at their defaults, which give
   1.x's placements. */
static inline void trace_v1_get_limb_def(trace_in *in, mfp_limb_def *d) {
    mfp_limb_def_default(d, 0);
    TRACE_LIMB_DEF_FIELDS_1X(TRACE_GET_FIELD, d)
}

/* A 1.x pelvis definition: 2.0's fields stay at their defaults (no offset
   cap, 1.x's 0.15 s damping, no body alignment). */
static inline void trace_v1_get_pelvis_def(trace_in *in, mfp_pelvis_def *d) {
    mfp_pelvis_def_default(d);
    TRACE_PELVIS_DEF_FIELDS_1X(TRACE_GET_FIELD, d)
}

static const trace_def_layout trace_layout_1 = {trace_v1_get_limb_def, trace_v1_get_pelvis_def};

static inline int trace_v1_get_character(trace_in *in, trace_character *c) {
    return trace_get_character_with(in, c, &trace_layout_1);
}

static inline int trace_v1_get_call(trace_in *in, trace_call *c) {
    return trace_get_call_with(in, c, &trace_layout_1);
}

/* A hit as version 1 stored it; its surface velocity is 0. */
static inline int trace_v1_get_hit(trace_in *in, const mfp_ray *r, mfp_hit *h) {
    return trace_get_hit_with(in, r, h, 0);
}

/* The rays hash of version 1: every 1.x field of mfp_ray (all but radius). */
static inline uint64_t trace_v1_rays_hash(const mfp_ray *rays, int32_t count) {
    return trace_rays_hash_with(rays, count, 0);
}

/* The output hash of version 1: every 1.x field of mfp_frame_output (all but
   body_rotation). */
static inline uint64_t trace_v1_output_hash(const mfp_frame_output *f) { return trace_output_hash_with(f, 0); }

#endif
