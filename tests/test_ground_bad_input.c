/* The reference ground's bad input and memory (mfp_ground_*), through the
 * public C API only (docs/DESIGN.md, "Bad input"); tests/test_ground.c holds
 * its geometry.
 *
 * Every failing call must return the status mfp.h documents (a bad layer,
 * count or index, a zero normal or a non-rotation: MFP_ERR_INVALID_ARG; a
 * coordinate or size out of range: MFP_ERR_RANGE; NULL: MFP_ERR_NULL; the
 * allocator refusing: MFP_ERR_NO_MEMORY), leave nothing allocated, and leave
 * the ground answering a fan of probe rays exactly as before; sound calls
 * afterwards still succeed. tests/test_contract.c's cells take a sample of
 * these on its fixture; this file holds every case. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "counting_allocator.h"
#include "mfp.h"
#include "test_world.h"

#define ONE MFP_FIXED_ONE
#define MAXC ((mfp_fixed)MFP_MAX_COORDINATE * ONE)
#define COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))
#define PROBES 28

static const mfp_quat kIdentity = {0, 0, 0, ONE};

static mfp_vec3 v3r(mfp_fixed x, mfp_fixed y, mfp_fixed z) {
    mfp_vec3 r = {x, y, z};
    return r;
}

/* Two fans of rays straight down over the scenes: what "the ground as it was" means. */
static void probe_rays(mfp_ray rays[PROBES]) {
    memset(rays, 0, PROBES * sizeof rays[0]);
    for (int i = 0; i < PROBES; ++i) {
        mfp_ray *r = &rays[i];
        if (i < 16) r->origin = v3r((i % 4 - 2) * ONE / 2 + ONE / 7, 3 * ONE, (i / 4 - 2) * ONE / 2 + ONE / 9);
        else r->origin = v3((i - 16) % 4 - 1.5, 5, (i - 16) / 4 - 1);
        r->direction = v3r(0, -ONE, 0);
        r->max_distance = 10 * ONE;
        r->layer_mask = 0xFFFFFFFFu;
    }
}
static void probe(mfp_ground *g, mfp_hit hits[PROBES]) {
    mfp_ray rays[PROBES];
    probe_rays(rays);
    memset(hits, 0, PROBES * sizeof hits[0]);
    assert_int_equal(mfp_ground_raycast(rays, hits, PROBES, g), 0);
}

/* Scene 0: a plane, a box, a heightfield and a triangle, on layers 0 to 3. Scene 1: a plane at
   y = -1, under which anything added by mistake would show. */
static mfp_ground *make_scene(const mfp_allocator *a, int scene) {
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(a, &g), MFP_OK);
    assert_non_null(g);
    if (scene == 1) {
        assert_int_equal(mfp_ground_add_plane(g, v3(0, -1, 0), v3(0, 1, 0), 0), MFP_OK);
        return g;
    }
    assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), v3(0, 1, 0), 0), MFP_OK);
    assert_int_equal(mfp_ground_add_box(g, v3r(ONE / 2, 0, ONE / 2), v3r(ONE / 4, ONE / 4, ONE / 4), kIdentity, 1),
                     MFP_OK);
    static const mfp_fixed heights[9] = {0, ONE / 8, 0, ONE / 8, ONE / 4, ONE / 8, 0, ONE / 8, 0};
    assert_int_equal(mfp_ground_add_heightfield(g, v3r(-ONE, ONE / 16, -ONE), ONE / 2, 3, 3, heights, 2), MFP_OK);
    static const mfp_vec3 verts[3] = {{-ONE, ONE / 3, 0}, {0, ONE / 3, 0}, {-ONE, ONE / 3, ONE}};
    static const int32_t idx[3] = {0, 1, 2};
    assert_int_equal(mfp_ground_add_triangles(g, verts, 3, idx, 3, 3), MFP_OK);
    return g;
}

/* Picks the k-th CASE of a list: each names its call, its status and what it breaks. */
typedef struct pick {
    int k, i;
    mfp_status want;
    const char *what;
} pick;
#define CASE(want_, what_, call)          \
    if (p->i++ == p->k) {                 \
        p->want = (want_), p->what = (what_); \
        return (call);                    \
    }
#define NO_CASE 1

static const mfp_fixed kFlat[16] = {0};
/* A quad of two triangles at y = 0.5; the seventh index makes index_count 7 readable. */
static const mfp_vec3 kQuad[4] = {{-ONE, ONE / 2, -ONE}, {ONE, ONE / 2, -ONE}, {ONE, ONE / 2, ONE}, {-ONE, ONE / 2, ONE}};
static const int32_t kQuadIndices[7] = {0, 1, 2, 0, 2, 3, 0};
static const mfp_vec3 kTriangle[3] = {{-ONE, ONE, -ONE}, {ONE, ONE, -ONE}, {0, ONE, ONE}};
static const int32_t kTriangleIndices[3] = {0, 1, 2};
static const int32_t kBadLayers[4] = {-1, 32, INT32_MIN, INT32_MAX};

static mfp_status bad_plane_or_box(mfp_ground *g, pick *p) {
    const mfp_vec3 o = v3r(0, 0, 0), up = v3r(0, ONE, 0), zero = v3r(0, 0, 0), tenth = v3r(0, ONE / 10, 0);
    const mfp_vec3 outside = v3r(MAXC + 1, 0, 0), half = v3r(ONE, ONE / 2, ONE), cube = v3r(ONE, ONE, ONE);
    const mfp_quat zero_q = {0, 0, 0, 0}, long_q = {0, 0, 0, 2 * ONE}, short_q = {0, 0, 0, ONE / 2};
    CASE(MFP_ERR_NULL, "plane: NULL ground", mfp_ground_add_plane(NULL, tenth, up, 4))
    CASE(MFP_ERR_NULL, "plane: NULL ground, layer 0", mfp_ground_add_plane(NULL, o, up, 0))
    for (int l = 0; l < 4; ++l) CASE(MFP_ERR_INVALID_ARG, "plane: bad layer", mfp_ground_add_plane(g, tenth, up, kBadLayers[l]))
    CASE(MFP_ERR_INVALID_ARG, "plane: layer -1 at the origin", mfp_ground_add_plane(g, o, up, -1))
    CASE(MFP_ERR_INVALID_ARG, "plane: layer 32 at the origin", mfp_ground_add_plane(g, o, up, 32))
    CASE(MFP_ERR_INVALID_ARG, "plane: zero normal", mfp_ground_add_plane(g, tenth, zero, 4))
    CASE(MFP_ERR_INVALID_ARG, "plane: zero normal at the origin", mfp_ground_add_plane(g, o, zero, 0))
    CASE(MFP_ERR_RANGE, "plane: point y past +MFP_MAX_COORDINATE", mfp_ground_add_plane(g, v3r(0, MAXC + 1, 0), up, 4))
    CASE(MFP_ERR_RANGE, "plane: point x past +MFP_MAX_COORDINATE", mfp_ground_add_plane(g, outside, up, 0))
    CASE(MFP_ERR_RANGE, "plane: point z past -MFP_MAX_COORDINATE", mfp_ground_add_plane(g, v3r(0, 0, -MAXC - 1), up, 0))

    CASE(MFP_ERR_NULL, "box: NULL ground", mfp_ground_add_box(NULL, o, half, kIdentity, 4))
    CASE(MFP_ERR_NULL, "box: NULL ground, a cube", mfp_ground_add_box(NULL, o, cube, kIdentity, 0))
    for (int l = 0; l < 4; ++l) CASE(MFP_ERR_INVALID_ARG, "box: bad layer", mfp_ground_add_box(g, o, half, kIdentity, kBadLayers[l]))
    CASE(MFP_ERR_INVALID_ARG, "box: layer 32, a cube", mfp_ground_add_box(g, o, cube, kIdentity, 32))
    CASE(MFP_ERR_RANGE, "box: half_extents.x 0", mfp_ground_add_box(g, o, v3r(0, ONE, ONE), kIdentity, 4))
    CASE(MFP_ERR_RANGE, "box: half_extents.x 0, layer 0", mfp_ground_add_box(g, o, v3r(0, ONE, ONE), kIdentity, 0))
    CASE(MFP_ERR_RANGE, "box: half_extents.y -1 raw", mfp_ground_add_box(g, o, v3r(ONE, -1, ONE), kIdentity, 4))
    CASE(MFP_ERR_RANGE, "box: half_extents.y -1 raw, layer 0", mfp_ground_add_box(g, o, v3r(ONE, -1, ONE), kIdentity, 0))
    CASE(MFP_ERR_RANGE, "box: half_extents.z -1 m", mfp_ground_add_box(g, o, v3r(ONE, ONE, -ONE), kIdentity, 4))
    CASE(MFP_ERR_RANGE, "box: half_extents all 0", mfp_ground_add_box(g, o, zero, kIdentity, 4))
    CASE(MFP_ERR_RANGE, "box: half_extents.z past MFP_MAX_COORDINATE", mfp_ground_add_box(g, o, v3r(ONE, ONE, MAXC + 1), kIdentity, 0))
    CASE(MFP_ERR_INVALID_ARG, "box: zero rotation", mfp_ground_add_box(g, o, half, zero_q, 4))
    CASE(MFP_ERR_INVALID_ARG, "box: zero rotation, a cube", mfp_ground_add_box(g, o, cube, zero_q, 0))
    CASE(MFP_ERR_INVALID_ARG, "box: rotation of length 2", mfp_ground_add_box(g, o, half, long_q, 4))
    CASE(MFP_ERR_INVALID_ARG, "box: rotation of length 2, a cube", mfp_ground_add_box(g, o, cube, long_q, 0))
    CASE(MFP_ERR_INVALID_ARG, "box: rotation of length 0.5", mfp_ground_add_box(g, o, cube, short_q, 0))
    CASE(MFP_ERR_RANGE, "box: centre x past -MFP_MAX_COORDINATE", mfp_ground_add_box(g, v3r(-MAXC - 1, 0, 0), half, kIdentity, 4))
    CASE(MFP_ERR_RANGE, "box: centre x past +MFP_MAX_COORDINATE", mfp_ground_add_box(g, outside, cube, kIdentity, 0))
    return NO_CASE;
}

static mfp_status bad_heightfield(mfp_ground *g, pick *p) {
    const mfp_vec3 corner = v3r(-ONE, ONE / 5, -ONE), o = v3r(0, 0, 0), outside = v3r(MAXC + 1, 0, 0);
    const mfp_fixed half = ONE / 2;
    CASE(MFP_ERR_NULL, "heightfield: NULL ground", mfp_ground_add_heightfield(NULL, corner, half, 4, 4, kFlat, 4))
    CASE(MFP_ERR_NULL, "heightfield: NULL ground, 2 x 2", mfp_ground_add_heightfield(NULL, o, ONE, 2, 2, kFlat, 0))
    for (int l = 0; l < 4; ++l)
        CASE(MFP_ERR_INVALID_ARG, "heightfield: bad layer", mfp_ground_add_heightfield(g, corner, half, 4, 4, kFlat, kBadLayers[l]))
    CASE(MFP_ERR_INVALID_ARG, "heightfield: layer -1, 2 x 2", mfp_ground_add_heightfield(g, o, ONE, 2, 2, kFlat, -1))
    CASE(MFP_ERR_INVALID_ARG, "heightfield: columns 1", mfp_ground_add_heightfield(g, corner, half, 1, 4, kFlat, 4))
    CASE(MFP_ERR_INVALID_ARG, "heightfield: columns 1, rows 2", mfp_ground_add_heightfield(g, o, ONE, 1, 2, kFlat, 0))
    CASE(MFP_ERR_INVALID_ARG, "heightfield: rows 1", mfp_ground_add_heightfield(g, corner, half, 4, 1, kFlat, 4))
    CASE(MFP_ERR_INVALID_ARG, "heightfield: columns 0", mfp_ground_add_heightfield(g, corner, half, 0, 4, kFlat, 4))
    CASE(MFP_ERR_INVALID_ARG, "heightfield: rows 0", mfp_ground_add_heightfield(g, o, ONE, 2, 0, kFlat, 0))
    CASE(MFP_ERR_INVALID_ARG, "heightfield: rows -1", mfp_ground_add_heightfield(g, corner, half, 4, -1, kFlat, 4))
    CASE(MFP_ERR_INVALID_ARG, "heightfield: columns INT32_MIN", mfp_ground_add_heightfield(g, corner, half, INT32_MIN, 4, kFlat, 4))
    CASE(MFP_ERR_INVALID_ARG, "heightfield: columns INT32_MIN, rows 2", mfp_ground_add_heightfield(g, o, ONE, INT32_MIN, 2, kFlat, 0))
    CASE(MFP_ERR_NULL, "heightfield: NULL heights", mfp_ground_add_heightfield(g, corner, half, 4, 4, NULL, 4))
    CASE(MFP_ERR_NULL, "heightfield: NULL heights, 2 x 2", mfp_ground_add_heightfield(g, o, ONE, 2, 2, NULL, 0))
    CASE(MFP_ERR_RANGE, "heightfield: cell_size 0", mfp_ground_add_heightfield(g, corner, 0, 4, 4, kFlat, 4))
    CASE(MFP_ERR_RANGE, "heightfield: cell_size 0, 2 x 2", mfp_ground_add_heightfield(g, o, 0, 2, 2, kFlat, 0))
    CASE(MFP_ERR_RANGE, "heightfield: cell_size -1 raw", mfp_ground_add_heightfield(g, corner, -1, 4, 4, kFlat, 4))
    CASE(MFP_ERR_RANGE, "heightfield: cell_size -0.5 m", mfp_ground_add_heightfield(g, corner, -ONE / 2, 4, 4, kFlat, 4))
    CASE(MFP_ERR_RANGE, "heightfield: cell_size -1 m", mfp_ground_add_heightfield(g, o, -ONE, 2, 2, kFlat, 0))
    CASE(MFP_ERR_RANGE, "heightfield: origin x past +MFP_MAX_COORDINATE", mfp_ground_add_heightfield(g, outside, half, 4, 4, kFlat, 4))
    CASE(MFP_ERR_RANGE, "heightfield: origin x past +MFP_MAX_COORDINATE, 2 x 2", mfp_ground_add_heightfield(g, outside, ONE, 2, 2, kFlat, 0))
    /* The far edge past the world: one 1.5 m cell from 16383 m; a height of 400 m on 16000 m. */
    CASE(MFP_ERR_RANGE, "heightfield: far edge x past the world", mfp_ground_add_heightfield(g, v3(16383, 0, 0), 3 * ONE / 2, 2, 2, kFlat, 0))
    CASE(MFP_ERR_RANGE, "heightfield: far edge z past the world", mfp_ground_add_heightfield(g, v3(0, 0, 16383), 3 * ONE / 2, 2, 2, kFlat, 0))
    static const mfp_fixed tall[4] = {0, 0, 400 * ONE, 0};
    CASE(MFP_ERR_RANGE, "heightfield: a height past the world", mfp_ground_add_heightfield(g, v3(0, 16000, 0), ONE, 2, 2, tall, 0))
    return NO_CASE;
}

/* The quad with index 4 replaced by `bad`. */
static mfp_status quad_with_index(mfp_ground *g, int32_t bad) {
    int32_t idx[6];
    memcpy(idx, kQuadIndices, sizeof idx);
    idx[4] = bad;
    return mfp_ground_add_triangles(g, kQuad, 4, idx, 6, 4);
}
static mfp_status quad_with_vertex(mfp_ground *g, mfp_vec3 v) {
    mfp_vec3 verts[4];
    memcpy(verts, kQuad, sizeof verts);
    verts[1] = v;
    return mfp_ground_add_triangles(g, verts, 4, kQuadIndices, 6, 4);
}
static mfp_status bad_triangles(mfp_ground *g, pick *p) {
    const mfp_vec3 *tv = kTriangle;
    const int32_t *ti = kTriangleIndices;
    static const int32_t bad_hi[3] = {0, 1, 3}, bad_lo[3] = {0, -1, 2};
    static const mfp_vec3 tv_far[3] = {{0, 0, 0}, {ONE, 0, 0}, {0, MAXC + 1, 0}};
    CASE(MFP_ERR_NULL, "triangles: NULL ground", mfp_ground_add_triangles(NULL, kQuad, 4, kQuadIndices, 6, 4))
    CASE(MFP_ERR_NULL, "triangles: NULL ground, one triangle", mfp_ground_add_triangles(NULL, tv, 3, ti, 3, 0))
    for (int l = 0; l < 4; ++l)
        CASE(MFP_ERR_INVALID_ARG, "triangles: bad layer", mfp_ground_add_triangles(g, kQuad, 4, kQuadIndices, 6, kBadLayers[l]))
    CASE(MFP_ERR_INVALID_ARG, "triangles: layer 33", mfp_ground_add_triangles(g, tv, 3, ti, 3, 33))
    CASE(MFP_ERR_INVALID_ARG, "triangles: index = vertex_count", quad_with_index(g, 4))
    CASE(MFP_ERR_INVALID_ARG, "triangles: index -1", quad_with_index(g, -1))
    CASE(MFP_ERR_INVALID_ARG, "triangles: index INT32_MIN", quad_with_index(g, INT32_MIN))
    CASE(MFP_ERR_INVALID_ARG, "triangles: indices {0, 1, 3} of 3", mfp_ground_add_triangles(g, tv, 3, bad_hi, 3, 0))
    CASE(MFP_ERR_INVALID_ARG, "triangles: indices {0, -1, 2}", mfp_ground_add_triangles(g, tv, 3, bad_lo, 3, 0))
    CASE(MFP_ERR_INVALID_ARG, "triangles: index_count 7", mfp_ground_add_triangles(g, kQuad, 4, kQuadIndices, 7, 4))
    CASE(MFP_ERR_INVALID_ARG, "triangles: index_count 5", mfp_ground_add_triangles(g, kQuad, 4, kQuadIndices, 5, 4))
    CASE(MFP_ERR_INVALID_ARG, "triangles: index_count -3", mfp_ground_add_triangles(g, kQuad, 4, kQuadIndices, -3, 4))
    CASE(MFP_ERR_INVALID_ARG, "triangles: index_count -3, one triangle", mfp_ground_add_triangles(g, tv, 3, ti, -3, 0))
    CASE(MFP_ERR_INVALID_ARG, "triangles: index_count 0", mfp_ground_add_triangles(g, tv, 3, ti, 0, 0))
    CASE(MFP_ERR_INVALID_ARG, "triangles: index_count 2", mfp_ground_add_triangles(g, tv, 3, ti, 2, 0))
    CASE(MFP_ERR_INVALID_ARG, "triangles: vertex_count -1", mfp_ground_add_triangles(g, kQuad, -1, kQuadIndices, 6, 4))
    CASE(MFP_ERR_INVALID_ARG, "triangles: vertex_count -1, one triangle", mfp_ground_add_triangles(g, tv, -1, ti, 3, 0))
    CASE(MFP_ERR_INVALID_ARG, "triangles: vertex_count 0", mfp_ground_add_triangles(g, tv, 0, ti, 3, 0))
    CASE(MFP_ERR_INVALID_ARG, "triangles: vertex_count 3 under index 3", mfp_ground_add_triangles(g, kQuad, 3, kQuadIndices, 6, 4))
    CASE(MFP_ERR_NULL, "triangles: NULL vertices", mfp_ground_add_triangles(g, NULL, 4, kQuadIndices, 6, 4))
    CASE(MFP_ERR_NULL, "triangles: NULL vertices, one triangle", mfp_ground_add_triangles(g, NULL, 3, ti, 3, 0))
    CASE(MFP_ERR_NULL, "triangles: NULL indices", mfp_ground_add_triangles(g, kQuad, 4, NULL, 6, 4))
    CASE(MFP_ERR_NULL, "triangles: NULL indices, one triangle", mfp_ground_add_triangles(g, tv, 3, NULL, 3, 0))
    CASE(MFP_ERR_RANGE, "triangles: a vertex z past +MFP_MAX_COORDINATE", quad_with_vertex(g, v3r(0, 0, MAXC + 1)))
    CASE(MFP_ERR_RANGE, "triangles: a vertex y past +MFP_MAX_COORDINATE", mfp_ground_add_triangles(g, tv_far, 3, ti, 3, 0))
    return NO_CASE;
}

typedef mfp_status (*case_list)(mfp_ground *g, pick *p);
/* Velocities and moves: both scenes have shape 0 (a plane), neither a shape 4. */
static mfp_status bad_motion(mfp_ground *g, pick *p) {
    const mfp_vec3 slow = v3r(ONE, 0, 0), fast_x = v3r(MFP_MAX_LENGTH * ONE + 1, 0, 0);
    const mfp_vec3 fast_z = v3r(0, 0, -MFP_MAX_LENGTH * ONE - 1), out_x = v3r(MAXC + 1, 0, 0), out_y = v3r(0, -MAXC - 1, 0);
    static const int32_t bad_shapes[4] = {-1, 4, INT32_MIN, INT32_MAX};
    CASE(MFP_ERR_NULL, "set_velocity: NULL ground", mfp_ground_set_velocity(NULL, 0, slow))
    for (int s = 0; s < 4; ++s)
        CASE(MFP_ERR_INVALID_ARG, "set_velocity: no such shape", mfp_ground_set_velocity(g, bad_shapes[s], slow))
    CASE(MFP_ERR_RANGE, "set_velocity: x past +MFP_MAX_LENGTH", mfp_ground_set_velocity(g, 0, fast_x))
    CASE(MFP_ERR_RANGE, "set_velocity: z past -MFP_MAX_LENGTH", mfp_ground_set_velocity(g, 0, fast_z))
    CASE(MFP_ERR_INVALID_ARG, "set_velocity: no such shape, and too fast", mfp_ground_set_velocity(g, 4, fast_x))
    CASE(MFP_ERR_NULL, "move_shape: NULL ground", mfp_ground_move_shape(NULL, 0, slow))
    for (int s = 0; s < 4; ++s) CASE(MFP_ERR_INVALID_ARG, "move_shape: no such shape", mfp_ground_move_shape(g, bad_shapes[s], slow))
    CASE(MFP_ERR_RANGE, "move_shape: the plane's point past +MFP_MAX_COORDINATE in x", mfp_ground_move_shape(g, 0, out_x))
    CASE(MFP_ERR_RANGE, "move_shape: the plane's point past -MFP_MAX_COORDINATE in y", mfp_ground_move_shape(g, 0, out_y))
    return NO_CASE;
}

static const case_list kLists[4] = {bad_plane_or_box, bad_heightfield, bad_triangles, bad_motion};

/* Sound arguments of each shape, which must be accepted after all that. */
static void sound_calls_succeed(mfp_ground *g) {
    assert_int_equal(mfp_ground_add_plane(g, v3r(0, ONE / 10, 0), v3r(0, ONE, 0), 4), MFP_OK);
    assert_int_equal(mfp_ground_add_box(g, v3r(0, 0, 0), v3r(ONE, ONE / 2, ONE), kIdentity, 4), MFP_OK);
    assert_int_equal(mfp_ground_add_box(g, v3r(0, 0, 0), v3r(ONE, ONE, ONE), kIdentity, 0), MFP_OK);
    assert_int_equal(mfp_ground_add_heightfield(g, v3r(-ONE, ONE / 5, -ONE), ONE / 2, 4, 4, kFlat, 4), MFP_OK);
    assert_int_equal(mfp_ground_add_heightfield(g, v3r(0, 0, 0), ONE, 2, 2, kFlat, 0), MFP_OK);
    assert_int_equal(mfp_ground_add_triangles(g, kQuad, 4, kQuadIndices, 6, 4), MFP_OK);
    assert_int_equal(mfp_ground_add_triangles(g, kTriangle, 3, kTriangleIndices, 3, 0), MFP_OK);
}

static void every_bad_shape_fails_and_changes_nothing(void **state) {
    (void)state;
    for (int scene = 0; scene < 2; ++scene) {
        counting_allocator counts;
        const mfp_allocator a = counting_allocator_make(&counts);
        mfp_ground *g = make_scene(&a, scene);
        mfp_hit before[PROBES], after[PROBES];
        probe(g, before);
        int seen = 0;
        for (int i = 0; i < PROBES; ++i) seen += before[i].hit;
        assert_true(seen > 0); /* the probe sees the ground, so a change would show */
        int cases = 0;
        for (int list = 0; list < COUNT(kLists); ++list)
            for (int k = 0;; ++k, ++cases) {
                pick p = {k, 0, MFP_OK, NULL};
                const long live = counts.live_bytes, allocs = counts.allocs, frees = counts.frees;
                const mfp_status got = kLists[list](g, &p);
                if (p.what == NULL) break;
                if (got != p.want)
                    fail_msg("scene %d, %s: %s, want %s", scene, p.what, mfp_status_name(got), mfp_status_name(p.want));
                if (counts.live_bytes != live || counts.allocs != allocs || counts.frees != frees)
                    fail_msg("scene %d, %s: touched the memory", scene, p.what);
                probe(g, after);
                if (memcmp(before, after, sizeof before)) fail_msg("scene %d, %s: the ground changed", scene, p.what);
            }
        assert_int_equal(cases, 104); /* every case ran */
        sound_calls_succeed(g);
        mfp_ground_destroy(g);
        assert_allocator_clean(&counts);
    }
}

/* mfp_ground_raycast answers non-zero for NULL arguments or a negative count, and then writes no
   hit: with the probe's many rays, and with one. */
static void the_caster_refuses_null_and_negative_counts(void **state) {
    (void)state;
    mfp_ground *g = make_scene(NULL, 0);
    mfp_ray rays[PROBES];
    probe_rays(rays);
    for (int n = 1; n <= PROBES; n += PROBES - 1) {
        mfp_hit hits[PROBES], untouched[PROBES];
        memset(hits, 0xA5, sizeof hits);
        memcpy(untouched, hits, sizeof hits);
        assert_true(mfp_ground_raycast(NULL, hits, n, g) != 0);
        assert_true(mfp_ground_raycast(rays, NULL, n, g) != 0);
        assert_true(mfp_ground_raycast(rays, hits, n, NULL) != 0);
        assert_true(mfp_ground_raycast(rays, hits, -1, g) != 0);
        assert_true(mfp_ground_raycast(rays, hits, INT32_MIN, g) != 0);
        assert_memory_equal(hits, untouched, sizeof hits);
        assert_int_equal(mfp_ground_raycast(rays, hits, n, g), 0);
    }
    mfp_ground_destroy(g);
    mfp_ground_destroy(NULL);
}

/* mfp_ground_create: NULL out, or an allocator missing a function, is MFP_ERR_NULL, with *out
   untouched and nothing allocated. */
static void create_refuses_null_and_incomplete_allocators(void **state) {
    (void)state;
    counting_allocator counts;
    const mfp_allocator a = counting_allocator_make(&counts);
    mfp_allocator no_alloc = a, no_free = a, neither = {NULL, NULL, NULL};
    no_alloc.alloc = NULL, no_free.free = NULL;
    const mfp_allocator *incomplete[3] = {&no_alloc, &no_free, &neither};
    mfp_ground *const untouched = (mfp_ground *)&counts;
    assert_int_equal(mfp_ground_create(NULL, NULL), MFP_ERR_NULL);
    assert_int_equal(mfp_ground_create(&a, NULL), MFP_ERR_NULL);
    for (int i = 0; i < 3; ++i) {
        mfp_ground *out = untouched;
        assert_int_equal(mfp_ground_create(incomplete[i], &out), MFP_ERR_NULL);
        assert_ptr_equal(out, untouched);
    }
    assert_int_equal(counts.allocs, 0);
    assert_allocator_clean(&counts);
}

/* The allocator refusing after k grants, for k = 0, 1, ... until the ground is created: each
   refusal is MFP_ERR_NO_MEMORY, with *out untouched and nothing left allocated. */
static mfp_status create_ground(const mfp_allocator *a, void *user, void **out) {
    (void)user;
    mfp_ground *g = (mfp_ground *)*out;
    const mfp_status s = mfp_ground_create(a, &g);
    *out = g;
    return s;
}
static void destroy_ground(void *g) { mfp_ground_destroy((mfp_ground *)g); }
static void create_fails_cleanly_when_memory_runs_out(void **state) {
    (void)state;
    assert_created_despite_refusals(create_ground, destroy_ground, NULL);
}

/* Adds a shape of one kind at height y (under every probe ray), or (kinds 4 to 7) the sound
   arguments of sound_calls_succeed. */
static mfp_status add_shape(mfp_ground *g, int kind, double y) {
    static const mfp_fixed hf[6] = {0, ONE / 4, 0, ONE / 4, 0, ONE / 4};
    const mfp_vec3 at = v3(0, y, 0), tv[3] = {{-3 * ONE, fx(y), -3 * ONE}, {3 * ONE, fx(y), -3 * ONE}, {0, fx(y), 3 * ONE}};
    switch (kind) {
        case 0: return mfp_ground_add_plane(g, at, v3(0, 1, 0), 0);
        case 1: return mfp_ground_add_box(g, at, v3(1.5, 0.5, 1.5), kIdentity, 0);
        case 2: return mfp_ground_add_heightfield(g, v3(-1.5, y, -1.5), 3 * ONE / 2, 3, 2, hf, 0);
        case 3: return mfp_ground_add_triangles(g, tv, 3, kTriangleIndices, 3, 0);
        case 4: return mfp_ground_add_plane(g, v3r(0, ONE / 10, 0), v3r(0, ONE, 0), 4);
        case 5: return mfp_ground_add_box(g, v3r(0, 0, 0), v3r(ONE, ONE / 2, ONE), kIdentity, 4);
        case 6: return mfp_ground_add_heightfield(g, v3r(-ONE, ONE / 5, -ONE), ONE / 2, 4, 4, kFlat, 4);
        default: return mfp_ground_add_triangles(g, kQuad, 4, kQuadIndices, 6, 4);
    }
}

/* On each scene, and on one grown by 40 shapes of every kind: adding each kind with the
   allocator refusing after k more grants, for k = 0, 1, ..., fails with MFP_ERR_NO_MEMORY, keeps
   nothing and leaves the ground as it was (and usable: the next k tries the same ground), until
   it succeeds. A shape that fits in spare room succeeds at once. */
static void adding_fails_cleanly_when_memory_runs_out(void **state) {
    (void)state;
    for (int scene = 0; scene < 3; ++scene)
        for (int kind = 0; kind < 8; ++kind) {
            counting_allocator counts;
            const mfp_allocator a = counting_allocator_make(&counts);
            mfp_ground *g = make_scene(&a, scene % 2);
            for (int i = 0; scene == 2 && i < 40; ++i) assert_int_equal(add_shape(g, i % 4, -1 - i % 8), MFP_OK);
            int added = 0;
            for (long k = 0; k < 16 && !added; ++k) {
                mfp_hit before[PROBES], after[PROBES];
                probe(g, before);
                const long live = counts.live_bytes;
                const int blocks = counts.live_blocks;
                counts.fail_after = k;
                const mfp_status s = add_shape(g, kind, 2 - 0.25 * kind); /* above the rest: the probe sees it */
                counts.fail_after = -1;
                if (s == MFP_OK) {
                    added = 1;
                } else {
                    assert_int_equal(s, MFP_ERR_NO_MEMORY);
                    assert_int_equal(counts.live_bytes, live);
                    assert_int_equal(counts.live_blocks, blocks);
                    probe(g, after);
                    assert_memory_equal(before, after, sizeof before);
                }
            }
            assert_true(added);
            mfp_ground_destroy(g);
            assert_allocator_clean(&counts);
        }
}

/* Planes and boxes fit in spare room at first: with the allocator refusing everything, keep
   adding (each a little higher, so the newest is what the probe sees) until the ground must
   grow. That call fails with MFP_ERR_NO_MEMORY, keeping nothing, and the ground is its twin's,
   which got the same successful calls. */
static void growing_fails_cleanly_when_memory_runs_out(void **state) {
    (void)state;
    for (int kind = 0; kind < 2; ++kind) {
        counting_allocator counts, twin_counts;
        const mfp_allocator a = counting_allocator_make(&counts), twin_a = counting_allocator_make(&twin_counts);
        mfp_ground *g = make_scene(&a, 0), *twin = make_scene(&twin_a, 0);
        const long live = counts.live_bytes;
        const int blocks = counts.live_blocks;
        counts.refuse = 1;
        mfp_status s = MFP_OK;
        for (int i = 0; i < 1024 && s == MFP_OK; ++i) {
            const mfp_vec3 at = v3r(0, ONE / 2 + i * (ONE / 1024), 0), thin = v3r(2 * ONE, ONE / 4096, 2 * ONE);
            const int32_t layer = i % 32;
            s = kind == 0 ? mfp_ground_add_plane(g, at, v3r(0, ONE, 0), layer)
                          : mfp_ground_add_box(g, at, thin, kIdentity, layer);
            if (s == MFP_OK)
                assert_int_equal(kind == 0 ? mfp_ground_add_plane(twin, at, v3r(0, ONE, 0), layer)
                                           : mfp_ground_add_box(twin, at, thin, kIdentity, layer),
                                 MFP_OK);
        }
        counts.refuse = 0;
        assert_int_equal(s, MFP_ERR_NO_MEMORY);
        assert_int_equal(counts.live_bytes, live);
        assert_int_equal(counts.live_blocks, blocks);
        mfp_hit mine[PROBES], theirs[PROBES];
        probe(g, mine), probe(twin, theirs);
        assert_memory_equal(mine, theirs, sizeof mine);
        mfp_ground_destroy(g), mfp_ground_destroy(twin);
        assert_allocator_clean(&counts);
        assert_allocator_clean(&twin_counts);
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_bad_shape_fails_and_changes_nothing),
        cmocka_unit_test(the_caster_refuses_null_and_negative_counts),
        cmocka_unit_test(create_refuses_null_and_incomplete_allocators),
        cmocka_unit_test(create_fails_cleanly_when_memory_runs_out),
        cmocka_unit_test(adding_fails_cleanly_when_memory_runs_out),
        cmocka_unit_test(growing_fails_cleanly_when_memory_runs_out),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
