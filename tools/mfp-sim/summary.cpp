#include "summary.h"

#include <math.h>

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
  for (const mfp_limb_def &def : c.limbs) {
    const int l = def.limb;
    bool in_plant = false;
    mfp_vec3 anchor{};
    for (int32_t f = first; f < end; ++f) {
      const LimbFrame &lf = r.frames[f][seg.character].limbs[l];
      if (!(lf.flags & MFP_FLAG_ACTIVE)) continue;
      active++;
      grounded += (lf.flags & MFP_FLAG_GROUNDED) != 0;
      if (lf.ik_weight == 0) out.fk_limb_frames++;
      if (lf.measured && d(lf.ground_error) > out.worst_ankle_error) out.worst_ankle_error = d(lf.ground_error);
      // A plant episode: planted and fully placed frame after frame.
      const bool holding = (lf.flags & MFP_FLAG_PLANTED) && lf.ik_weight == MFP_FIXED_ONE &&
                           lf.plant_weight == MFP_FIXED_ONE;
      if (holding && !in_plant) anchor = lf.ik;
      if (holding) {
        // Drift in the ground's plane: the part not along the limb's up
        // (ground height changes under a plant are allowed).
        const double up[3] = {d(def.up.x), d(def.up.y), d(def.up.z)};
        const double n = sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
        double m[3] = {d(lf.ik.x) - d(anchor.x), d(lf.ik.y) - d(anchor.y), d(lf.ik.z) - d(anchor.z)};
        const double along = (m[0] * up[0] + m[1] * up[1] + m[2] * up[2]) / n;
        for (int k = 0; k < 3; ++k) m[k] -= along * up[k] / n;
        const double drift = sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
        if (drift > out.planted_drift) out.planted_drift = drift;
      }
      in_plant = holding;
    }
  }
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
    if (!named) segments.push_back(Segment{s.characters[c].name, (int32_t)c, 0, (int32_t)r.frames.size(), false});
  }
  for (const Segment &seg : segments) rows.push_back(summarize_segment(s, r, seg));
  return rows;
}

void print_summary(FILE *out, const Scenario &s, const RunRecord &r, const std::vector<SegmentSummary> &rows) {
  fprintf(out, "%s: %zu characters, %zu frames of %.4f s\n\n", s.name.c_str(), s.characters.size(), r.frames.size(),
          d(s.dt));
  fprintf(out, "%-11s %-13s %6s %9s %12s %12s %17s %6s %8s\n", "character", "segment", "frames", "grounded",
          "ankle err", "plant drift", "pelvis range", "rays", "us/step");
  for (const SegmentSummary &row : rows) {
    fprintf(out, "%-11s %-13s %6d %8.1f%% %9.3f mm %9.3f mm %+7.3f..%+6.3f m %6.1f %8.1f%s\n", row.character.c_str(),
            row.name.c_str(), row.frames, row.grounded_percent, 1000 * row.worst_ankle_error, 1000 * row.planted_drift,
            row.pelvis_min, row.pelvis_max, row.rays_per_step, row.microseconds_per_step,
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
    if (row.worst_ankle_error > kAnkleErrorBound)
      fprintf(out, "check: %s, %s: ankle error %.3f mm > 1 mm\n", who, where, 1000 * row.worst_ankle_error), ok = false;
    if (row.planted_drift > kPlantedDriftBound)
      fprintf(out, "check: %s, %s: planted drift %.3f mm > 1 mm\n", who, where, 1000 * row.planted_drift), ok = false;
    if (row.expect_fk && row.fk_limb_frames == 0)
      fprintf(out, "check: %s, %s: no foot fell back to FK\n", who, where), ok = false;
  }
  if (ok) fprintf(out, "check: every segment within bounds (ankle error and planted drift <= 1 mm, gaps in FK)\n");
  return ok;
}

}  // namespace sim
