// oracle::Character: mfp's algorithm (docs/DESIGN.md, "The algorithm"), step for step as the
// fixed-point library runs it, in floating point. Character<double> is the
// accuracy reference; Character<float> is what a user's float code would be.
// A value type: copying it saves its whole state (rollback).
#pragma once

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

    // The pelvis considers the feet (not the hands) placed at all.
    PelvisLeg<T> legs[2];
    int legs_count = 0;
    for (int id = 0; id < 2; ++id)
      if (present_[id] && out->limbs[id].ik_weight != T(0))
        legs[legs_count++] = PelvisLeg<T>{in.limbs[id].hip, out->limbs[id].ik_position, config_[id].up};
    const Vec3<T> target = pelvis_.adjust_vertically ? pelvis_target(pelvis_, legs, legs_count) : Vec3<T>(0);
    pelvis_offset_ = pelvis_approach(pelvis_, pelvis_offset_, target, in.dt);
    out->pelvis_offset = pelvis_offset_;

    // Legs last: the feet's hips move with the pelvis, the hands' shoulders do not.
    for (int id = 0; id < kLimbCount; ++id)
      if (present_[id] && config_[id].solve_leg)
        solve_leg(config_[id].leg_soften, in.limbs[id], id < 2 ? pelvis_offset_ : Vec3<T>(0), &out->limbs[id]);
  }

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
  bool present_[kLimbCount] = {};
  LimbConfig<T> config_[kLimbCount] = {};
  LimbState<T> state_[kLimbCount];
  // Step scratch, kept here so a step allocates nothing.
  LimbScratch<T> scratch_[kLimbCount];
  Ray<T> rays_[kMaxRays];
  Hit<T> hits_[kMaxRays];
};

}  // namespace oracle
