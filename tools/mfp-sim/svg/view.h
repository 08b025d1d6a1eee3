// One character's run as the picture sees it: its frames (Track) and how
// they are projected onto the side view and the footprints (View).
#pragma once

#include "../run.h"
#include "../scenario.h"
#include "geometry.h"

namespace sim {
namespace svg_detail {

inline bool planted(const LimbFrame &l) { return (l.flags & MFP_FLAG_PLANTED) != 0; }
inline bool grounded(const LimbFrame &l) { return (l.flags & MFP_FLAG_GROUNDED) != 0; }

// Character c's frames of a run record, and what its definition says.
struct Track {
  Track(const Scenario &s, const RunRecord &r, int c)
      : spec(s.characters[(size_t)c]), record(r), character(c), frames((int)r.frames.size()),
        hip(d(spec.rig.hip_height)) {}
  const CharacterSpec &spec;
  const RunRecord &record;
  const int character;
  const int frames;
  const double hip;  // the rig's hip height over the root

  const CharacterFrame &at(int f) const { return record.frames[(size_t)f][(size_t)character]; }
  // True on the first frame of each of limb l's plants.
  bool plant_starts(int f, int l) const { return planted(at(f).limbs[l]) && (f == 0 || !planted(at(f - 1).limbs[l])); }
  // The pelvis: root + hip height + the pelvis offset; and without the offset.
  double pelvis_y(int f) const { return d(at(f).root.y) + hip + d(at(f).pelvis_offset.y); }
  double unmoved_pelvis_y(int f) const { return d(at(f).root.y) + hip; }
  // Limb l's definition (the last one naming it), or nullptr.
  const mfp_limb_def *limb_def(int l) const {
    const mfp_limb_def *def = nullptr;
    for (const mfp_limb_def &ld : spec.limbs)
      if (ld.limb == l) def = &ld;
    return def;
  }
};

// How a character's run is projected.
// - The side view: u along the walk (horizontal), from the root's first
//   position; or time, when the root hardly moves along its heading.
// - The footprints: on the plane the feet stand on (normal to the first
//   limb's up vector: a top view for walkers, a face-on view of a wall for a
//   climber), fu forward and fv to the right (mfp's side axis, up x forward).
//   In distance mode that is exactly (u, v), so the two views line up.
struct View {
  bool present[MFP_LIMB_COUNT] = {false, false, false, false};
  double hx = 0, hz = 1;  // walking direction, unit, in x/z
  V3 origin;
  double dt = 0;
  bool by_time = false;   // the side view's horizontal axis is time
  bool up_vertical = true;
  V3 eu{0, 0, 1}, ev{1, 0, 0};  // footprint plane
  double u(const mfp_vec3 &p) const { return (d(p.x) - origin.x) * hx + (d(p.z) - origin.z) * hz; }
  double v(const mfp_vec3 &p) const { return (d(p.x) - origin.x) * hz - (d(p.z) - origin.z) * hx; }
  double fu(const mfp_vec3 &p) const { return dot(sub(dv(p), origin), eu); }
  double fv(const mfp_vec3 &p) const { return dot(sub(dv(p), origin), ev); }
  double along(double u_, double v_, double *x) const {  // world x/z of (u, v); returns z
    *x = origin.x + u_ * hx + v_ * hz;
    return origin.z + u_ * hz - v_ * hx;
  }
  // The side view's horizontal coordinate of p at frame f: time or u.
  double side_x(int f, const mfp_vec3 &p) const { return by_time ? f * dt : u(p); }
};

// The projection for t's run, whose step is dt seconds.
View make_view(const Track &t, double dt);

}  // namespace svg_detail
}  // namespace sim
