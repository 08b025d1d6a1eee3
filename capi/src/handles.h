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
  // Step scratch for up to batch_capacity characters at once (batch.h): the
  // step path never allocates.
  int32_t batch_capacity;
  mfp_batch_slot *slots;
  mfp_ray *rays;
  mfp_hit *hits;
};

struct mfp_character {
  mfp_context *context;
  mfp_character *prev, *next;
  int32_t in_batch;  // set only while mfp_step_many checks for duplicates
  mfp::core::Character core;
};
