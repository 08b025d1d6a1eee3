// mfp-sim: walks a biped over the built-in course (flat, ramp, step, gap)
// on the reference ground and prints what mfp did with its feet.
//
//   mfp-sim [--every N]   print every Nth frame (default 4; 0: summary only)
//
// The step path is fixed point throughout; floating point here only formats
// numbers for people to read.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <vector>

// Header-only: no per-architecture library to install for cross builds.
#define XXH_INLINE_ALL
#include <xxhash.h>

#include "course.h"
#include "gait.h"
#include "mfp.h"

namespace {

constexpr int kFeet = 2;
constexpr mfp_fixed kDt = 1092;        // 1/60 s
constexpr mfp_fixed kStartZ = -32768;  // -0.5 m
constexpr mfp_fixed kEndZ = 884736;    // 13.5 m

double d(mfp_fixed v) { return mfp_fixed_to_double(v); }

// Pitch of a foot rotation in degrees: its forward's elevation out of the
// horizontal plane.
double pitch_deg(mfp_quat q) {
  double x = d(q.x), y = d(q.y), z = d(q.z), w = d(q.w);
  double fy = 2 * (y * z - w * x);  // y of q * (0, 0, 1)
  return asin(fy > 1 ? 1 : (fy < -1 ? -1 : fy)) * 180.0 / M_PI;
}

struct SegmentStats {
  int frames = 0;
  int grounded[kFeet] = {0, 0};
  double max_height_error = 0;  // |placed ankle - (ground + foot height)|, fully placed feet
  double max_pitch = 0;
  double max_planted_slide = 0;  // a fully placed, planted foot's motion between frames
};

// Little-endian bytes of every output value, for a platform-independent hash.
void append_le(std::vector<unsigned char> *bytes, int32_t v) {
  uint32_t u = (uint32_t)v;
  for (int i = 0; i < 4; ++i) bytes->push_back((unsigned char)(u >> (8 * i)));
}

void append_output(std::vector<unsigned char> *bytes, const mfp_limb_output &l) {
  const mfp_fixed values[] = {l.ik_position.x, l.ik_position.y, l.ik_position.z, l.ik_rotation.x,
                              l.ik_rotation.y, l.ik_rotation.z, l.ik_rotation.w, l.hint_position.x,
                              l.hint_position.y, l.hint_position.z, l.ik_weight, l.flags};
  for (mfp_fixed v : values) append_le(bytes, v);
}

int fail(const char *what, mfp_status s) {
  fprintf(stderr, "mfp-sim: %s failed: %s\n", what, mfp_status_name(s));
  return 1;
}

}  // namespace

int main(int argc, char **argv) {
  int every = 4;
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--every") == 0 && i + 1 < argc) {
      every = atoi(argv[++i]);
    } else {
      fprintf(stderr, "usage: mfp-sim [--every N]\n");
      return 2;
    }
  }

  mfp_ground *ground = nullptr;
  mfp_status s = mfp_ground_create(nullptr, &ground);
  if (s != MFP_OK) return fail("mfp_ground_create", s);
  if ((s = sim::build_course(ground)) != MFP_OK) return fail("building the course", s);

  mfp_context_def cdef;
  mfp_context_def_default(&cdef);
  cdef.raycast = mfp_ground_raycast;
  cdef.raycast_user = ground;
  mfp_context *ctx = nullptr;
  if ((s = mfp_context_create(&cdef, &ctx)) != MFP_OK) return fail("mfp_context_create", s);

  mfp_limb_def feet[kFeet];
  for (int i = 0; i < kFeet; ++i) {
    mfp_limb_def_default(&feet[i], i == 0 ? MFP_LIMB_LEFT_FOOT : MFP_LIMB_RIGHT_FOOT);
    // Long rays while the foot is down, short while it swings (DESIGN §3.2).
    feet[i].auto_extra_ray_distance = 1;
    feet[i].extra_ray_distance_max = 32768;  // 0.5 m
  }
  mfp_character_def chdef;
  mfp_character_def_default(&chdef);
  chdef.limb_count = kFeet;
  chdef.limbs = feet;
  mfp_character *ch = nullptr;
  if ((s = mfp_character_create(ctx, &chdef, &ch)) != MFP_OK) return fail("mfp_character_create", s);

  const sim::GaitParams gait = sim::default_gait();
  mfp_frame_input in;
  memset(&in, 0, sizeof in);
  in.struct_size = sizeof in;
  in.dt = kDt;
  in.root_rotation.w = MFP_FIXED_ONE;
  mfp_frame_output out;
  memset(&out, 0, sizeof out);
  out.struct_size = sizeof out;

  SegmentStats stats[sim::kSegmentCount];
  mfp_frame_output previous = out;
  std::vector<unsigned char> bytes;
  mfp_vec3 root = {0, 0, kStartZ};
  if (every > 0)
    printf("%5s %6s  %-11s %7s | %-28s | %-28s\n", "frame", "t", "segment", "root z", "left: fk y -> ik y  w  GTSP",
           "right: fk y -> ik y  w  GTSP");
  int frame = 0;
  for (mfp_fixed t = 0; root.z < kEndZ; t += kDt, ++frame) {
    root.z = kStartZ + (mfp_fixed)(((int64_t)gait.speed * t) >> 16);
    mfp_fixed y;
    if (sim::ground_height(ground, root.x, root.z, &y)) root.y = y;  // over the gap: keep level
    in.root_position = root;
    sim::biped_pose(gait, t, root, &in);
    if ((s = mfp_step(ch, &in, &out)) != MFP_OK) return fail("mfp_step", s);

    const int seg = sim::segment_at(root.z);
    if (seg >= 0) {
      SegmentStats &st = stats[seg];
      st.frames++;
      for (int f = 0; f < kFeet; ++f) {
        const mfp_limb_output &l = out.limbs[f];
        if (!(l.flags & MFP_FLAG_GROUNDED)) continue;
        st.grounded[f]++;
        mfp_fixed gy;
        if (l.ik_weight == MFP_FIXED_ONE && sim::ground_height(ground, l.ik_position.x, l.ik_position.z, &gy)) {
          double err = fabs(d(l.ik_position.y) - d(gy) - d(feet[f].foot_height));
          if (err > st.max_height_error) st.max_height_error = err;
        }
        double p = fabs(pitch_deg(l.ik_rotation));
        if (p > st.max_pitch) st.max_pitch = p;
        const mfp_limb_output &before = previous.limbs[f];
        if ((l.flags & MFP_FLAG_PLANTED) && (before.flags & MFP_FLAG_PLANTED) && l.ik_weight == MFP_FIXED_ONE &&
            before.ik_weight == MFP_FIXED_ONE && l.plant_weight == MFP_FIXED_ONE) {
          double dx = d(l.ik_position.x) - d(previous.limbs[f].ik_position.x);
          double dz = d(l.ik_position.z) - d(previous.limbs[f].ik_position.z);
          double slide = sqrt(dx * dx + dz * dz);
          if (slide > st.max_planted_slide) st.max_planted_slide = slide;
        }
      }
    }
    for (int f = 0; f < kFeet; ++f) append_output(&bytes, out.limbs[f]);
    previous = out;

    if (every > 0 && frame % every == 0) {
      printf("%5d %6.3f  %-11s %7.3f", frame, d(t), seg >= 0 ? sim::kSegments[seg].name : "-", d(root.z));
      for (int f = 0; f < kFeet; ++f) {
        const mfp_limb_output &l = out.limbs[f];
        printf(" | %6.3f -> %6.3f %4.2f %c%c%c%c", d(in.limbs[f].foot_position.y), d(l.ik_position.y),
               d(l.ik_weight), l.flags & MFP_FLAG_GROUNDED ? 'G' : '-', l.flags & MFP_FLAG_TOE_HIT ? 'T' : '-',
               l.flags & MFP_FLAG_SIDE_HIT ? 'S' : '-', l.flags & MFP_FLAG_PLANTED ? 'P' : '-');
        printf("%*s", 7, "");
      }
      printf("\n");
    }
  }

  printf("\n%-11s %6s %14s %14s %18s %14s %16s\n", "segment", "frames", "left grounded", "right grounded",
         "max |ankle err| m", "max pitch deg", "planted slide m");
  for (int i = 0; i < sim::kSegmentCount; ++i) {
    const SegmentStats &st = stats[i];
    printf("%-11s %6d %14d %14d %18.6f %14.2f %16.6f\n", sim::kSegments[i].name, st.frames, st.grounded[0],
           st.grounded[1], st.max_height_error, st.max_pitch, st.max_planted_slide);
  }
  printf("\n%d frames, output hash %016llx\n", frame,
         (unsigned long long)XXH64(bytes.data(), bytes.size(), 0));

  mfp_context_destroy(ctx);
  mfp_ground_destroy(ground);
  return 0;
}
