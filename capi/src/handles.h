// What the opaque handles of mfp.h are.
#pragma once

#include "mfp.h"

#include "allocator.h"
#include "character.h"

struct mfp_context {
  mfp::Allocator allocator;
  mfp_raycast_fn raycast;
  void *raycast_user;
  mfp_character *characters;  // every live character, so destroy can free them
};

struct mfp_character {
  mfp_context *context;
  mfp_character *prev, *next;
  mfp::Character core;
};
