// The terrain layer (terrain.h).
#include "terrain.h"

#include <math.h>

#include <algorithm>
#include <vector>

#include "ground.h"
#include "polyline.h"
#include "style.h"
#include "text.h"

namespace sim {
namespace svg_detail {
namespace {

// Where the profiles are measured: evenly along the plot (distance), or at
// frames spread over the run (time).
struct Samples {
  std::vector<double> x, z;   // the centre line's world x/z
  std::vector<double> plot_x;  // the side view's horizontal coordinate
  std::vector<int> frame;      // over time: the frame sampled
  double ray_top = 0, ray_bottom = 0;
};

// A profile's heights, and where a ray hit.
struct Profile {
  std::vector<double> y;
  std::vector<bool> hit;
};

Samples centre_samples(const Track &t, const View &view, const Extents &e) {
  Samples s;
  s.ray_top = e.side_y.hi + 1.0;
  s.ray_bottom = e.side_y.lo - 50.0;
  const int n = view.by_time ? std::max(2, std::min(t.frames, kTerrainSamples)) : kTerrainSamples + 1;
  s.frame.resize((size_t)n);
  for (int k = 0; k < n; ++k) {
    if (view.by_time) {
      const int f = t.frames <= 1 ? 0 : (int)lround((double)k * (t.frames - 1) / (n - 1));
      s.frame[(size_t)k] = f;
      s.x.push_back(d(t.at(f).root.x));
      s.z.push_back(d(t.at(f).root.z));
      s.plot_x.push_back(f * view.dt);
    } else {
      const double u = e.side_x.lo + (e.side_x.hi - e.side_x.lo) * k / (n - 1);
      double wx;
      const double wz = view.along(u, 0, &wx);
      s.x.push_back(wx);
      s.z.push_back(wz);
      s.plot_x.push_back(u);
    }
  }
  return s;
}

// The centre profile: the ground filled below its edge, per run of hits.
void draw_centre_profile(const Samples &s, const Profile &pr, const Plot &side, std::string *layer) {
  const double floor_y = side.top + side.h + 2;  // just below the plot
  std::string fill, line;
  Polyline edge;
  size_t k = 0;
  while (k < pr.y.size()) {
    if (!pr.hit[k]) {
      ++k;
      continue;
    }
    const size_t start = k;
    while (k < pr.y.size() && pr.hit[k]) ++k;
    std::string pts;
    appendf(&pts, "%.1f,%.1f", side.x.at(s.plot_x[start]), floor_y);
    for (size_t j = start; j < k; ++j) {
      const double px = side.x.at(s.plot_x[j]), py = side.y.at(pr.y[j]);
      appendf(&pts, " %.1f,%.1f", px, std::min(py, floor_y));
      edge.add(px, py);
    }
    appendf(&pts, " %.1f,%.1f", side.x.at(s.plot_x[k - 1]), floor_y);
    appendf(&fill, "<polygon points=\"%s\"/>\n", pts.c_str());
    edge.flush(&line, "");
  }
  if (!fill.empty()) appendf(layer, "<g fill=\"%s\" stroke=\"none\">\n%s</g>\n", kTerrainFill, fill.c_str());
  if (!line.empty())
    appendf(layer, "<g fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n%s</g>\n",
            kTerrainLine, line.c_str());
}

// Limb l's profile: under its FK ankle (time), or along the walk at its
// mean distance `lane` from the root's line (distance).
Profile limb_profile(const Track &t, const View &view, const Samples &s, int l, double lane, mfp_ground *ground) {
  std::vector<double> lx, lz;
  for (size_t k = 0; k < s.plot_x.size(); ++k) {
    if (view.by_time) {
      const LimbFrame &lf = t.at(s.frame[k]).limbs[l];
      lx.push_back(d(lf.fk.x));
      lz.push_back(d(lf.fk.z));
    } else {
      double wx;
      const double wz = view.along(s.plot_x[k], lane, &wx);
      lx.push_back(wx);
      lz.push_back(wz);
    }
  }
  Profile pr;
  ground_heights(ground, t.spec.layer_mask, lx, lz, s.ray_top, s.ray_bottom, &pr.y, &pr.hit);
  return pr;
}

// A dotted line in the limb's colour for each foot whose profile differs
// from the centre one (and from another foot's in the same lane).
void draw_limb_profiles(const Track &t, const View &view, const Samples &s, const Profile &centre,
                        const Plot &side, mfp_ground *ground, std::string *layer) {
  std::vector<double> lanes_drawn;
  for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
    if (!view.present[l]) continue;
    const mfp_limb_def *def = t.limb_def(l);
    const double ux = d(def->up.x), uy = d(def->up.y), uz = d(def->up.z);
    if (!(uy > 0.9 * sqrt(ux * ux + uy * uy + uz * uz))) continue;  // rays not downward: no profile
    double lane = 0;
    for (int f = 0; f < t.frames; ++f) lane += view.v(t.at(f).limbs[l].fk);
    lane /= t.frames;
    bool duplicate = false;
    for (double other : lanes_drawn) duplicate |= fabs(other - lane) < 0.03;
    if (duplicate || (!view.by_time && fabs(lane) < 0.02)) continue;
    const Profile pr = limb_profile(t, view, s, l, lane, ground);
    bool differs = false;
    for (size_t j = 0; j < pr.y.size() && !differs; ++j)
      differs = pr.hit[j] != centre.hit[j] || (pr.hit[j] && fabs(pr.y[j] - centre.y[j]) > 0.01);
    if (!differs) continue;
    lanes_drawn.push_back(lane);
    Polyline p;
    std::string lines;
    for (size_t j = 0; j < pr.y.size(); ++j) {
      if (!pr.hit[j]) {
        p.flush(&lines, "");
        continue;
      }
      p.add(side.x.at(s.plot_x[j]), side.y.at(pr.y[j]));
    }
    p.flush(&lines, "");
    appendf(layer, "<g fill=\"none\" stroke=\"%s\" stroke-width=\"1\" stroke-dasharray=\"1.5,2.5\" stroke-opacity=\"0.8\" data-under=\"%s\">\n%s</g>\n",
            kLimbColour[l], kLimbName[l], lines.c_str());
  }
}

}  // namespace

void draw_terrain(const Track &t, const View &view, const Extents &e, const Plot &side, mfp_ground *ground,
                  std::string *layer) {
  // Vertical rays show the ground under a walker, not a climber's wall (the
  // body layer draws that beside the back).
  if (!view.up_vertical) return;
  const Samples s = centre_samples(t, view, e);
  Profile centre;
  ground_heights(ground, t.spec.layer_mask, s.x, s.z, s.ray_top, s.ray_bottom, &centre.y, &centre.hit);
  draw_centre_profile(s, centre, side, layer);
  draw_limb_profiles(t, view, s, centre, side, ground, layer);
}

}  // namespace svg_detail
}  // namespace sim
