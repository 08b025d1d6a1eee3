#include "csv.h"

#include "output_file.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include <string>
#include <vector>

namespace sim {
namespace csv_detail {

const char *const kLimbIds[MFP_LIMB_COUNT] = {"left_foot", "right_foot", "left_hand", "right_hand"};

// The limbs a character has: those in its definition, by limb id.
void present_limbs(const CharacterSpec &c, bool present[MFP_LIMB_COUNT]) {
  for (int l = 0; l < MFP_LIMB_COUNT; ++l) present[l] = false;
  for (const mfp_limb_def &def : c.limbs)
    if (def.limb >= 0 && def.limb < MFP_LIMB_COUNT) present[def.limb] = true;
}

// The record must hold every character of the scenario in every frame.
// Q16.16 with six decimals: within 0.5e-6 of the value, under half of one
// step (2^-17), so it reads back to the same bits.
char *put_fixed(char *p, mfp_fixed v) {
  return p + sprintf(p, ",%.6f", mfp_fixed_to_double(v));
}

char *put_vec(char *p, const mfp_vec3 &v) {
  p = put_fixed(p, v.x);
  p = put_fixed(p, v.y);
  return put_fixed(p, v.z);
}

}  // namespace csv_detail

bool write_csv(const Scenario &s, const RunRecord &r, const char *path, std::string *error) {
  using namespace csv_detail;
  if (!can_write(s, r, path, "CSV", error)) return false;

  FILE *file = open_output(path, error);
  if (!file) return false;
  static const char kHeader[] =
      "frame,time,character,limb,fk_x,fk_y,fk_z,ik_x,ik_y,ik_z,contact_x,contact_y,contact_z,"
      "ik_weight,plant_weight,grounded,planted,pelvis_offset_y,sole_sink,sole_gap,pop,stretched,skate,flags\n";
  bool ok = fputs(kHeader, file) >= 0;

  std::vector<std::vector<bool>> present(s.characters.size(), std::vector<bool>(MFP_LIMB_COUNT));
  for (size_t c = 0; c < s.characters.size(); ++c) {
    bool p[MFP_LIMB_COUNT];
    present_limbs(s.characters[c], p);
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) present[c][l] = p[l];
  }
  const double dt = mfp_fixed_to_double(s.dt);
  // A row is at most 24 fields of under 24 characters each.
  char row[768];
  for (size_t f = 0; ok && f < r.frames.size(); ++f) {
    const double time = (double)f * dt;
    for (size_t c = 0; ok && c < s.characters.size(); ++c) {
      const CharacterFrame &cf = r.frames[f][c];
      for (int l = 0; ok && l < MFP_LIMB_COUNT; ++l) {
        if (!present[c][l]) continue;
        const LimbFrame &lf = cf.limbs[l];
        char *p = row;
        p += sprintf(p, "%zu,%.6f,%zu,%s", f, time, c, kLimbIds[l]);
        p = put_vec(p, lf.fk);
        p = put_vec(p, lf.ik);
        p = put_vec(p, lf.contact);
        p = put_fixed(p, lf.ik_weight);
        p = put_fixed(p, lf.plant_weight);
        p += sprintf(p, ",%d,%d", (lf.flags & MFP_FLAG_GROUNDED) ? 1 : 0, (lf.flags & MFP_FLAG_PLANTED) ? 1 : 0);
        p = put_fixed(p, cf.pelvis_offset.y);
        if (lf.sole_measured) p += sprintf(p, ",%.6f,%.6f", lf.sole_sink, lf.sole_gap);
        else p += sprintf(p, ",,");
        p += sprintf(p, ",%.6f,%d,%.6f", lf.pop, lf.stretched ? 1 : 0, lf.skate);
        p += sprintf(p, ",%d\n", (int)lf.flags);
        ok = fwrite(row, 1, (size_t)(p - row), file) == (size_t)(p - row);
      }
    }
  }
  return close_output(file, ok, path, error);
}

}  // namespace sim
