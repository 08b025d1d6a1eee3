// Choosing a character's projection (view.h).
#include "view.h"

#include "plot.h"
#include "style.h"

namespace sim {
namespace svg_detail {
namespace {

// The walking direction: where the root went, or else the gait's heading.
void set_walking_direction(const Track &t, View *view) {
  const double dx = d(t.at(t.frames - 1).root.x) - view->origin.x, dz = d(t.at(t.frames - 1).root.z) - view->origin.z;
  const double len = sqrt(dx * dx + dz * dz);
  if (len >= 0.5) {
    view->hx = dx / len;
    view->hz = dz / len;
  } else {
    const double a = d(t.spec.gait.heading) * kRadiansPerDegree;
    view->hx = sin(a);
    view->hz = cos(a);
  }
}

// Time instead of distance when the root goes less than 1 m along its
// heading, or more up than along.
bool side_view_by_time(const Track &t, const View &view) {
  Range root_u, root_y;
  for (int f = 0; f < t.frames; ++f) {
    root_u.add(view.u(t.at(f).root));
    root_y.add(d(t.at(f).root.y));
  }
  return root_u.hi - root_u.lo < 1.0 || root_y.hi - root_y.lo > root_u.hi - root_u.lo;
}

// The footprints' plane: normal to the first limb's up vector. Over time and
// off the horizontal (a climber), forward on it follows the root.
void set_footprint_plane(const Track &t, View *view) {
  view->eu = {view->hx, 0, view->hz};
  view->ev = {view->hz, 0, -view->hx};
  V3 n{0, 1, 0};
  for (const mfp_limb_def &def : t.spec.limbs) {
    const V3 up = dv(def.up);
    if (def.limb >= 0 && def.limb < MFP_LIMB_COUNT && len(up) > 0) {
      n = mul(up, 1 / len(up));
      break;
    }
  }
  view->up_vertical = n.y > 0.999;
  if (view->by_time && !view->up_vertical) {
    // Forward on that plane: where the root went, else the heading, else anything.
    V3 e = flatten(sub(dv(t.at(t.frames - 1).root), view->origin), n);
    if (len(e) < 0.5) e = flatten(view->eu, n);
    if (len(e) < 1e-3) e = flatten(V3{1, 0, 0}, n);
    if (len(e) < 1e-3) e = flatten(V3{0, 0, 1}, n);
    view->eu = mul(e, 1 / len(e));
    view->ev = cross(n, view->eu);
  }
}

}  // namespace

View make_view(const Track &t, double dt) {
  View view;
  view.dt = dt;
  for (const mfp_limb_def &def : t.spec.limbs)
    if (def.limb >= 0 && def.limb < MFP_LIMB_COUNT) view.present[def.limb] = true;
  view.origin = dv(t.at(0).root);
  set_walking_direction(t, &view);
  view.by_time = side_view_by_time(t, view);
  set_footprint_plane(t, &view);
  return view;
}

}  // namespace svg_detail
}  // namespace sim
