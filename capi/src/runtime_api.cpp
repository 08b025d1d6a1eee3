// The original component's run-time functions: activation, layer mask, the
// plant blend weight, and re-tuning limbs and the pelvis.
#include "boundary.h"
#include "character_storage.h"
#include "defs.h"
#include "export.h"
#include "handles.h"
#include "struct_size.h"

using namespace mfp::core;

namespace {

// MFP_OK when ch has limb.
mfp_status find_limb(const mfp_character *ch, int32_t limb) {
  if (!ch) return MFP_ERR_NULL;
  if (!is_limb_id(limb)) return MFP_ERR_INVALID_ARG;
  if (!ch->core.present(limb)) return MFP_ERR_NO_LIMB;
  return MFP_OK;
}

// MFP_OK when ch has limb and may change (no open step holds it).
mfp_status find_limb_to_change(const mfp_character *ch, int32_t limb) {
  mfp_status s = check_changeable(ch);
  return s != MFP_OK ? s : find_limb(ch, limb);
}

mfp_status start_plant_ramp(mfp_character *ch, int32_t limb, fx target, fx blend_speed) {
  mfp_status s = find_limb_to_change(ch, limb);
  if (s != MFP_OK) return s;
  if (blend_speed < 0) return MFP_ERR_RANGE;
  LimbState &st = ch->core.state(limb);
  st.plant_blend_target = target;
  st.plant_blend_speed = blend_speed;
  return MFP_OK;
}

}  // namespace

MFP_EXPORT mfp_status mfp_set_limb_active(mfp_character *ch, int32_t limb, int32_t active) {
  mfp_status s = find_limb_to_change(ch, limb);
  if (s != MFP_OK) return s;
  if (!is_flag(active)) return MFP_ERR_INVALID_ARG;
  ch->core.state(limb).active = active != 0;
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_is_limb_active(const mfp_character *ch, int32_t limb, int32_t *out) {
  mfp_status s = find_limb(ch, limb);
  if (s != MFP_OK) return s;
  if (!out) return MFP_ERR_NULL;
  *out = ch->core.state(limb).active ? 1 : 0;
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_set_layer_mask(mfp_character *ch, uint32_t mask) {
  mfp_status s = check_changeable(ch);
  if (s != MFP_OK) return s;
  ch->core.layer_mask = mask;
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_get_layer_mask(const mfp_character *ch, uint32_t *out) {
  if (!ch || !out) return MFP_ERR_NULL;
  *out = ch->core.layer_mask;
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_enable_plant(mfp_character *ch, int32_t limb, mfp_fixed blend_speed) {
  return start_plant_ramp(ch, limb, kOne, blend_speed);
}

MFP_EXPORT mfp_status mfp_disable_plant(mfp_character *ch, int32_t limb, mfp_fixed blend_speed) {
  return start_plant_ramp(ch, limb, 0, blend_speed);
}

MFP_EXPORT mfp_status mfp_set_plant_blend_weight(mfp_character *ch, int32_t limb, mfp_fixed weight) {
  mfp_status s = find_limb_to_change(ch, limb);
  if (s != MFP_OK) return s;
  if (!in_range(weight, 0, kOne)) return MFP_ERR_RANGE;
  LimbState &st = ch->core.state(limb);
  st.plant_blend_weight = weight;
  st.plant_blend_target = weight;
  st.plant_blend_speed = 0;
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_get_plant_blend_weight(const mfp_character *ch, int32_t limb, mfp_fixed *out) {
  mfp_status s = find_limb(ch, limb);
  if (s != MFP_OK) return s;
  if (!out) return MFP_ERR_NULL;
  *out = ch->core.state(limb).plant_blend_weight;
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_set_limb_def(mfp_character *ch, const mfp_limb_def *def) {
  mfp_status s = check_changeable(ch);
  if (s != MFP_OK) return s;
  mfp_limb_def full;
  s = check_limb_def(def, &full);
  if (s != MFP_OK) return s;
  s = find_limb(ch, full.limb);
  if (s != MFP_OK) return s;
  // Only the definition changes: weights, the held target and activation stay.
  const LimbConfig config = make_limb_config(to_core(full));
  if (config.settings.debug_rays && ch->core.debug_ray_capacity == 0) {
    // The first limb to draw debug rays: the character needs room for them (it had none to keep).
    CharacterImage image = image_of(ch->core);
    image.limbs[full.limb].config = config;
    return replace_character(ch, image) ? MFP_OK : MFP_ERR_NO_MEMORY;
  }
  ch->core.config(full.limb) = config;
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_get_limb_def(const mfp_character *ch, int32_t limb, mfp_limb_def *out) {
  mfp_status s = find_limb(ch, limb);
  if (s != MFP_OK) return s;
  if (!out) return MFP_ERR_NULL;
  if (!is_struct_size<mfp_limb_def>(out->struct_size)) return MFP_ERR_STRUCT_SIZE;
  write_prefix(to_c(ch->core.config(limb).settings), out);
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_set_pelvis_def(mfp_character *ch, const mfp_pelvis_def *def) {
  mfp_status s = check_changeable(ch);
  if (s != MFP_OK) return s;
  mfp_pelvis_def full;
  s = check_pelvis_def(def, &full);
  if (s != MFP_OK) return s;
  set_pelvis(&ch->core, to_core(full));
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_get_pelvis_def(const mfp_character *ch, mfp_pelvis_def *out) {
  if (!ch || !out) return MFP_ERR_NULL;
  if (!is_struct_size<mfp_pelvis_def>(out->struct_size)) return MFP_ERR_STRUCT_SIZE;
  write_prefix(to_c(ch->core.pelvis), out);
  return MFP_OK;
}
