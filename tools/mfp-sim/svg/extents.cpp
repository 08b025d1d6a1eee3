// A character's data ranges and per-limb figures (extents.h).
#include "extents.h"

#include <initializer_list>

#include "body_line.h"

namespace sim {
namespace svg_detail {

Extents measure_extents(const Track &t, const View &view) {
  Extents e;
  for (int f = 0; f < t.frames; ++f) {
    const CharacterFrame &cf = t.at(f);
    e.side_x.add(view.side_x(f, cf.root));
    e.side_y.add(t.pelvis_y(f));
    e.side_y.add(t.unmoved_pelvis_y(f));
    e.across.add(view.fv(cf.root));
    e.along.add(view.fu(cf.root));
    e.pelvis_offset.add(d(cf.pelvis_offset.y));
    if (draws_body(t) && !view.by_time)  // over time the backs are drawn to their own scale
      for (bool turned : {false, true}) e.side_y.add(back_at(t, f, turned).shoulders.y);
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
      if (!view.present[l]) continue;
      const LimbFrame &lf = cf.limbs[l];
      e.side_x.add(view.side_x(f, lf.fk));
      e.side_x.add(view.side_x(f, lf.ik));
      e.side_y.add(d(lf.fk.y));
      e.side_y.add(d(lf.ik.y));
      if (grounded(lf)) {
        e.side_y.add(d(lf.contact.y));
        e.across.add(view.fv(lf.ik));
        e.along.add(view.fu(lf.ik));
        e.stats[l].grounded++;
        if (lf.sole_measured)
          e.stats[l].worst_sole = std::max(e.stats[l].worst_sole, std::max(lf.sole_sink, lf.sole_gap));
      }
      e.stats[l].worst_pop = std::max(e.stats[l].worst_pop, lf.pop);
      if (t.plant_starts(f, l)) e.stats[l].plants++;
    }
  }
  if (view.by_time) {
    e.side_x.lo = 0;
    e.side_x.hi = std::max(1, t.frames - 1) * view.dt;
  } else {
    e.side_x.pad(std::max(0.2, 0.02 * (e.side_x.hi - e.side_x.lo)), 1.0);
  }
  e.side_y.pad(0.06 * (e.side_y.hi - e.side_y.lo) + 0.05, 0.5);
  return e;
}

}  // namespace svg_detail
}  // namespace sim
