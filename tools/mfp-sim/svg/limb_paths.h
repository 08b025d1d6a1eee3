// The side view's limb and pelvis layers: each limb's FK and placed ankle
// paths, its contacts and plant starts, and the pelvis height.
#pragma once

#include "extents.h"
#include "panel.h"
#include "plot.h"
#include "view.h"

namespace sim {
namespace svg_detail {

// Into the fk-paths, ik-paths, contacts and plants layers.
void draw_limb_paths(const Track &t, const View &view, const Plot &side, Panel *panel);

// The rig's hip height over the root, moved by the pelvis offset, and the
// unmoved height dotted when there is an offset to see: the pelvis layer,
// and its name in the labels layer.
void draw_pelvis(const Track &t, const View &view, const Extents &e, const Plot &side, Panel *panel);

}  // namespace svg_detail
}  // namespace sim
