/* A caller built against the real capi/include/mfp.h (caller_2_0.c), linked with a library
   whose structs are longer: what it offers test_growth.c, which is built against the generated
   future header. Only types both headers lay out alike cross this interface (opaque handles,
   statuses, bytes). Every struct (or array of structs) the 2.0 caller hands the library is a
   heap block of exactly its 2.0 size (AddressSanitizer, in the native build, sees a read past
   it) or one followed by poison bytes (a library that read them, or strided an array by its own
   sizeof, would give other results); every one the library writes is followed by guard bytes. */
#ifndef MFP_GROWTH_CALLER_2_0_H
#define MFP_GROWTH_CALLER_2_0_H

#include <stddef.h>
#include <stdint.h>

#include "mfp.h"

/* Returned instead of a status when the library wrote past a 2.0 struct_size. */
#define GUARD_WRITTEN 1000
/* Returned instead of MFP_OK when a struct_size the caller wrote was changed by the library. */
#define SIZE_REWRITTEN 1001

/* The six structs with struct_size, in this order. */
enum grown { G_CONTEXT_DEF, G_LIMB_DEF, G_PELVIS_DEF, G_CHARACTER_DEF, G_FRAME_INPUT, G_FRAME_OUTPUT, G_COUNT };

/* sizeof each of them as the 2.0 caller sees it. */
void caller_2_0_sizes(uint32_t sizes[G_COUNT]);

/* How each input the 2.0 caller hands over is laid out: exactly its size, or its size and then
   poison bytes (0xFF). */
enum layout { EXACT, POISONED };

typedef struct caller_2_0 caller_2_0;
/* A context over the ground (mfp_ground_raycast) and the scene's characters, every definition a
   2.0 struct. NULL if any creation failed; *status says which status. */
caller_2_0 *caller_2_0_open(mfp_ground *ground, enum layout layout, mfp_status *status);
void caller_2_0_close(caller_2_0 *c);
mfp_character *caller_2_0_character(const caller_2_0 *c, int i);

/* The ways to step a frame of every character. */
enum path { BY_STEP, BY_STEP_MANY, IN_TWO_PHASES, PATH_COUNT };
/* Frame `frame` of the scene, every character along `path`, with 2.0 inputs and outputs; copies
   the outputs' bytes to outputs (character i's at i * MFP_SIZE_2_0_FRAME_OUTPUT). Returns the
   first failing status, GUARD_WRITTEN or SIZE_REWRITTEN. */
mfp_status caller_2_0_step(caller_2_0 *c, int frame, enum path path, enum layout layout, unsigned char *outputs);
/* The scene's re-tuning (scene_retuned_limb, scene_retuned_pelvis), through 2.0 structs. */
mfp_status caller_2_0_retune(caller_2_0 *c, enum layout layout);
/* Character i's definition of limb id `limb` and its pelvis definition read into 2.0 structs
   (their bytes copied out), each then set back as read. */
mfp_status caller_2_0_read_back(caller_2_0 *c, int i, int32_t limb, unsigned char *limb_def, unsigned char *pelvis_def);

/* The *_default functions on 2.0 structs followed by guard bytes: a bit (1 << G_*) for each one
   that wrote past the struct. */
unsigned caller_2_0_defaults_written_past(void);

#endif
