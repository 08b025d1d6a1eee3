#include "summary.h"

#include <math.h>

#include "body_tilt.h"

namespace sim {
namespace {

double d(mfp_fixed v) { return mfp_fixed_to_double(v); }

SegmentSummary summarize_segment(const Scenario &s, const RunRecord &r, const Segment &seg) {
  SegmentSummary out;
  out.name = seg.name;
  const CharacterSpec &c = s.characters[(size_t)seg.character];
  out.character = c.name;
  out.expect_fk = seg.expect_fk;
  const int32_t first = seg.first_frame < 0 ? 0 : seg.first_frame;
  const int32_t end = seg.end_frame > (int32_t)r.frames.size() ? (int32_t)r.frames.size() : seg.end_frame;
  out.frames = end > first ? end - first : 0;
  if (out.frames == 0) return out;

  long active = 0, grounded = 0;
  double rays = 0, seconds = 0;
  out.pelvis_min = out.pelvis_max = d(r.frames[first][seg.character].pelvis_offset.y);
  out.bounds = seg.bounds;
  for (const mfp_limb_def &def : c.limbs) {
    for (int32_t f = first; f < end; ++f) {
      const LimbFrame &lf = r.frames[f][seg.character].limbs[def.limb];
      if (!(lf.flags & MFP_FLAG_ACTIVE)) continue;
      active++;
      grounded += (lf.flags & MFP_FLAG_GROUNDED) != 0;
      if (lf.ik_weight == 0) out.fk_limb_frames++;
      if (lf.sole_measured) {
        out.sole_sink = fmax(out.sole_sink, lf.sole_sink);
        out.sole_gap = fmax(out.sole_gap, lf.sole_gap);
      }
      out.pop = fmax(out.pop, lf.pop);
      out.stretch_frames += lf.stretched;
      out.skate = fmax(out.skate, lf.skate);
    }
  }
  for (int32_t f = first; f < end; ++f) {
    const BodyTilt &body = r.frames[f][seg.character].body;
    if (!body.measured) continue;
    out.body_measured = true;
    out.ground_pitch = fmax(out.ground_pitch, fabs(body.ground_pitch));
    out.ground_roll = fmax(out.ground_roll, fabs(body.ground_roll));
    out.pitch_off = fmax(out.pitch_off, fabs(body.body_pitch - body.ground_pitch));
    out.roll_off = fmax(out.roll_off, fabs(body.body_roll - body.ground_roll));
  }
  out.body_off = fmax(out.pitch_off, out.roll_off);
  for (int32_t f = first; f < end; ++f) {
    const double y = d(r.frames[f][seg.character].pelvis_offset.y);
    if (y < out.pelvis_min) out.pelvis_min = y;
    if (y > out.pelvis_max) out.pelvis_max = y;
    rays += r.rays_per_character[f][seg.character];
    seconds += r.step_seconds[f];
  }
  out.grounded_percent = active ? 100.0 * grounded / active : 0;
  out.rays_per_step = rays / out.frames;
  out.microseconds_per_step = 1e6 * seconds / out.frames;
  return out;
}

}  // namespace

std::vector<SegmentSummary> summarize(const Scenario &s, const RunRecord &r) {
  std::vector<SegmentSummary> rows;
  std::vector<Segment> segments = s.segments;
  // Characters no segment names get one of their own, the whole run.
  for (size_t c = 0; c < s.characters.size(); ++c) {
    bool named = false;
    for (const Segment &seg : s.segments) named |= seg.character == (int32_t)c;
    if (!named) segments.push_back(Segment{s.characters[c].name, (int32_t)c, 0, (int32_t)r.frames.size(), false, s.bounds});
  }
  for (const Segment &seg : segments) rows.push_back(summarize_segment(s, r, seg));
  return rows;
}

void print_summary(FILE *out, const Scenario &s, const RunRecord &r, const std::vector<SegmentSummary> &rows) {
  fprintf(out, "%s: %zu characters, %zu frames of %.4f s\n\n", s.name.c_str(), s.characters.size(), r.frames.size(),
          d(s.dt));
  fprintf(out, "%-14s %-13s %6s %9s %10s %10s %10s %7s %10s %15s %15s %17s %6s %8s\n", "character", "segment",
          "frames", "grounded", "sole sink", "sole gap", "pop", "stretch", "skate", "ground tilt", "body off",
          "pelvis range", "rays", "us/step");
  for (const SegmentSummary &row : rows) {
    // Pitch/roll, degrees; "-" when no frame had three limbs or more on ground.
    char tilt[48] = "-", off[48] = "-";
    if (row.body_measured) {
      snprintf(tilt, sizeof tilt, "%.2f/%.2f deg", row.ground_pitch, row.ground_roll);
      snprintf(off, sizeof off, "%.2f/%.2f deg", row.pitch_off, row.roll_off);
    }
    fprintf(out, "%-14s %-13s %6d %8.1f%% %7.3f mm %7.3f mm %6.3f m/s %7d %7.3f mm %15s %15s %+7.3f..%+6.3f m %6.1f %8.1f%s\n",
            row.character.c_str(), row.name.c_str(), row.frames, row.grounded_percent, 1000 * row.sole_sink,
            1000 * row.sole_gap, row.pop, row.stretch_frames, 1000 * row.skate, tilt, off, row.pelvis_min,
            row.pelvis_max, row.rays_per_step, row.microseconds_per_step,
            row.expect_fk ? (row.fk_limb_frames > 0 ? "  (falls back to FK)" : "  (NO FK FALLBACK)") : "");
  }
  fprintf(out, "\nfinal state hashes:");
  for (size_t c = 0; c < s.characters.size(); ++c)
    fprintf(out, " %s %016llx", s.characters[c].name.c_str(), (unsigned long long)r.final_state_hash[c]);
  fprintf(out, "\n%zu frames, output hash %016llx\n", r.frames.size(), (unsigned long long)r.output_hash);
}

bool check_bounds(FILE *out, const std::vector<SegmentSummary> &rows) {
  bool ok = true;
  for (const SegmentSummary &row : rows) {
    const char *who = row.character.c_str(), *where = row.name.c_str();
    const Bounds &b = row.bounds;
    auto over = [&](const char *what, double value, mfp_fixed bound, double unit, const char *unit_name) {
      if (bound == kUnbounded || value <= d(bound)) return;
      fprintf(out, "check: %s, %s: %s %.3f %s > %.3f %s\n", who, where, what, unit * value, unit_name,
              unit * d(bound), unit_name);
      ok = false;
    };
    over("sole sink", row.sole_sink, b.sole, 1000, "mm");
    over("sole gap", row.sole_gap, b.sole, 1000, "mm");
    over("pop", row.pop, b.pop, 1, "m/s");
    over("skate", row.skate, b.skate, 1000, "mm");
    over("body off the ground", row.body_off, b.body, 1, "deg");
    if (b.body != kUnbounded && !row.body_measured)
      fprintf(out, "check: %s, %s: the body is bounded but never measured\n", who, where), ok = false;
    if (row.stretch_frames > b.stretch)
      fprintf(out, "check: %s, %s: %d stretched frames > %d\n", who, where, row.stretch_frames, b.stretch), ok = false;
    if (row.expect_fk && row.fk_limb_frames == 0)
      fprintf(out, "check: %s, %s: no foot fell back to FK\n", who, where), ok = false;
  }
  if (ok) fprintf(out, "check: every segment within its bounds (sole, pop, stretch, skate, body; gaps in FK)\n");
  return ok;
}

}  // namespace sim
