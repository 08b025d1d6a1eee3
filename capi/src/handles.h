// What the opaque handles of mfp.h are.
#pragma once

#include "mfp.h"

#include "allocator.h"
#include "character.h"

struct mfp_batch_slot;  // batch.h

struct mfp_context {
  mfp::core::Allocator allocator;
  mfp_raycast_fn raycast;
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
};

struct mfp_character {
  mfp_context *context;
  mfp_character *prev, *next;
  int32_t in_batch;  // set only while mfp_step_many checks for duplicates
  mfp::core::Character core;  // its limbs and debug rays in storage
  // The storage starts right after the handle, in the same allocation (block_size bytes in
  // all); a state or definition that needs more moves it to an allocation of its own.
  size_t block_size;
  void *storage;
  size_t storage_size;
};
