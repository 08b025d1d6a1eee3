#include "svg.h"

#include "output_file.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include <algorithm>
#include <string>
#include <vector>

// Floating point is fine here: this only draws what the fixed-point run
// produced, and nothing here feeds back into a step.
namespace sim {
namespace svg_detail {

// ------------------------------------------------------------------ layout

// Not M_PI: that is POSIX, not standard C++ (mingw-w64 hides it under -std=c++17).
constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;
constexpr double kWidth = 1200;
constexpr double kLeft = 78;   // plot area's left edge
constexpr double kRight = 24;  // and the margin after it
constexpr double kPlotW = kWidth - kLeft - kRight;
constexpr int kMaxPanels = 6;          // characters drawn; a crowd shows its first few
constexpr double kMinStepPx = 0.8;     // polyline decimation: drop points closer than this
constexpr double kDotSpacingPx = 3.0;  // contacts and footprint dots: at most one per this
constexpr int kTerrainSamples = 550;   // rays per terrain profile
constexpr double kFontSize = 11;

const char *const kLimbName[MFP_LIMB_COUNT] = {"left foot", "right foot", "left hand", "right hand"};
const char *const kLimbColour[MFP_LIMB_COUNT] = {"#1f6fb4", "#d62728", "#2ca02c", "#e07b00"};
const char *const kPelvisColour = "#7b3fa0";
const char *const kFkColour = "#8a8a8a";
const char *const kTerrainFill = "#e6dcc6";
const char *const kTerrainLine = "#8c7a5b";
const char *const kText = "#222222";

enum Layer { kAxes, kTerrain, kSegments, kFk, kPelvis, kIk, kContacts, kPlants, kFootprints, kLabels, kLayerCount };
const char *const kLayerId[kLayerCount] = {"axes",    "terrain",  "segments", "fk-paths",   "pelvis",
                                           "ik-paths", "contacts", "plants",   "footprints", "labels"};

double d(mfp_fixed v) { return mfp_fixed_to_double(v); }

void appendf(std::string *out, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void appendf(std::string *out, const char *fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  const int n = vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (n < 0) return;
  if ((size_t)n < sizeof buf) {
    out->append(buf, (size_t)n);
    return;
  }
  std::vector<char> big((size_t)n + 1);
  va_start(ap, fmt);
  vsnprintf(big.data(), big.size(), fmt, ap);
  va_end(ap);
  out->append(big.data(), (size_t)n);
}

// Text for XML: markup characters escaped; control characters and bytes that
// are not valid UTF-8 (or not XML characters) become '?', so the file stays
// well-formed whatever a scenario's names hold.
std::string xml(const std::string &s) {
  std::string o;
  o.reserve(s.size());
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = (unsigned char)s[i];
    if (c < 0x80) {
      switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        case '\'': o += "&apos;"; break;
        case '\t': case '\n': case '\r': o += ' '; break;
        default: o += c < 0x20 || c == 0x7F ? '?' : (char)c;
      }
      ++i;
      continue;
    }
    size_t len = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
    bool ok = len > 0 && i + len <= s.size();
    for (size_t k = 1; ok && k < len; ++k) ok = ((unsigned char)s[i + k] & 0xC0) == 0x80;
    if (ok && len >= 3) {
      const unsigned char c1 = (unsigned char)s[i + 1];
      if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 >= 0xA0) ||  // overlong, surrogate
          (c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 >= 0x90) ||  // overlong, past U+10FFFF
          (c == 0xEF && c1 == 0xBF && (unsigned char)s[i + 2] >= 0xBE))  // U+FFFE, U+FFFF
        ok = false;
    }
    if (!ok) {
      o += '?';
      ++i;
      continue;
    }
    o.append(s, i, len);
    i += len;
  }
  return o;
}

// Roughly how wide a text is drawn, for placing labels (no font metrics).
double text_width(const std::string &s, double size) {
  size_t glyphs = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++glyphs;
  return (double)glyphs * size * 0.6;
}

// A number for a label: no "-0".
std::string num(double v, int decimals) {
  char buf[64];
  snprintf(buf, sizeof buf, "%.*f", decimals, v);
  if (strspn(buf, "-0.") == strlen(buf) && buf[0] == '-') return std::string(buf + 1);
  return buf;
}

// 1, 2 or 5 times a power of ten: about `target` intervals over span.
double nice_step(double span, double target) {
  if (!(span > 0)) return 1;
  const double raw = span / target;
  const double p = pow(10.0, floor(log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

int decimals_for(double step) {
  int dec = 0;
  while (dec < 6 && fabs(step * pow(10.0, dec) - round(step * pow(10.0, dec))) > 1e-6) ++dec;
  return dec;
}

// A linear map from data to pixels.
struct Axis {
  double lo = 0, hi = 1;    // data
  double p0 = 0, p1 = 1;    // pixels of lo and hi
  double at(double v) const { return p0 + (v - lo) * (p1 - p0) / (hi - lo); }
  double scale() const { return fabs(p1 - p0) / (hi - lo); }  // pixels per unit
};

struct Plot {
  double left = 0, top = 0, w = 0, h = 0;
  Axis x, y;
  std::string clip;  // clipPath id
};

Plot make_plot(double left, double top, double w, double h, double xlo, double xhi, double ylo, double yhi,
               const std::string &clip) {
  Plot p;
  p.left = left;
  p.top = top;
  p.w = w;
  p.h = h;
  p.x = Axis{xlo, xhi, left, left + w};
  p.y = Axis{ylo, yhi, top + h, top};
  p.clip = clip;
  return p;
}

// Frame, grid, ticks and axis titles.
// underlay: drawn over the background, under the grid (segment bands).
void draw_axes(const Plot &p, const char *xtitle, const char *ytitle, const std::string &underlay, std::string *out) {
  appendf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"#fbfbfb\" stroke=\"none\"/>\n",
          p.left, p.top, p.w, p.h);
  out->append(underlay);
  const double xs = nice_step(p.x.hi - p.x.lo, std::max(2.0, p.w / 95));
  const double ys = nice_step(p.y.hi - p.y.lo, std::max(2.0, p.h / 45));
  const int xd = decimals_for(xs), yd = decimals_for(ys);
  std::string grid, labels;
  for (double v = ceil(p.x.lo / xs - 1e-9) * xs; v <= p.x.hi + 1e-9 * xs; v += xs) {
    const double px = p.x.at(v);
    appendf(&grid, "M%.2f %.2fV%.2f", px, p.top, p.top + p.h);
    appendf(&labels, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">%s</text>\n", px, p.top + p.h + 13,
            num(v, xd).c_str());
  }
  for (double v = ceil(p.y.lo / ys - 1e-9) * ys; v <= p.y.hi + 1e-9 * ys; v += ys) {
    const double py = p.y.at(v);
    appendf(&grid, "M%.2f %.2fH%.2f", p.left, py, p.left + p.w);
    appendf(&labels, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"end\">%s</text>\n", p.left - 5, py + 3.5,
            num(v, yd).c_str());
  }
  if (!grid.empty()) appendf(out, "<path d=\"%s\" stroke=\"#e2e2e2\" stroke-width=\"1\" fill=\"none\"/>\n", grid.c_str());
  appendf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"#666666\"/>\n",
          p.left, p.top, p.w, p.h);
  appendf(out, "<g fill=\"#444444\" font-size=\"10\">\n%s</g>\n", labels.c_str());
  appendf(out, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" fill=\"#444444\">%s</text>\n", p.left + p.w / 2,
          p.top + p.h + 27, xtitle);
  const double yx = p.left - 48, yy = p.top + p.h / 2;
  appendf(out, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" fill=\"#444444\" transform=\"rotate(-90 %.2f %.2f)\">%s</text>\n",
          yx, yy, yx, yy, ytitle);
}

// Points in pixels, decimated: a point closer than kMinStepPx to the last kept
// one is dropped, but the last point of a run is always kept.
class Polyline {
 public:
  void add(double x, double y) {
    if (n_ > 0 && fabs(x - lx_) < kMinStepPx && fabs(y - ly_) < kMinStepPx) {
      pending_ = true;
      px_ = x;
      py_ = y;
      return;
    }
    push(x, y);
  }
  // Writes the run so far (if any) and starts a new one.
  void flush(std::string *out, const char *style) {
    if (pending_) push(px_, py_);
    if (n_ == 1) push(lx_, ly_);  // a single point: a dot with round caps
    if (n_ > 0) {
      appendf(out, "<polyline %s points=\"", style);
      out->append(points_);
      out->append("\"/>\n");
    }
    points_.clear();
    n_ = 0;
    pending_ = false;
  }

 private:
  void push(double x, double y) {
    appendf(&points_, n_ ? " %.1f,%.1f" : "%.1f,%.1f", x, y);
    lx_ = x;
    ly_ = y;
    ++n_;
    pending_ = false;
  }
  std::string points_;
  int n_ = 0;
  double lx_ = 0, ly_ = 0, px_ = 0, py_ = 0;
  bool pending_ = false;
};

// ------------------------------------------------------------------ ground

// The scenario's ground, rebuilt through the C API for vertical rays.
mfp_ground *build_ground(const Scenario &s, std::string *note) {
  mfp_ground *g = nullptr;
  mfp_status st = mfp_ground_create(nullptr, &g);
  if (st != MFP_OK) {
    *note = std::string("terrain not drawn: mfp_ground_create: ") + mfp_status_name(st);
    return nullptr;
  }
  for (size_t i = 0; i < s.ground.size(); ++i) {
    const Shape &sh = s.ground[i];
    switch (sh.kind) {
      case ShapeKind::kPlane: st = mfp_ground_add_plane(g, sh.point, sh.vector, sh.layer); break;
      case ShapeKind::kBox: st = mfp_ground_add_box(g, sh.point, sh.vector, sh.rotation, sh.layer); break;
      case ShapeKind::kHeightfield:
        if (sh.columns < 0 || sh.rows < 0 || (int64_t)sh.columns * sh.rows != (int64_t)sh.heights.size())
          st = MFP_ERR_INVALID_ARG;
        else
          st = mfp_ground_add_heightfield(g, sh.point, sh.cell, sh.columns, sh.rows, sh.heights.data(), sh.layer);
        break;
      case ShapeKind::kMesh:
        if (sh.vertices.size() > 0x7FFFFFFF || sh.indices.size() > 0x7FFFFFFF)
          st = MFP_ERR_INVALID_ARG;
        else
          st = mfp_ground_add_triangles(g, sh.vertices.data(), (int32_t)sh.vertices.size(), sh.indices.data(),
                                        (int32_t)sh.indices.size(), sh.layer);
        break;
    }
    if (st != MFP_OK) {
      char buf[160];
      snprintf(buf, sizeof buf, "terrain not drawn: ground shape %zu: %s", i, mfp_status_name(st));
      *note = buf;
      mfp_ground_destroy(g);
      return nullptr;
    }
  }
  return g;
}

double clamp_coord(double v) { return std::max(-16000.0, std::min(16000.0, v)); }

// Heights under (x, z) points by rays straight down from `top` to `bottom`.
void ground_heights(mfp_ground *g, uint32_t mask, const std::vector<double> &xs, const std::vector<double> &zs,
                    double top, double bottom, std::vector<double> *ys, std::vector<bool> *hit) {
  const size_t n = xs.size();
  ys->assign(n, 0);
  hit->assign(n, false);
  if (!g || n == 0) return;
  top = clamp_coord(top);
  bottom = clamp_coord(bottom);
  std::vector<mfp_ray> rays(n);
  std::vector<mfp_hit> hits(n);
  for (size_t i = 0; i < n; ++i) {
    mfp_ray &r = rays[i];
    memset(&r, 0, sizeof r);
    r.origin = {mfp_fixed_from_double(clamp_coord(xs[i])), mfp_fixed_from_double(top),
                mfp_fixed_from_double(clamp_coord(zs[i]))};
    r.direction = {0, -MFP_FIXED_ONE, 0};
    r.max_distance = mfp_fixed_from_double(std::max(0.0, top - bottom));
    r.layer_mask = mask;
    r.kind = MFP_RAY_FOOT;
  }
  if (mfp_ground_raycast(rays.data(), hits.data(), (int32_t)n, g) != 0) return;
  for (size_t i = 0; i < n; ++i) {
    (*hit)[i] = hits[i].hit == 1;
    (*ys)[i] = d(hits[i].point.y);
  }
}

// --------------------------------------------------------------- a character

const char *gait_name(GaitKind k) {
  switch (k) {
    case GaitKind::kWalk: return "walk";
    case GaitKind::kRun: return "run";
    case GaitKind::kIdle: return "idle";
    case GaitKind::kTurn: return "turn in place";
    case GaitKind::kQuadrupedWalk: return "quadruped walk";
    case GaitKind::kClimb: return "climb";
  }
  return "gait";
}

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 dv(const mfp_vec3 &p) { return {d(p.x), d(p.y), d(p.z)}; }
double dot(const V3 &a, const V3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(const V3 &a, const V3 &b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 sub(const V3 &a, const V3 &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 mul(const V3 &a, double k) { return {a.x * k, a.y * k, a.z * k}; }
double len(const V3 &a) { return sqrt(dot(a, a)); }
// a without its component along the unit n.
V3 flatten(const V3 &a, const V3 &n) { return sub(a, mul(n, dot(a, n))); }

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
};

struct LimbStats {
  int grounded = 0, plants = 0;
  double worst_error = 0;
};

struct Range {
  double lo = 1e300, hi = -1e300;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
  void pad(double amount, double min_span) {
    if (empty()) {
      lo = 0;
      hi = 0;
    }
    lo -= amount;
    hi += amount;
    if (hi - lo < min_span) {
      const double mid = (lo + hi) / 2;
      lo = mid - min_span / 2;
      hi = mid + min_span / 2;
    }
  }
};

// Everything drawn for one character, by layer.
struct Panel {
  std::string side[kLayerCount], top[kLayerCount];
  std::string side_clip, top_clip;
};

bool planted(const LimbFrame &l) { return (l.flags & MFP_FLAG_PLANTED) != 0; }
bool grounded(const LimbFrame &l) { return (l.flags & MFP_FLAG_GROUNDED) != 0; }

// Lays out and draws character c's block from y = *cursor; advances it.
void draw_character(const Scenario &s, const RunRecord &r, int c, mfp_ground *ground, double *cursor, Panel *panel,
                    std::string *defs) {
  const CharacterSpec &spec = s.characters[(size_t)c];
  const int frames = (int)r.frames.size();
  auto at = [&](int f) -> const CharacterFrame & { return r.frames[(size_t)f][(size_t)c]; };

  View view;
  view.dt = d(s.dt);
  for (const mfp_limb_def &def : spec.limbs)
    if (def.limb >= 0 && def.limb < MFP_LIMB_COUNT) view.present[def.limb] = true;
  view.origin = dv(at(0).root);
  {
    // The walking direction: where the root went, or else the gait's heading.
    const double dx = d(at(frames - 1).root.x) - view.origin.x, dz = d(at(frames - 1).root.z) - view.origin.z;
    const double len = sqrt(dx * dx + dz * dz);
    if (len >= 0.5) {
      view.hx = dx / len;
      view.hz = dz / len;
    } else {
      const double a = d(spec.gait.heading) * kRadiansPerDegree;
      view.hx = sin(a);
      view.hz = cos(a);
    }
  }
  Range root_u, root_y;
  for (int f = 0; f < frames; ++f) {
    root_u.add(view.u(at(f).root));
    root_y.add(d(at(f).root.y));
  }
  view.by_time = root_u.hi - root_u.lo < 1.0 || root_y.hi - root_y.lo > root_u.hi - root_u.lo;
  view.eu = {view.hx, 0, view.hz};
  view.ev = {view.hz, 0, -view.hx};
  {
    V3 n{0, 1, 0};
    for (const mfp_limb_def &def : spec.limbs) {
      const V3 up = dv(def.up);
      if (def.limb >= 0 && def.limb < MFP_LIMB_COUNT && len(up) > 0) {
        n = mul(up, 1 / len(up));
        break;
      }
    }
    view.up_vertical = n.y > 0.999;
    if (view.by_time && !view.up_vertical) {
      // Forward on that plane: where the root went, else the heading, else anything.
      V3 e = flatten(sub(dv(at(frames - 1).root), view.origin), n);
      if (len(e) < 0.5) e = flatten(view.eu, n);
      if (len(e) < 1e-3) e = flatten(V3{1, 0, 0}, n);
      if (len(e) < 1e-3) e = flatten(V3{0, 0, 1}, n);
      view.eu = mul(e, 1 / len(e));
      view.ev = cross(n, view.eu);
    }
  }
  auto X = [&](int f, const mfp_vec3 &p) { return view.by_time ? f * view.dt : view.u(p); };

  const double hip = d(spec.rig.hip_height);
  auto pelvis_y = [&](int f) { return d(at(f).root.y) + hip + d(at(f).pelvis_offset.y); };

  // Ranges and statistics.
  Range xr, yr, vr, tu;  // side x, side y, top across, top along (time mode)
  Range offset;
  LimbStats stats[MFP_LIMB_COUNT];
  for (int f = 0; f < frames; ++f) {
    const CharacterFrame &cf = at(f);
    xr.add(X(f, cf.root));
    yr.add(pelvis_y(f));
    yr.add(d(cf.root.y) + hip);
    vr.add(view.fv(cf.root));
    tu.add(view.fu(cf.root));
    offset.add(d(cf.pelvis_offset.y));
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
      if (!view.present[l]) continue;
      const LimbFrame &lf = cf.limbs[l];
      xr.add(X(f, lf.fk));
      xr.add(X(f, lf.ik));
      yr.add(d(lf.fk.y));
      yr.add(d(lf.ik.y));
      if (grounded(lf)) {
        yr.add(d(lf.contact.y));
        vr.add(view.fv(lf.ik));
        tu.add(view.fu(lf.ik));
        stats[l].grounded++;
        stats[l].worst_error = std::max(stats[l].worst_error, fabs(d(lf.ground_error)));
      }
      if (planted(lf) && (f == 0 || !planted(at(f - 1).limbs[l]))) stats[l].plants++;
    }
  }
  if (view.by_time) {
    xr.lo = 0;
    xr.hi = std::max(1, frames - 1) * view.dt;
  } else {
    xr.pad(std::max(0.2, 0.02 * (xr.hi - xr.lo)), 1.0);
  }
  yr.pad(0.06 * (yr.hi - yr.lo) + 0.05, 0.5);

  // Block header.
  double y = *cursor;
  std::string &labels = panel->side[kLabels];
  std::string head = "Character " + std::to_string(c) + (spec.name.empty() ? "" : ": " + spec.name);
  char buf[256];
  const bool moves = spec.gait.kind != GaitKind::kIdle && spec.gait.kind != GaitKind::kTurn;
  snprintf(buf, sizeof buf, "(%s%s%s, heading %s°, %d limb%s)", gait_name(spec.gait.kind), moves ? ", " : "",
           moves ? (num(d(spec.gait.speed), 2) + " m/s").c_str() : "", num(d(spec.gait.heading), 0).c_str(),
           (int)spec.limbs.size(), spec.limbs.size() == 1 ? "" : "s");
  appendf(&labels, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"14\" font-weight=\"bold\" fill=\"%s\">%s<tspan dx=\"10\" font-weight=\"normal\" font-size=\"12\">%s</tspan></text>\n",
          kLeft - 60, y + 14, kText, xml(head).c_str(), xml(buf).c_str());
  y += 22;

  // Segments of this character: [first, end) frames, clamped.
  struct Seg {
    std::string name;
    int first, last;
    bool fk;
  };
  std::vector<Seg> segs;
  for (const Segment &sg : s.segments) {
    if (sg.character != c) continue;
    const int first = std::max(0, std::min(frames - 1, sg.first_frame));
    const int last = std::max(first, std::min(frames - 1, sg.end_frame - 1));
    if (sg.end_frame <= sg.first_frame || sg.first_frame >= frames) continue;
    segs.push_back(Seg{sg.name, first, last, sg.expect_fk});
  }
  const double label_rows = segs.empty() ? 0 : 28;
  y += label_rows;

  // ---- side view
  const double sx = kPlotW / (xr.hi - xr.lo);
  double side_h = 260;
  double exaggeration = 1;
  if (!view.by_time) {
    side_h = std::max(240.0, std::min(340.0, (yr.hi - yr.lo) * sx));
    exaggeration = side_h / (yr.hi - yr.lo) / sx;
  }
  panel->side_clip = "side-" + std::to_string(c);
  const Plot side = make_plot(kLeft, y, kPlotW, side_h, xr.lo, xr.hi, yr.lo, yr.hi, panel->side_clip);
  appendf(defs, "<clipPath id=\"%s\"><rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"/></clipPath>\n",
          side.clip.c_str(), side.left, side.top, side.w, side.h);

  // Segment bands (behind everything) and their labels above the plot.
  auto seg_x0 = [&](const Seg &sg) { return X(sg.first, at(sg.first).root); };
  auto seg_x1 = [&](const Seg &sg) {
    const int e = std::min(frames - 1, sg.last + 1);
    return X(e, at(e).root);
  };
  std::string bands;
  std::vector<double> bounds;
  for (size_t i = 0; i < segs.size(); ++i) {
    double a = side.x.at(seg_x0(segs[i])), b = side.x.at(seg_x1(segs[i]));
    if (a > b) std::swap(a, b);
    if (i % 2 == 1)
      appendf(&bands, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"#f0f0f4\"/>\n", a, side.top,
              b - a, side.h);
    bounds.push_back(a);
    bounds.push_back(b);
    std::string name = segs[i].name + (segs[i].fk ? " (FK expected)" : "");
    const double mid = std::max(side.left + 4, std::min(side.left + side.w - 4, (a + b) / 2));
    appendf(&panel->side[kSegments], "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" font-size=\"11\" fill=\"#333366\">%s</text>\n",
            mid, side.top - (i % 2 == 0 ? 17 : 5), xml(name).c_str());
  }
  std::sort(bounds.begin(), bounds.end());
  std::string bound_path;
  for (size_t i = 0; i < bounds.size(); ++i) {
    if (i > 0 && bounds[i] - bounds[i - 1] < 1.5) continue;
    appendf(&bound_path, "M%.2f %.2fV%.2f", bounds[i], side.top, side.top + side.h);
  }

  std::string &axes = panel->side[kAxes];
  draw_axes(side, view.by_time ? "time (s)" : "distance along the walk (m)", "height (m)", bands, &axes);

  // Terrain: profiles under the root's line (distance) or under the root
  // (time), then under each foot where that differs (a cross slope).
  const double ray_top = yr.hi + 1.0, ray_bottom = yr.lo - 50.0;
  std::vector<double> tx, tz, terrain_x;
  const int n_samples = view.by_time ? std::max(2, std::min(frames, kTerrainSamples)) : kTerrainSamples + 1;
  std::vector<int> sample_frame((size_t)n_samples);
  for (int k = 0; k < n_samples; ++k) {
    if (view.by_time) {
      const int f = frames <= 1 ? 0 : (int)lround((double)k * (frames - 1) / (n_samples - 1));
      sample_frame[(size_t)k] = f;
      tx.push_back(d(at(f).root.x));
      tz.push_back(d(at(f).root.z));
      terrain_x.push_back(f * view.dt);
    } else {
      const double u = xr.lo + (xr.hi - xr.lo) * k / (n_samples - 1);
      double wx;
      const double wz = view.along(u, 0, &wx);
      tx.push_back(wx);
      tz.push_back(wz);
      terrain_x.push_back(u);
    }
  }
  std::vector<double> ty;
  std::vector<bool> thit;
  ground_heights(ground, spec.layer_mask, tx, tz, ray_top, ray_bottom, &ty, &thit);
  {
    std::string &t = panel->side[kTerrain];
    std::string fill, line;
    Polyline edge;
    size_t k = 0;
    while (k < ty.size()) {
      if (!thit[k]) {
        ++k;
        continue;
      }
      const size_t start = k;
      while (k < ty.size() && thit[k]) ++k;
      std::string pts;
      appendf(&pts, "%.1f,%.1f", side.x.at(terrain_x[start]), side.top + side.h + 2);
      for (size_t j = start; j < k; ++j) {
        const double px = side.x.at(terrain_x[j]), py = side.y.at(ty[j]);
        appendf(&pts, " %.1f,%.1f", px, std::min(py, side.top + side.h + 2));
        edge.add(px, py);
      }
      appendf(&pts, " %.1f,%.1f", side.x.at(terrain_x[k - 1]), side.top + side.h + 2);
      appendf(&fill, "<polygon points=\"%s\"/>\n", pts.c_str());
      edge.flush(&line, "");
    }
    if (!fill.empty()) appendf(&t, "<g fill=\"%s\" stroke=\"none\">\n%s</g>\n", kTerrainFill, fill.c_str());
    if (!line.empty())
      appendf(&t, "<g fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n%s</g>\n",
              kTerrainLine, line.c_str());
    // Under each foot, when it differs from the centre line.
    std::vector<double> lanes_drawn;
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
      if (!view.present[l]) continue;
      const mfp_limb_def *def = nullptr;
      for (const mfp_limb_def &ld : spec.limbs)
        if (ld.limb == l) def = &ld;
      const double ux = d(def->up.x), uy = d(def->up.y), uz = d(def->up.z);
      if (!(uy > 0.9 * sqrt(ux * ux + uy * uy + uz * uz))) continue;  // rays not downward: no profile
      double lane = 0;
      for (int f = 0; f < frames; ++f) lane += view.v(at(f).limbs[l].fk);
      lane /= frames;
      bool duplicate = false;
      for (double other : lanes_drawn) duplicate |= fabs(other - lane) < 0.03;
      if (duplicate || (!view.by_time && fabs(lane) < 0.02)) continue;
      std::vector<double> lx, lz, ly;
      std::vector<bool> lhit;
      for (int k2 = 0; k2 < n_samples; ++k2) {
        if (view.by_time) {
          const LimbFrame &lf = at(sample_frame[(size_t)k2]).limbs[l];
          lx.push_back(d(lf.fk.x));
          lz.push_back(d(lf.fk.z));
        } else {
          double wx;
          const double wz = view.along(terrain_x[(size_t)k2], lane, &wx);
          lx.push_back(wx);
          lz.push_back(wz);
        }
      }
      ground_heights(ground, spec.layer_mask, lx, lz, ray_top, ray_bottom, &ly, &lhit);
      bool differs = false;
      for (size_t j = 0; j < ly.size() && !differs; ++j)
        differs = lhit[j] != thit[j] || (lhit[j] && fabs(ly[j] - ty[j]) > 0.01);
      if (!differs) continue;
      lanes_drawn.push_back(lane);
      Polyline p;
      std::string lines;
      for (size_t j = 0; j < ly.size(); ++j) {
        if (!lhit[j]) {
          p.flush(&lines, "");
          continue;
        }
        p.add(side.x.at(terrain_x[j]), side.y.at(ly[j]));
      }
      p.flush(&lines, "");
      appendf(&t, "<g fill=\"none\" stroke=\"%s\" stroke-width=\"1\" stroke-dasharray=\"1.5,2.5\" stroke-opacity=\"0.8\" data-under=\"%s\">\n%s</g>\n",
              kLimbColour[l], kLimbName[l], lines.c_str());
    }
  }

  if (!bound_path.empty())
    appendf(&panel->side[kSegments], "<path d=\"%s\" stroke=\"#5555aa\" stroke-width=\"1\" stroke-dasharray=\"5,3\" fill=\"none\"/>\n",
            bound_path.c_str());

  // FK and placed paths, contacts, plant starts.
  for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
    if (!view.present[l]) continue;
    Polyline fk, ik;
    double last_cx = -1e9, last_cy = -1e9;
    // Over time a standing foot's contacts would be a solid row: sparser.
    const double spacing = view.by_time ? 3 * kDotSpacingPx : kDotSpacingPx;
    std::string dots, tris;
    for (int f = 0; f < frames; ++f) {
      const LimbFrame &lf = at(f).limbs[l];
      fk.add(side.x.at(X(f, lf.fk)), side.y.at(d(lf.fk.y)));
      ik.add(side.x.at(X(f, lf.ik)), side.y.at(d(lf.ik.y)));
      if (grounded(lf)) {
        const double cx = side.x.at(X(f, lf.contact)), cy = side.y.at(d(lf.contact.y));
        if (fabs(cx - last_cx) >= spacing || fabs(cy - last_cy) >= spacing) {
          appendf(&dots, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"1.6\"/>\n", cx, cy);
          last_cx = cx;
          last_cy = cy;
        }
      }
      if (planted(lf) && (f == 0 || !planted(at(f - 1).limbs[l]))) {
        const double px = side.x.at(X(f, lf.ik)), py = side.y.at(d(lf.ik.y));
        appendf(&tris, "<path d=\"M%.1f %.1fl-4.5 -8h9z\"/>\n", px, py - 1);
      }
    }
    std::string fk_line, ik_line;
    fk.flush(&fk_line, "");
    ik.flush(&ik_line, "");
    appendf(&panel->side[kFk], "<g data-limb=\"%s\">\n%s</g>\n", kLimbName[l], fk_line.c_str());
    appendf(&panel->side[kIk], "<g stroke=\"%s\" data-limb=\"%s\">\n%s</g>\n", kLimbColour[l], kLimbName[l],
            ik_line.c_str());
    if (!dots.empty())
      appendf(&panel->side[kContacts], "<g fill=\"%s\" data-limb=\"%s\">\n%s</g>\n", kLimbColour[l], kLimbName[l],
              dots.c_str());
    if (!tris.empty())
      appendf(&panel->side[kPlants], "<g fill=\"%s\" data-limb=\"%s\">\n%s</g>\n", kLimbColour[l], kLimbName[l],
              tris.c_str());
  }

  // The pelvis: the rig's hip height over the root, moved by the pelvis
  // offset; the unmoved height dotted when there is an offset to see.
  {
    Polyline p, rest;
    for (int f = 0; f < frames; ++f) {
      p.add(side.x.at(X(f, at(f).root)), side.y.at(pelvis_y(f)));
      rest.add(side.x.at(X(f, at(f).root)), side.y.at(d(at(f).root.y) + hip));
    }
    std::string line;
    if (offset.lo != 0 || offset.hi != 0) rest.flush(&line, "stroke-dasharray=\"1,3\" stroke-width=\"1\"");
    p.flush(&line, "");
    panel->side[kPelvis] += line;
    const double lx = side.x.at(X(0, at(0).root)) + 6, ly = side.y.at(pelvis_y(0)) - 6;
    appendf(&panel->side[kLabels], "<text x=\"%.2f\" y=\"%.2f\" fill=\"%s\" font-size=\"10\">pelvis</text>\n",
            std::min(lx, side.left + side.w - 40), std::max(ly, side.top + 10), kPelvisColour);
  }

  y += side_h + 32;
  std::string caption;
  if (view.by_time)
    caption = "Side view over time: the root goes less than 1 m along its heading, or mostly up (idle, turn, climb).";
  else
    caption = "Side view along the walk, vertical scale x" + num(exaggeration, 1) + ".";
  caption += " Pelvis: root + hip height " + num(hip, 2) + " m + pelvis offset (" + num(offset.lo * 100, 1) +
             " to " + num(offset.hi * 100, 1) + " cm).";
  appendf(&labels, "<text x=\"%.2f\" y=\"%.2f\" fill=\"#555555\" font-size=\"10.5\">%s</text>\n", kLeft, y + 6,
          xml(caption).c_str());
  y += 24;

  // ---- top view
  vr.pad(0.12, 0.5);
  Plot top;
  panel->top_clip = "top-" + std::to_string(c);
  double across_scale = 1;
  if (!view.by_time) {
    const double h = std::max(80.0, std::min(200.0, (vr.hi - vr.lo) * sx));
    top = make_plot(kLeft, y, kPlotW, h, xr.lo, xr.hi, vr.lo, vr.hi, panel->top_clip);
    across_scale = h / (vr.hi - vr.lo) / sx;
  } else {
    tu.pad(0.15, 1.0);
    const double scale = std::min(kPlotW / (tu.hi - tu.lo), 200.0 / (vr.hi - vr.lo));
    top = make_plot(kLeft, y, (tu.hi - tu.lo) * scale, (vr.hi - vr.lo) * scale, tu.lo, tu.hi, vr.lo, vr.hi,
                    panel->top_clip);
  }
  // Across the walk, "right" (mfp's side axis) points down the page.
  std::swap(top.y.p0, top.y.p1);
  appendf(defs, "<clipPath id=\"%s\"><rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"/></clipPath>\n",
          top.clip.c_str(), top.left, top.top, top.w, top.h);
  draw_axes(top, !view.by_time ? "distance along the walk (m)" : view.up_vertical ? "along the heading (m)" : "forward on the surface (m)",
            "across (m)",
            std::string(), &panel->top[kAxes]);
  if (!view.by_time && !bound_path.empty()) {
    std::string tb;
    for (size_t i = 0; i < bounds.size(); ++i) {
      if (i > 0 && bounds[i] - bounds[i - 1] < 1.5) continue;
      appendf(&tb, "M%.2f %.2fV%.2f", bounds[i], top.top, top.top + top.h);
    }
    appendf(&panel->top[kSegments], "<path d=\"%s\" stroke=\"#5555aa\" stroke-width=\"1\" stroke-dasharray=\"5,3\" fill=\"none\"/>\n",
            tb.c_str());
  }
  {
    // The animation's yaw (degrees about +y; 0 faces +z) at frame f.
    const bool climbing = spec.gait.kind == GaitKind::kClimb;
    auto yaw_at = [&](int f) {
      double yaw = d(spec.gait.heading);
      if (spec.gait.kind == GaitKind::kTurn) yaw += d(spec.gait.turn_rate) * f * view.dt;
      return yaw;
    };
    std::string &fp = panel->top[kFootprints];
    Polyline root;
    for (int f = 0; f < frames; ++f) root.add(top.x.at(view.fu(at(f).root)), top.y.at(view.fv(at(f).root)));
    std::string line;
    root.flush(&line, "stroke=\"#b0b0b0\" stroke-width=\"1\" fill=\"none\" stroke-dasharray=\"6,3\"");
    fp += line;
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
      if (!view.present[l]) continue;
      double foot_length = 0.22, half_width = 0.05;
      mfp_vec3 forward = {0, 0, MFP_FIXED_ONE};
      for (const mfp_limb_def &ld : spec.limbs)
        if (ld.limb == l) {
          foot_length = d(ld.foot_length);
          half_width = d(ld.foot_half_width);
          forward = ld.forward;
        }
      std::string dots, prints;
      double lx = -1e9, ly = -1e9;
      for (int f = 0; f < frames; ++f) {
        const LimbFrame &lf = at(f).limbs[l];
        if (!grounded(lf) && !planted(lf)) continue;
        const double px = top.x.at(view.fu(lf.ik)), py = top.y.at(view.fv(lf.ik));
        if (fabs(px - lx) >= kDotSpacingPx || fabs(py - ly) >= kDotSpacingPx) {
          appendf(&dots, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"1.3\"/>\n", px, py);
          lx = px;
          ly = py;
        }
        if (planted(lf) && (f == 0 || !planted(at(f - 1).limbs[l]))) {
          // A foot outline from just behind the ankle to the toe, turned as
          // the animation turns the foot (the root's yaw on the limb's forward).
          const double yaw = yaw_at(f) * kRadiansPerDegree;
          const V3 fw0 = dv(forward);
          const V3 fw = climbing ? fw0 : V3{fw0.x * cos(yaw) + fw0.z * sin(yaw), fw0.y, -fw0.x * sin(yaw) + fw0.z * cos(yaw)};
          double au = dot(fw, view.eu), av = dot(fw, view.ev);
          const double alen = sqrt(au * au + av * av);
          if (alen < 0.3) {
            au = 1;
            av = 0;
          } else {
            au /= alen;
            av /= alen;
          }
          const double cu = view.fu(lf.ik), cv = view.fv(lf.ik);
          const double along_[4] = {-0.25 * foot_length, 0.75 * foot_length, 0.75 * foot_length, -0.25 * foot_length};
          const double side_[4] = {-half_width, -half_width, half_width, half_width};
          appendf(&prints, "<path d=\"");
          for (int k = 0; k < 4; ++k)
            appendf(&prints, "%s%.1f %.1f", k ? "L" : "M", top.x.at(cu + along_[k] * au - side_[k] * av),
                    top.y.at(cv + along_[k] * av + side_[k] * au));
          appendf(&prints, "Z\"/>\n");
        }
      }
      appendf(&fp, "<g fill=\"%s\" fill-opacity=\"0.5\" data-limb=\"%s\">\n%s</g>\n", kLimbColour[l], kLimbName[l],
              dots.c_str());
      if (!prints.empty())
        appendf(&fp, "<g fill=\"%s\" fill-opacity=\"0.22\" stroke=\"%s\" stroke-width=\"1\" data-limb=\"%s\">\n%s</g>\n",
                kLimbColour[l], kLimbColour[l], kLimbName[l], prints.c_str());
    }
  }
  y += top.h + 32;
  std::string top_caption = view.up_vertical ? "Top view" : "Footprints seen along the limbs' up vector (face-on to the surface)";
  top_caption += ": placed ankles on grounded frames (dots), an outline where each plant starts";
  if (!view.by_time && fabs(across_scale - 1) > 0.05) top_caption += "; across scale x" + num(across_scale, 1);
  top_caption += ".";
  appendf(&labels, "<text x=\"%.2f\" y=\"%.2f\" fill=\"#555555\" font-size=\"10.5\">%s</text>\n", kLeft, y + 6,
          xml(top_caption).c_str());
  // One figure per limb, in its colour, packed into lines.
  double sx_text = kLeft;
  y += 16;
  for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
    if (!view.present[l]) continue;
    snprintf(buf, sizeof buf, "%s: %d plant%s, grounded %s%% of frames, worst ground error %s mm", kLimbName[l],
             stats[l].plants, stats[l].plants == 1 ? "" : "s",
             num(100.0 * stats[l].grounded / std::max(1, frames), 0).c_str(),
             num(stats[l].worst_error * 1000, 2).c_str());
    const double w = text_width(buf, 10.5) + 24;
    if (sx_text + w > kWidth - kRight && sx_text > kLeft) {
      sx_text = kLeft;
      y += 14;
    }
    appendf(&labels, "<text x=\"%.2f\" y=\"%.2f\" fill=\"%s\" font-size=\"10.5\">%s</text>\n", sx_text, y + 6,
            kLimbColour[l], xml(buf).c_str());
    sx_text += w;
  }
  y += 30;
  *cursor = y;
}

// ------------------------------------------------------------------ legend

// Lays out the legend from (x0, y) across the page; returns the y below it.
double draw_legend(const bool limbs[MFP_LIMB_COUNT], double y, std::string *out) {
  struct Item {
    std::string symbol;  // drawn with (0, 0) at the symbol's centre-left
    std::string text;
  };
  std::vector<Item> items;
  char buf[512];
  snprintf(buf, sizeof buf, "<rect x=\"0\" y=\"-6\" width=\"22\" height=\"12\" fill=\"%s\" stroke=\"none\"/><path d=\"M0 -6H22\" stroke=\"%s\" stroke-width=\"1.5\"/>",
           kTerrainFill, kTerrainLine);
  items.push_back({buf, "terrain (vertical rays)"});
  snprintf(buf, sizeof buf, "<path d=\"M0 0H22\" stroke=\"%s\" stroke-width=\"1\" stroke-dasharray=\"4,3\"/>", kFkColour);
  items.push_back({buf, "FK ankle path"});
  for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
    if (!limbs[l]) continue;
    snprintf(buf, sizeof buf, "<path d=\"M0 0H22\" stroke=\"%s\" stroke-width=\"1.8\"/>", kLimbColour[l]);
    items.push_back({buf, std::string("placed ") + kLimbName[l]});
  }
  items.push_back({"<circle cx=\"5\" cy=\"0\" r=\"2\" fill=\"#555555\"/>", "contact"});
  items.push_back({"<path d=\"M5 4l-4.5 -8h9z\" fill=\"#555555\"/>", "plant starts"});
  snprintf(buf, sizeof buf, "<path d=\"M0 0H22\" stroke=\"%s\" stroke-width=\"1.6\"/>", kPelvisColour);
  items.push_back({buf, "pelvis height"});
  items.push_back({"<rect x=\"0\" y=\"-4\" width=\"14\" height=\"8\" rx=\"2\" fill=\"#555555\" fill-opacity=\"0.22\" stroke=\"#555555\"/>",
                   "footprint (top view)"});
  items.push_back({"<path d=\"M6 -7V7\" stroke=\"#5555aa\" stroke-dasharray=\"3,2\"/>", "segment boundary"});

  appendf(out, "<g id=\"legend\" font-size=\"%.0f\" fill=\"%s\">\n", kFontSize, kText);
  double x = kLeft;
  for (const Item &it : items) {
    const double w = 28 + text_width(it.text, kFontSize) + 18;
    if (x + w > kWidth - kRight && x > kLeft) {
      x = kLeft;
      y += 18;
    }
    appendf(out, "<g transform=\"translate(%.2f %.2f)\">%s<text x=\"28\" y=\"4\">%s</text></g>\n", x, y,
            it.symbol.c_str(), xml(it.text).c_str());
    x += w;
  }
  out->append("</g>\n");
  return y + 18;
}

}  // namespace svg_detail

bool write_svg(const Scenario &s, const RunRecord &r, const char *path, std::string *error) {
  using namespace svg_detail;
  if (!path) {
    set_error(error, "no SVG path given");
    return false;
  }
  if (!record_matches(s, r, error)) return false;

  const int frames = (int)r.frames.size();
  const int characters = (int)s.characters.size();
  const int drawn = frames > 0 ? std::min(characters, kMaxPanels) : 0;
  const std::string name = s.name.empty() ? "unnamed scenario" : s.name;

  std::string note;
  mfp_ground *ground = drawn > 0 ? build_ground(s, &note) : nullptr;

  std::string head, defs;
  const std::string title = "mfp-sim: " + name;
  appendf(&head, "<text x=\"%.2f\" y=\"30\" font-size=\"20\" font-weight=\"bold\" fill=\"%s\">%s</text>\n", kLeft - 60,
          kText, xml(title).c_str());
  char buf[512];
  snprintf(buf, sizeof buf, "%d frames of %s s (%s s), %d character%s", frames, num(d(s.dt), 4).c_str(),
           num(frames * d(s.dt), 2).c_str(), characters, characters == 1 ? "" : "s");
  std::string sub = buf;
  if (drawn < characters && drawn > 0)
    sub += "; showing the first " + std::to_string(drawn) + " of " + std::to_string(characters) + " characters";
  if (frames == 0) sub += "; nothing to draw";
  if (!note.empty()) sub += "; " + note;
  appendf(&head, "<text x=\"%.2f\" y=\"50\" font-size=\"12\" fill=\"#444444\">%s</text>\n", kLeft - 60,
          xml(sub).c_str());

  bool limbs_used[MFP_LIMB_COUNT] = {false, false, false, false};
  for (int c = 0; c < drawn; ++c)
    for (const mfp_limb_def &def : s.characters[(size_t)c].limbs)
      if (def.limb >= 0 && def.limb < MFP_LIMB_COUNT) limbs_used[def.limb] = true;
  std::string legend;
  double y = draw_legend(limbs_used, 72, &legend) + 10;

  std::vector<Panel> panels((size_t)drawn);
  for (int c = 0; c < drawn; ++c) draw_character(s, r, c, ground, &y, &panels[(size_t)c], &defs);
  mfp_ground_destroy(ground);
  if (drawn < characters && drawn > 0) {
    snprintf(buf, sizeof buf, "%d more character%s not drawn (the trace, --csv, has them all).",
             characters - drawn, characters - drawn == 1 ? "" : "s");
    appendf(&head, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"12\" fill=\"#444444\">%s</text>\n", kLeft - 60, y + 4,
            buf);
    y += 20;
  }
  const double height = ceil(y + 10);

  // Per-layer styles: one place for every panel's strokes.
  static const char *const kLayerStyle[kLayerCount] = {
      "",
      "",
      "",
      "fill=\"none\" stroke=\"#8a8a8a\" stroke-width=\"1\" stroke-dasharray=\"4,3\" stroke-linejoin=\"round\" stroke-linecap=\"round\"",
      "fill=\"none\" stroke=\"#7b3fa0\" stroke-width=\"1.6\" stroke-linejoin=\"round\" stroke-linecap=\"round\"",
      "fill=\"none\" stroke-width=\"1.6\" stroke-linejoin=\"round\" stroke-linecap=\"round\"",
      "fill-opacity=\"0.75\"",
      "stroke=\"#ffffff\" stroke-width=\"0.6\"",
      "",
      "",
  };

  std::string doc;
  doc.reserve(1 << 20);
  appendf(&doc, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  appendf(&doc, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"%.0f\">\n",
          kWidth, height, kWidth, height, kFontSize);
  appendf(&doc, "<title>%s</title>\n", xml(title).c_str());
  appendf(&doc, "<desc>%s. Side view: terrain, FK and placed ankle paths, contacts, plant starts, pelvis height. Top view: footprints.</desc>\n",
          xml(sub).c_str());
  doc += "<defs>\n" + defs + "</defs>\n";
  appendf(&doc, "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"#ffffff\"/>\n", kWidth, height);
  doc += "<g id=\"header\">\n" + head + "</g>\n";
  for (int k = 0; k < kLayerCount; ++k) {
    appendf(&doc, "<g id=\"%s\"%s%s>\n", kLayerId[k], kLayerStyle[k][0] ? " " : "", kLayerStyle[k]);
    for (int c = 0; c < drawn; ++c) {
      const Panel &p = panels[(size_t)c];
      // Axes and labels lie outside the plots: only the data is clipped.
      const bool clip = k != kAxes && k != kLabels && k != kSegments;
      if (!p.side[k].empty()) {
        if (clip)
          appendf(&doc, "<g clip-path=\"url(#%s)\" data-character=\"%d\">\n", p.side_clip.c_str(), c);
        else
          appendf(&doc, "<g data-character=\"%d\">\n", c);
        doc += p.side[k];
        doc += "</g>\n";
      }
      if (!p.top[k].empty()) {
        if (clip)
          appendf(&doc, "<g clip-path=\"url(#%s)\" data-character=\"%d\">\n", p.top_clip.c_str(), c);
        else
          appendf(&doc, "<g data-character=\"%d\">\n", c);
        doc += p.top[k];
        doc += "</g>\n";
      }
    }
    doc += "</g>\n";
  }
  doc += legend;
  doc += "</svg>\n";

  FILE *file = open_output(path, error);
  if (!file) return false;
  return close_output(file, fwrite(doc.data(), 1, doc.size(), file) == doc.size(), path, error);
}

}  // namespace sim
