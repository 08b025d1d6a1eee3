// What the opaque handles of mfp.h are.
#pragma once

#include <atomic>

#include "mfp.h"

#include "allocator.h"
#include "character.h"

struct mfp_batch_slot;  // batch.h

struct mfp_context {
  mfp::core::Allocator allocator;
  mfp_raycast_fn raycast;  // may be NULL: the context then steps in two phases only
  void *raycast_user;
  mfp_character *characters;  // every live character, so destroy can free them
  int32_t character_count;
  int32_t ray_demand;  // the most rays its characters can cast in one step (6 per limb)
  // Step scratch for up to batch_capacity characters and ray_capacity rays at
  // once (batch.h): the step path never allocates.
  int32_t batch_capacity;
  int32_t ray_capacity;
  mfp_batch_slot *slots;
  mfp_ray *rays;
  mfp_hit *hits;
  mfp::core::CastRay *cast;  // the rays' geometry, kept for the hit checks
  int32_t pass_mark;  // the parallel step's last pass (parallel_batch.cpp: next_pass_mark)
  // A two-phase step (mfp_step_begin .. mfp_step_end): open, its characters in slots[0..count)
  // and their rays in cast[0..ray_count).
  int32_t step_open;
  int32_t open_character_count;
  int32_t open_ray_count;
};

// While a two-phase step is open, what would change, save, load or step its characters, or
// grow or step the context, gives MFP_ERR_IN_STEP (mfp.h: mfp_step_begin).
inline bool step_is_open(const mfp_context *ctx) { return ctx->step_open != 0; }

struct mfp_character {
  mfp_context *context;
  mfp_character *prev, *next;
  // Held by one item of a batch being checked for duplicates (batch_checks.h: claim_member);
  // atomic, as the parallel step checks its items on several threads.
  std::atomic<int32_t> in_batch;
  int32_t in_open_step;  // one of the characters of its context's open two-phase step
  mfp::core::Character core;  // its limbs and debug rays in storage
  // The storage starts right after the handle, in the same allocation (block_size bytes in
  // all); a state or definition that needs more moves it to an allocation of its own.
  size_t block_size;
  void *storage;
  size_t storage_size;
};

inline bool in_open_step(const mfp_character *ch) { return ch->in_open_step != 0; }

// What a call that changes, saves or loads ch checks first.
inline mfp_status check_changeable(const mfp_character *ch) {
  if (!ch) return MFP_ERR_NULL;
  return in_open_step(ch) ? MFP_ERR_IN_STEP : MFP_OK;
}
