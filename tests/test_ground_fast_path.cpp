// The reference ground's fast path (core/ground/plane_ground.h: a ray on a ground of planes only)
// gives, bit for bit, what the general query gives (ground_raycast_general, kept callable for
// this), on random planes and rays: ties between planes, layers, velocities, moved planes, far
// planes, grazing rays, rays from on a plane, level floors of one plane. So do its two
// shortcuts, each against the general form or an exact identity: a ray set-up without scaling
// (prepare_unit_ray against prepare_any_ray), and a division by a power of two done by a shift
// (div_q16).
//
// Seeded, so every run casts the same rays. Each test counts its failures, prints the first few,
// then asserts; and asserts that the cases it meant to reach (hits, ties, misses past the limit)
// came up.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
// This cmocka.h (1.1.x) has no extern "C" guard of its own.
extern "C" {
#include <cmocka.h>
}

#include <stdio.h>
#include <string.h>

#include "ground/ground_raycast.h"
#include "ground/plane.h"
#include "ground/ray_query.h"
#include "ground/wide_math.h"
#include "mfp.h"

namespace {

using mfp::core::fx;
using mfp::core::Hit;
using mfp::core::Ray;
using mfp::core::RayQuery;
using mfp::core::vec3;

constexpr fx kOne = 65536;
constexpr fx kWorld = 16384 * kOne;  // MFP_MAX_COORDINATE, raw

// A linear congruential generator: the same numbers on every platform.
struct Random {
  uint64_t state;
  uint64_t bits() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return (state >> 11) ^ (state << 53);
  }
  int64_t in(int64_t lo, int64_t hi) { return lo + (int64_t)(bits() % (uint64_t)(hi - lo + 1)); }
  bool percent(int p) { return (int)(bits() % 100) < p; }
  int32_t any32() { return (int32_t)(uint32_t)bits(); }
};

long g_failures;
void failf(const char *fmt, ...) {
  if (g_failures++ >= 8) return;
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "FAIL ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n");
  va_end(ap);
}

// --------------------------------------------------------------- random inputs

// A position: near the origin, across the world, or at its edge.
fx coordinate(Random *r) {
  switch (r->bits() % 4) {
    case 0: return (fx)r->in(-5 * kOne, 5 * kOne);
    case 1: return (fx)r->in(-300 * kOne, 300 * kOne);
    case 2: return (fx)r->in(-kWorld, kWorld);
    default: return r->percent(50) ? kWorld - (fx)r->in(0, 999) : -kWorld + (fx)r->in(0, 999);
  }
}
vec3 position(Random *r) { return {coordinate(r), coordinate(r), coordinate(r)}; }

// Along a random axis, either way, `length` long.
vec3 along_axis(Random *r, fx length) {
  const fx v = r->percent(50) ? length : -length;
  switch (r->bits() % 3) {
    case 0: return {v, 0, 0};
    case 1: return {0, v, 0};
    default: return {0, 0, v};
  }
}

// About unit (each component within 2^16, at least one near it).
vec3 about_unit(Random *r) {
  vec3 v = {(fx)r->in(-kOne, kOne), (fx)r->in(-kOne, kOne), (fx)r->in(-kOne, kOne)};
  (r->bits() % 3 == 0 ? v.x : r->bits() % 2 ? v.y : v.z) = r->percent(50) ? kOne : -kOne;
  return v;
}

// A plane's normal as a caller may give it: unit, axis-aligned (power-of-two lengths among
// them), tiny, huge (reduced to 28 bits), anything.
vec3 normal(Random *r) {
  switch (r->bits() % 6) {
    case 0: return along_axis(r, kOne);
    case 1: return along_axis(r, (fx)1 << r->in(0, 30));
    case 2: return along_axis(r, (fx)r->in(1, 1000));
    case 3: return about_unit(r);
    case 4: return {(fx)r->in(-3, 3), (fx)r->in(-3, 3), (fx)r->in(-3, 3)};
    default: return {r->any32(), r->any32(), r->any32()};
  }
}

// A direction the fast path takes: every component below 2^17 in magnitude.
vec3 unscaled_direction(Random *r) {
  const int64_t edge = ((int64_t)1 << 17) - 1;
  switch (r->bits() % 5) {
    case 0: return {0, -kOne, 0};  // straight down, as mfp casts on level ground
    case 1: return along_axis(r, kOne);
    case 2: return about_unit(r);
    case 3: return {(fx)r->in(-edge, edge), (fx)r->in(-edge, edge), (fx)r->in(-edge, edge)};
    default: return {(fx)r->in(-2, 2), (fx)r->in(-2, 2), (fx)r->in(-2, 2)};  // tiny, or zero
  }
}

// A random ray toward (or near, or away from) one of the planes, or anywhere.
Ray random_ray(Random *r, const vec3 *points, const vec3 *normals, int planes) {
  Ray ray;
  memset(&ray, 0, sizeof ray);
  ray.origin = position(r);
  ray.direction = unscaled_direction(r);
  if (planes > 0 && r->percent(70)) {
    const int k = (int)r->in(0, planes - 1);
    const vec3 p = points[k], n = normals[k];
    ray.origin = {(fx)(p.x + r->in(-3 * kOne, 3 * kOne)), (fx)(p.y + r->in(-3 * kOne, 3 * kOne)),
                  (fx)(p.z + r->in(-3 * kOne, 3 * kOne))};
    if (r->percent(10)) ray.origin = p;  // on the plane
    // Along the plane's normal (either way) or across it: the normal's largest component
    // scaled to 2^16, the others in proportion, a few raw units off (grazing when across).
    if (r->percent(50)) {
      const int64_t c[3] = {n.x, n.y, n.z};
      int64_t top = 1;
      for (int64_t v : c) top = v < 0 && -v > top ? -v : (v > top ? v : top);
      const int64_t s = r->percent(50) ? kOne : -kOne;
      fx d[3];
      for (int i = 0; i < 3; ++i) d[i] = (fx)(c[i] * s / top + r->in(-2, 2));
      ray.direction = r->percent(80) ? vec3{d[0], d[1], d[2]} : vec3{d[1], (fx)-d[0], d[2]};
    }
  }
  switch (r->bits() % 5) {
    case 0: ray.max_distance = (fx)r->in(-kOne, kOne); break;
    case 1: ray.max_distance = INT32_MAX; break;
    case 2: ray.max_distance = (fx)r->in(0, (int64_t)1 << 30); break;
    default: ray.max_distance = (fx)r->in(0, 8 * kOne);
  }
  ray.layer_mask = r->percent(70) ? 0xFFFFFFFFu : (uint32_t)r->bits();
  return ray;
}

// ----------------------------------------------------------------- comparisons

bool same(const Hit &a, const Hit &b) {
  return a.hit == b.hit && a.distance == b.distance && a.point == b.point && a.normal == b.normal &&
         a.surface_velocity == b.surface_velocity;
}
bool same(const mfp_hit &a, const Hit &b) {
  return a.hit == b.hit && a.distance == b.distance && a.point.x == b.point.x && a.point.y == b.point.y &&
         a.point.z == b.point.z && a.normal.x == b.normal.x && a.normal.y == b.normal.y &&
         a.normal.z == b.normal.z && a.surface_velocity.x == b.surface_velocity.x &&
         a.surface_velocity.y == b.surface_velocity.y && a.surface_velocity.z == b.surface_velocity.z;
}
void print_hit(const char *what, int32_t hit, fx distance, fx px, fx py, fx pz, fx nx, fx ny, fx nz) {
  fprintf(stderr, "  %s: hit %d t %d point (%d %d %d) normal (%d %d %d)\n", what, hit, distance, px, py, pz, nx, ny,
          nz);
}

mfp_vec3 to_c(vec3 v) { return {v.x, v.y, v.z}; }

// ------------------------------------------------------------------------ tests

// The ray set-up without scaling is the general one for every direction it takes.
void test_unit_ray_setup_is_the_general_one(void **) {
  Random r = {1};
  g_failures = 0;
  long n = 0, refused = 0;
  for (int i = 0; i < 200000; ++i) {
    Ray ray;
    memset(&ray, 0, sizeof ray);
    ray.origin = {r.any32(), r.any32(), r.any32()};
    ray.direction = unscaled_direction(&r);
    ray.max_distance = r.percent(10) ? -(fx)r.in(1, kOne) : r.any32() & INT32_MAX;
    ray.layer_mask = (uint32_t)r.bits();
    if (!mfp::core::is_unscaled(ray.direction)) {
      failf("direction (%d %d %d) counted as scaled", ray.direction.x, ray.direction.y, ray.direction.z);
      continue;
    }
    RayQuery a, b;
    memset(&a, 0x5A, sizeof a);
    memset(&b, 0x5A, sizeof b);
    const bool ok_a = mfp::core::prepare_unit_ray(ray, &a), ok_b = mfp::core::prepare_any_ray(ray, &b);
    ++n;
    refused += !ok_b;
    if (ok_a != ok_b || (ok_b && memcmp(&a, &b, sizeof a) != 0))
      failf("ray set-up differs for direction (%d %d %d), max_distance %d", ray.direction.x, ray.direction.y,
            ray.direction.z, ray.max_distance);
  }
  // Just past the shortcut's edge, the direction is scaled.
  const vec3 past[] = {{1 << 17, 0, 0}, {0, -(1 << 17), 0}, {0, 0, INT32_MIN}};
  for (const vec3 &d : past)
    if (mfp::core::is_unscaled(d)) failf("direction (%d %d %d) counted as unscaled", d.x, d.y, d.z);
  printf("  %ld ray set-ups (%ld refused) the same as the general one\n", n, refused);
  assert_true(refused > 1000 && refused < n / 2);
  assert_int_equal(g_failures, 0);
}

// A division by a power of two, t = div_q16(num, 2^k), is rounded half up: by the exact identity
// -2^k < 2 (t 2^k - num 2^16) <= 2^k, in unsigned 64-bit arithmetic (num < 2^47, where div_q16
// takes the shortcut), and the same as the division itself, div_round.
void test_power_of_two_division(void **) {
  Random r = {2};
  g_failures = 0;
  long n = 0;
  for (int k = 0; k <= 46; ++k) {
    const int64_t den = (int64_t)1 << k;
    for (int i = 0; i < 20000; ++i) {
      int64_t num = (int64_t)(r.bits() >> (17 + r.in(0, 46)));  // below 2^47
      // Within a few units of a half, where rounding decides.
      if (i % 2 && k >= 17) num = ((num >> (k - 16)) << (k - 16)) + ((int64_t)1 << (k - 17)) + r.in(-2, 2);
      if (num < 0) num = 0;
      if (num >= (int64_t)1 << 47) num = ((int64_t)1 << 47) - 1;
      if (k < 18) num &= ((int64_t)1 << (29 + k)) - 1;  // quotients below 2^45, inside the limit
      int64_t t = -1;
      if (!mfp::core::div_q16(num, den, ((int64_t)1 << 46) - 1, &t)) {
        failf("div_q16(%lld, 2^%d) refused", (long long)num, k);
        continue;
      }
      ++n;
      const int64_t twice_off = 2 * (int64_t)(((uint64_t)t << k) - ((uint64_t)num << 16));
      if (twice_off <= -den || twice_off > den || t != mfp::core::div_round(num * 65536, den))
        failf("div_q16(%lld, 2^%d) = %lld", (long long)num, k, (long long)t);
    }
  }
  printf("  %ld quotients by powers of two, rounded half up\n", n);
  assert_int_equal(g_failures, 0);
}

// A random ground of 1..6 planes, built both in the core and through the C API, the same way.
struct PlaneGround {
  mfp::core::Ground core;
  mfp_ground *c;
  vec3 points[6], normals[6];
  int planes;
};

void build(Random *r, PlaneGround *pg) {
  mfp::core::ground_init(&pg->core, mfp::core::default_allocator());
  assert_int_equal(mfp_ground_create(NULL, &pg->c), MFP_OK);
  // One plane half the time: a level floor takes its own branch.
  const int want = r->percent(50) ? 1 : (int)r->in(2, 6);
  pg->planes = 0;
  while (pg->planes < want) {
    vec3 p = r->percent(50) ? vec3{coordinate(r), (fx)r->in(-2 * kOne, 2 * kOne), coordinate(r)} : position(r);
    vec3 n = normal(r);
    if (pg->planes > 0 && r->percent(40)) {
      // A tie: an earlier plane again, or through its point with its normal doubled or reversed.
      const int k = (int)r->in(0, pg->planes - 1);
      p = pg->points[k];
      n = pg->normals[k];
      const int32_t m = r->percent(33) ? 1 : r->percent(50) ? 2 : -1;
      const int32_t bound = 1 << 29;  // so that the product fits
      if (n.x > -bound && n.x < bound && n.y > -bound && n.y < bound && n.z > -bound && n.z < bound)
        n = {n.x * m, n.y * m, n.z * m};
    }
    mfp::core::Plane plane;
    const int32_t layer = r->percent(60) ? 0 : (int32_t)r->in(0, 31);
    const bool made = mfp::core::make_plane(p, n, &plane);
    if (made != (mfp_ground_add_plane(pg->c, to_c(p), to_c(n), layer) == MFP_OK))
      failf("the C API and the core disagree on the plane (%d %d %d)", n.x, n.y, n.z);
    if (!made) continue;
    assert_true(mfp::core::ground_add(&pg->core, plane, layer));
    const int shape = pg->planes;
    if (r->percent(50)) {
      const vec3 v = {(fx)r->in(-kOne, kOne), (fx)r->in(-kOne, kOne), (fx)r->in(-kOne, kOne)};
      mfp::core::ground_set_velocity(&pg->core, shape, v);
      assert_int_equal(mfp_ground_set_velocity(pg->c, shape, to_c(v)), MFP_OK);
    }
    if (r->percent(20)) {
      const vec3 d = {(fx)r->in(-kOne, kOne), (fx)r->in(-kOne, kOne), (fx)r->in(-kOne, kOne)};
      const bool moved = mfp::core::ground_move_shape(&pg->core, shape, d);
      assert_int_equal(moved, mfp_ground_move_shape(pg->c, shape, to_c(d)) == MFP_OK);
      if (moved) p = {p.x + d.x, p.y + d.y, p.z + d.z};
    }
    pg->points[shape] = p;
    pg->normals[shape] = n;
    ++pg->planes;
  }
}

void release(PlaneGround *pg) {
  mfp::core::ground_release(&pg->core);
  mfp_ground_destroy(pg->c);
}

// On random plane grounds, the fast path (through the core, and as mfp_ground_raycast runs it on
// the C types) gives the general query's hit, every field.
void test_planes_fast_path_is_the_general_query(void **) {
  Random r = {3};
  g_failures = 0;
  long rays = 0, hits = 0, one_plane_hits = 0, ties = 0, past_limit = 0, level_floor_hits = 0;
  for (int scene = 0; scene < 20000; ++scene) {
    PlaneGround pg;
    build(&r, &pg);
    const int count = (int)r.in(1, 48);
    Ray batch[48];
    mfp_hit c_hits[48];
    for (int i = 0; i < count; ++i) {
      batch[i] = random_ray(&r, pg.points, pg.normals, pg.planes);
      if (r.percent(70)) continue;
      // max_distance at the nearest hit's distance, or a unit either side: the limit's edge.
      Ray unlimited = batch[i];
      unlimited.max_distance = INT32_MAX;
      const Hit h = mfp::core::ground_raycast_general(pg.core, unlimited);
      if (h.hit) batch[i].max_distance = h.distance + (fx)r.in(-1, 1);
    }
    mfp_ray c_rays[48];
    for (int i = 0; i < count; ++i) {
      const Ray &ray = batch[i];
      memset(&c_rays[i], 0, sizeof c_rays[i]);
      c_rays[i].origin = to_c(ray.origin);
      c_rays[i].direction = to_c(ray.direction);
      c_rays[i].max_distance = ray.max_distance;
      c_rays[i].layer_mask = ray.layer_mask;
    }
    memset(c_hits, 0xA5, sizeof c_hits);
    assert_int_equal(mfp_ground_raycast(c_rays, c_hits, count, pg.c), 0);
    for (int i = 0; i < count; ++i) {
      const Ray &ray = batch[i];
      if (!mfp::core::casts_at_planes(pg.core, ray)) {
        failf("a ray on a ground of planes did not take the fast path");
        continue;
      }
      Hit fast;
      memset(&fast, 0xA5, sizeof fast);
      mfp::core::ground_raycast(pg.core, ray, &fast);
      const Hit general = mfp::core::ground_raycast_general(pg.core, ray);
      ++rays;
      hits += general.hit;
      if (pg.planes == 1) one_plane_hits += general.hit;
      // mfp_ground_raycast's level-floor shortcut (cast_at_level_floor) took this one.
      if (mfp::core::is_level_floor(pg.core) && mfp::core::is_vertical_unit(ray))
        level_floor_hits += general.hit;
      if (!same(fast, general) || !same(c_hits[i], general)) {
        failf("scene %d ray %d: origin (%d %d %d) direction (%d %d %d) max %d mask %x", scene, i, ray.origin.x,
              ray.origin.y, ray.origin.z, ray.direction.x, ray.direction.y, ray.direction.z, ray.max_distance,
              ray.layer_mask);
        print_hit("fast", fast.hit, fast.distance, fast.point.x, fast.point.y, fast.point.z, fast.normal.x,
                  fast.normal.y, fast.normal.z);
        print_hit("general", general.hit, general.distance, general.point.x, general.point.y, general.point.z,
                  general.normal.x, general.normal.y, general.normal.z);
      }
      // Reached: two planes hit at the nearest distance (the first must win), or a hit beyond
      // max_distance (the ray refused only by its length).
      int at_nearest = 0;
      bool beyond = false;
      for (int k = 0; k < pg.planes; ++k) {
        Ray alone = ray;
        alone.max_distance = INT32_MAX;
        alone.layer_mask = 1u << pg.core.shapes.data[k].layer;
        mfp::core::ShapeRef shape = pg.core.shapes.data[k];
        shape.index = 0;
        const mfp::core::Ground one = {pg.core.allocator, {&shape, 1, 1}, {&pg.core.planes.data[k], 1, 1}, {}, {}, {}};
        const Hit h = mfp::core::ground_raycast_general(one, alone);
        if (!h.hit || !((ray.layer_mask >> pg.core.shapes.data[k].layer) & 1u)) continue;
        at_nearest += general.hit && h.distance == general.distance;
        beyond |= !general.hit && h.distance > ray.max_distance && ray.max_distance >= 0;
      }
      ties += at_nearest > 1;
      past_limit += beyond;
    }
    release(&pg);
  }
  printf("  %ld rays on plane grounds, %ld hits (%ld on one plane, %ld of them straight down or up onto a level "
         "one), %ld ties, %ld misses past max_distance: fast path = general query\n",
         rays, hits, one_plane_hits, level_floor_hits, ties, past_limit);
  assert_true(hits > rays / 5 && one_plane_hits > 1000 && level_floor_hits > 1000 && ties > 1000 &&
              past_limit > 1000);
  assert_int_equal(g_failures, 0);
}

// A ground of one level plane and rays straight up or down (cast_at_level_floor's shortcut):
// the general query's hit, every field, through the core and the C API. Floors and ceilings,
// normals up or down of any length, rays from above, below and on the plane, max_distance at the
// hit's distance, a unit short, negative; layers and velocities.
void test_level_floor_shortcut_is_the_general_query(void **) {
  Random r = {4};
  g_failures = 0;
  long rays = 0, hits = 0, upward_hits = 0, on_plane_hits = 0, short_misses = 0, away_misses = 0;
  for (int scene = 0; scene < 4000; ++scene) {
    mfp::core::Ground g;
    mfp::core::ground_init(&g, mfp::core::default_allocator());
    mfp_ground *c = nullptr;
    assert_int_equal(mfp_ground_create(NULL, &c), MFP_OK);
    const vec3 point = {coordinate(&r), coordinate(&r), coordinate(&r)};
    const fx length = r.percent(50) ? kOne : r.percent(50) ? (fx)1 << r.in(0, 30) : (fx)r.in(1, 1000);
    const vec3 up = {0, r.percent(50) ? length : -length, 0};
    const int32_t layer = r.percent(70) ? 0 : (int32_t)r.in(0, 31);
    mfp::core::Plane plane;
    assert_true(mfp::core::make_plane(point, up, &plane) && mfp::core::is_level(plane));
    assert_true(mfp::core::ground_add(&g, plane, layer));
    assert_int_equal(mfp_ground_add_plane(c, to_c(point), to_c(up), layer), MFP_OK);
    if (r.percent(50)) {
      const vec3 v = {(fx)r.in(-kOne, kOne), (fx)r.in(-kOne, kOne), (fx)r.in(-kOne, kOne)};
      mfp::core::ground_set_velocity(&g, 0, v);
      assert_int_equal(mfp_ground_set_velocity(c, 0, to_c(v)), MFP_OK);
    }
    for (int i = 0; i < 64; ++i) {
      Ray ray;
      memset(&ray, 0, sizeof ray);
      const int64_t offset = r.percent(10) ? 0 : r.percent(50) ? r.in(-3 * kOne, 3 * kOne) : r.in(-kWorld, kWorld);
      const int64_t y = point.y + offset;
      ray.origin = {coordinate(&r), (fx)(y < INT32_MIN ? INT32_MIN : y > INT32_MAX ? INT32_MAX : y), coordinate(&r)};
      ray.direction = {0, r.percent(50) ? -kOne : kOne, 0};
      const int64_t height = (int64_t)ray.origin.y - point.y;
      const int64_t reach = ray.direction.y < 0 ? height : -height;  // t, if the ray faces the plane
      switch (r.bits() % 4) {
        case 0: ray.max_distance = reach >= 0 && reach <= INT32_MAX ? (fx)reach : 2 * kOne; break;
        case 1: ray.max_distance = reach > 0 && reach <= INT32_MAX ? (fx)(reach - 1) : kOne; break;
        case 2: ray.max_distance = -(fx)r.in(1, kOne); break;
        default: ray.max_distance = r.percent(50) ? INT32_MAX : (fx)r.in(0, 8 * kOne);
      }
      ray.layer_mask = r.percent(80) ? 0xFFFFFFFFu : (uint32_t)r.bits();
      if (!mfp::core::is_level_floor(g) || !mfp::core::is_vertical_unit(ray)) {
        failf("a vertical unit ray did not take the level-floor shortcut");
        continue;
      }
      // The shortcut through the core's batch on core types, and through the C API on its own.
      Hit fast;
      memset(&fast, 0xA5, sizeof fast);
      mfp::core::ground_raycast_all(g, &ray, &fast, 1);
      mfp_ray c_ray;
      memset(&c_ray, 0, sizeof c_ray);
      c_ray.origin = to_c(ray.origin);
      c_ray.direction = to_c(ray.direction);
      c_ray.max_distance = ray.max_distance;
      c_ray.layer_mask = ray.layer_mask;
      mfp_hit c_hit;
      memset(&c_hit, 0xA5, sizeof c_hit);
      assert_int_equal(mfp_ground_raycast(&c_ray, &c_hit, 1, c), 0);
      const Hit general = mfp::core::ground_raycast_general(g, ray);
      ++rays;
      if (!same(fast, general) || !same(c_hit, general)) {
        failf("level plane y %d normal y %d: origin (%d %d %d) direction y %d max %d mask %x", point.y, up.y,
              ray.origin.x, ray.origin.y, ray.origin.z, ray.direction.y, ray.max_distance, ray.layer_mask);
        print_hit("fast", fast.hit, fast.distance, fast.point.x, fast.point.y, fast.point.z, fast.normal.x,
                  fast.normal.y, fast.normal.z);
        print_hit("general", general.hit, general.distance, general.point.x, general.point.y, general.point.z,
                  general.normal.x, general.normal.y, general.normal.z);
      }
      const bool seen = (ray.layer_mask >> layer) & 1u;
      hits += general.hit;
      upward_hits += general.hit && ray.direction.y > 0;
      on_plane_hits += general.hit && height == 0;
      short_misses += seen && !general.hit && reach > ray.max_distance && ray.max_distance >= 0;
      away_misses += seen && !general.hit && reach < 0;
    }
    mfp::core::ground_release(&g);
    mfp_ground_destroy(c);
  }
  printf("  %ld vertical rays on a level plane, %ld hits (%ld upward, %ld from on the plane), %ld misses a unit "
         "short or more, %ld facing away: the general query's\n",
         rays, hits, upward_hits, on_plane_hits, short_misses, away_misses);
  assert_true(hits > rays / 5 && upward_hits > 1000 && on_plane_hits > 1000 && short_misses > 1000 &&
              away_misses > 1000);
  assert_int_equal(g_failures, 0);
}

// The fast path is taken only where it applies: not for a sphere, a direction that is scaled, or
// a ground with any other shape.
void test_fast_path_only_where_it_applies(void **) {
  mfp::core::Ground g;
  mfp::core::ground_init(&g, mfp::core::default_allocator());
  mfp::core::Plane floor;
  assert_true(mfp::core::make_plane({0, 0, 0}, {0, kOne, 0}, &floor));
  assert_true(mfp::core::ground_add(&g, floor, 0));
  Ray ray;
  memset(&ray, 0, sizeof ray);
  ray.origin = {0, kOne, 0};
  ray.direction = {0, -kOne, 0};
  ray.max_distance = 2 * kOne;
  ray.layer_mask = 1;
  assert_true(mfp::core::casts_at_planes(g, ray));
  Ray sphere = ray;
  sphere.radius = kOne / 16;
  assert_false(mfp::core::casts_at_planes(g, sphere));
  Ray scaled = ray;
  scaled.direction = {0, -2 * kOne, 0};
  assert_false(mfp::core::casts_at_planes(g, scaled));
  mfp::core::Box box;
  assert_true(mfp::core::make_box({0, -kOne, 0}, {kOne, kOne / 2, kOne}, {0, 0, 0, kOne}, &box));
  assert_true(mfp::core::ground_add(&g, box, 0));
  assert_false(mfp::core::casts_at_planes(g, ray));
  // Then the general query answers: the floor, 1 m down, facing up.
  Hit h;
  mfp::core::ground_raycast(g, ray, &h);
  assert_int_equal(h.hit, 1);
  assert_int_equal(h.distance, kOne);
  assert_true(h.point == (vec3{0, 0, 0}) && h.normal == (vec3{0, kOne, 0}));
  mfp::core::ground_release(&g);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_unit_ray_setup_is_the_general_one),
      cmocka_unit_test(test_power_of_two_division),
      cmocka_unit_test(test_planes_fast_path_is_the_general_query),
      cmocka_unit_test(test_level_floor_shortcut_is_the_general_query),
      cmocka_unit_test(test_fast_path_only_where_it_applies),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
