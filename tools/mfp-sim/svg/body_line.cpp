// The body layer (body_line.h).
#include "body_line.h"

#include <initializer_list>

#include "../body_tilt.h"
#include "../probe.h"
#include "style.h"
#include "text.h"

namespace sim {
namespace svg_detail {
namespace {

constexpr double kBackSpacingPx = 70;   // one pair of backs at most this often across the page
constexpr double kTimeSpacingPx = 100;  // over time, further apart: each pair has its wall 30 px beside it
constexpr double kBackPx = 48;          // over time: a back this long, to scale in both directions
constexpr double kRockM = 0.15;         // over time: the rock drawn behind the surface under a back, m

double back_length(const Track &t) { return t.spec.rig.body_length > 0 ? d(t.spec.rig.body_length) : t.hip; }

V3 spine_at(const Track &t, int f) { return animated_spine(t.at(f), t.spec); }

// The limbs' mean up, or the world's when they cancel.
V3 mean_up(const Track &t, int f) {
  const V3 up = mean_limb_up(t.at(f), t.spec);
  return len(up) > 0 ? up : V3{0, 1, 0};
}

// The horizontal direction a back is drawn along over time: the spine's, or
// else up's, or else the walk's.
V3 across_page(const View &view, const V3 &spine, const V3 &up) {
  for (const V3 &v : {spine, up}) {
    const V3 flat{v.x, 0, v.z};
    if (len(flat) > 0.1) return unit(flat);
  }
  return {view.hx, 0, view.hz};
}

// p in the side view's pixels at frame f.
void to_pixels(const Track &t, const View &view, const Plot &side, int f, const V3 &across, const V3 &p, double *x,
               double *y) {
  const V3 root = dv(t.at(f).root);
  if (!view.by_time) {
    *x = side.x.at(view.u(t.at(f).root) + dot(sub(p, root), V3{view.hx, 0, view.hz}));
    *y = side.y.at(p.y);
    return;
  }
  const double k = kBackPx / back_length(t);
  *x = side.x.at(f * view.dt) + dot(sub(p, root), across) * k;
  *y = side.y.at(root.y) - (p.y - root.y) * k;
}

// Over time, where the vertical rays of the terrain layer do not show a
// climber's wall: the surface under frame f's animated back, probed along
// -up from its hips and from its shoulders, as its face and a strip of the
// rock behind it (kRockM along -up), so that it reads as its own back's wall.
void add_surface_under(const Track &t, const View &view, const Plot &side, int f, const V3 &across,
                       mfp_ground *ground, std::string *rock, std::string *face) {
  const Back b = back_at(t, f, false);
  const V3 up = mean_up(t, f);
  mfp_hit hips, shoulders;
  if (!ground || !probe_down(ground, b.hips, up, &hips) || !probe_down(ground, b.shoulders, up, &shoulders)) return;
  const V3 behind = mul(up, -kRockM);
  const V3 corners[4] = {dv(hips.point), dv(shoulders.point), add(dv(shoulders.point), behind),
                         add(dv(hips.point), behind)};
  double x[4], y[4];
  for (int i = 0; i < 4; ++i) to_pixels(t, view, side, f, across, corners[i], &x[i], &y[i]);
  appendf(rock, "<polygon points=\"%.1f,%.1f %.1f,%.1f %.1f,%.1f %.1f,%.1f\"/>\n", x[0], y[0], x[1], y[1], x[2], y[2],
          x[3], y[3]);
  appendf(face, "<path d=\"M%.1f %.1fL%.1f %.1f\"/>\n", x[0], y[0], x[1], y[1]);
}

}  // namespace

bool draws_body(const Track &t) { return t.spec.pelvis.align_body && !t.spec.limbs.empty(); }

Back back_at(const Track &t, int f, bool turned) {
  const CharacterFrame &cf = t.at(f);
  const V3 root = dv(cf.root), up = mean_up(t, f);
  Back b{add(root, mul(up, t.hip)), V3{}};
  b.shoulders = add(b.hips, mul(spine_at(t, f), back_length(t)));
  if (turned) {
    const Quat q = dq(cf.body_rotation);
    b.hips = add(root, rotate(q, sub(b.hips, root)));
    b.shoulders = add(root, rotate(q, sub(b.shoulders, root)));
  }
  const V3 offset = dv(cf.pelvis_offset);
  b.hips = add(b.hips, offset);
  b.shoulders = add(b.shoulders, offset);
  return b;
}

void draw_body_lines(const Track &t, const View &view, const Plot &side, mfp_ground *ground, Panel *panel) {
  if (!draws_body(t)) return;
  std::string animated, turned, rock, face;
  double last_x = -1e9;
  for (int f = 0; f < t.frames; ++f) {
    const double x0 = side.x.at(view.side_x(f, t.at(f).root));
    if (fabs(x0 - last_x) < (view.by_time ? kTimeSpacingPx : kBackSpacingPx)) continue;
    last_x = x0;
    const V3 across = across_page(view, spine_at(t, f), mean_up(t, f));
    for (int k = 0; k < 2; ++k) {
      const Back b = back_at(t, f, k == 1);
      double hx, hy, sx, sy;
      to_pixels(t, view, side, f, across, b.hips, &hx, &hy);
      to_pixels(t, view, side, f, across, b.shoulders, &sx, &sy);
      appendf(k ? &turned : &animated, "<path d=\"M%.1f %.1fL%.1f %.1f\"/>\n", hx, hy, sx, sy);
      if (k) appendf(&turned, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2.2\"/>\n", hx, hy);
    }
    if (view.by_time) add_surface_under(t, view, side, f, across, ground, &rock, &face);
  }
  if (!face.empty()) {
    appendf(&panel->side[kBody], "<g fill=\"%s\" stroke=\"none\" data-surface=\"under the back\">\n%s</g>\n",
            kTerrainFill, rock.c_str());
    appendf(&panel->side[kBody], "<g stroke=\"%s\" stroke-width=\"1.5\">\n%s</g>\n", kTerrainLine, face.c_str());
  }
  appendf(&panel->side[kBody], "<g stroke=\"%s\" stroke-width=\"1.4\" stroke-dasharray=\"3,2\">\n%s</g>\n",
          kFkColour, animated.c_str());
  appendf(&panel->side[kBody], "<g stroke=\"%s\" fill=\"%s\" stroke-width=\"2.4\">\n%s</g>\n", kBodyColour,
          kBodyColour, turned.c_str());
}

}  // namespace svg_detail
}  // namespace sim
