// oracle::Character: mfp's algorithm (docs/DESIGN.md, "The algorithm"; mfp.h's "Body
// alignment"), step for step as the fixed-point library runs it, in floating point.
// Character<double> is the accuracy reference; Character<float> is what a user's float code
// would be. A value type: copying it saves its whole state (rollback), the body rotation included.
#pragma once

#include "body_alignment.h"
#include "leg_solve.h"
#include "limb_step.h"
#include "pelvis.h"

namespace oracle {

/// One character of the oracle: its limbs' definitions and run-time state.
/// The same run-time calls as the C ABI, and step() as mfp_step, with the
/// raycast a template parameter (no std::function, no allocation per step).
template <class T>
class Character {
 public:
  /// From a validated C definition (the library accepted it).
  explicit Character(const mfp_character_def &def)
      : layer_mask_(def.layer_mask), pelvis_(make_pelvis_config<T>(def.pelvis)) {
    for (int i = 0; i < def.limb_count; ++i) {
      const int id = def.limbs[i].limb;
      present_[id] = true;
      config_[id] = make_limb_config<T>(def.limbs[i]);
      state_[id] = initial_limb_state<T>(config_[id].plant_foot);
    }
  }

  /// One step: calls raycast(const Ray<T> *rays, Hit<T> *hits, int count)
  /// exactly once when there are rays, then fills *out.
  template <class Raycast>
  void step(const Input<T> &in, Raycast &&raycast, Output<T> *out) {
    const Quat<T> root_rotation = glm::normalize(in.root_rotation);
    int count = 0;
    for (int id = 0; id < kLimbCount; ++id)
      if (present_[id])
        begin_limb(config_[id], state_[id], in.limbs[id], in, root_rotation, layer_mask_, &scratch_[id], rays_, &count);
    if (count > 0) {
      // As the C layer does: every hit starts as a miss, so one the raycast leaves unwritten is one.
      for (int i = 0; i < count; ++i) hits_[i] = miss<T>();
      raycast(static_cast<const Ray<T> *>(rays_), hits_, count);
    }

    *out = {};
    for (int id = 0; id < kLimbCount; ++id)
      if (present_[id])
        out->limbs[id] =
            finish_limb(config_[id], &state_[id], scratch_[id], in.limbs[id], root_rotation, in.dt, rays_, hits_);

    // The body turns to the ground under the grounded limbs (the identity without align_body).
    BodyContact<T> contacts[kLimbCount] = {};
    for (int id = 0; id < kLimbCount; ++id)
      if (present_[id])
        contacts[id] = {(out->limbs[id].flags & kFlagGrounded) != 0, out->limbs[id].contact_point, config_[id].up};
    bool rate_limited = false;
    body_ = pelvis_.align_body ? turn_body(pelvis_, body_, body_target(pelvis_, contacts), in.dt, &rate_limited)
                               : identity_rotation<T>();
    body_turn_steps_ = rate_limited ? body_turn_steps_ + 1 : 0;
    out->body_rotation = body_;

    // The pelvis considers the feet (not the hands) placed at all, their hips turned with the body.
    PelvisLeg<T> legs[2];
    int legs_count = 0;
    for (int id = 0; id < 2; ++id)
      if (present_[id] && out->limbs[id].ik_weight != T(0))
        legs[legs_count++] = PelvisLeg<T>{turn_about(body_, in.root_position, in.limbs[id].hip),
                                          out->limbs[id].ik_position, config_[id].up};
    const Vec3<T> target =
        pelvis_.adjust_vertically ? cap_offset(pelvis_, pelvis_target(pelvis_, legs, legs_count)) : Vec3<T>(0);
    pelvis_offset_ = cap_offset(pelvis_, pelvis_approach(pelvis_, pelvis_offset_, target, in.dt));
    out->pelvis_offset = pelvis_offset_;

    // Legs last, turned with the body: the feet's hips move with the pelvis, the hands' shoulders do not.
    for (int id = 0; id < kLimbCount; ++id)
      if (present_[id] && config_[id].solve_leg)
        solve_leg(config_[id].leg_soften, in.limbs[id],
                  LegCarry<T>{body_, in.root_position, id < 2 ? pelvis_offset_ : Vec3<T>(0)}, &out->limbs[id]);
  }

  /// How many steps in a row, up to the last, align_speed held the body short of its target (0:
  /// the last step reached it).
  int body_turn_steps() const { return body_turn_steps_; }

  /// mfp_set_limb_active (the limb must exist).
  void set_limb_active(int32_t limb, bool active) { state_[limb].active = active; }
  /// mfp_set_layer_mask.
  void set_layer_mask(uint32_t mask) { layer_mask_ = mask; }
  /// mfp_enable_plant: ramp the plant blend weight toward 1 at speed per second.
  void enable_plant(int32_t limb, T speed) { start_ramp(limb, T(1), speed); }
  /// mfp_disable_plant: ramp it toward 0.
  void disable_plant(int32_t limb, T speed) { start_ramp(limb, T(0), speed); }
  /// mfp_set_plant_blend_weight: set it at once, cancelling a ramp.
  void set_plant_blend_weight(int32_t limb, T weight) {
    LimbState<T> &st = state_[limb];
    st.plant_blend_weight = st.plant_blend_target = weight;
    st.plant_blend_speed = 0;
  }
  /// mfp_set_limb_def: a new definition, the run-time state kept.
  void set_limb_def(const mfp_limb_def &def) { config_[def.limb] = make_limb_config<T>(def); }
  /// mfp_set_pelvis_def.
  void set_pelvis_def(const mfp_pelvis_def &def) { pelvis_ = make_pelvis_config<T>(&def); }

 private:
  void start_ramp(int32_t limb, T target, T speed) {
    state_[limb].plant_blend_target = target;
    state_[limb].plant_blend_speed = speed;
  }

  uint32_t layer_mask_;
  PelvisConfig<T> pelvis_;
  Vec3<T> pelvis_offset_ = Vec3<T>(0);
  Quat<T> body_ = identity_rotation<T>();  // the body rotation, carried from step to step
  int body_turn_steps_ = 0;                // see body_turn_steps()
  bool present_[kLimbCount] = {};
  LimbConfig<T> config_[kLimbCount] = {};
  LimbState<T> state_[kLimbCount];
  // Step scratch, kept here so a step allocates nothing.
  LimbScratch<T> scratch_[kLimbCount];
  Ray<T> rays_[kMaxRays];
  Hit<T> hits_[kMaxRays];
};

}  // namespace oracle
