/* mfp-replay: checks this build of the library against golden traces
   (tools/trace/TRACE_FORMAT.md). It uses only the C ABI: the recorded hits
   come back through the raycast callback, and every frame's output and state
   hashes must equal the recorded ones. With --two-phase every step goes
   through mfp_step_begin / mfp_step_end instead (on a context without a
   callback), and must give the same: a recorded callback failure becomes
   mfp_step_cancel, which must leave the same state as the failing step did.

     mfp-replay [--two-phase] TRACE...            exit 0 when every trace matches
     mfp-replay [--two-phase] --corrupt TRACE...  exit 0 when every corrupted copy is caught */
#include <stdio.h>

#include "trace_io.h"

#define MAX_CHARACTERS 64
#define MAX_RAYS (MAX_CHARACTERS * MFP_LIMB_COUNT * 6)

static int g_two_phase; /* --two-phase */

typedef struct replay {
    const char *name;
    trace_in in;
    int frame;
    /* The callback record being replayed. */
    int32_t result;
    uint32_t ray_count;
    uint64_t rays_hash;
    int called;
    int failed; /* set by the callback */
    char why[256];
} replay;

static int fail(replay *r, const char *why, int character) {
    if (!r->failed) snprintf(r->why, sizeof r->why, "frame %d, character %d: %s", r->frame, character, why);
    r->failed = 1;
    return 0;
}

static int32_t replay_callback(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    replay *r = (replay *)user;
    r->called++;
    if ((uint32_t)count != r->ray_count) return fail(r, "the library cast a different number of rays", -1), 1;
    if (trace_rays_hash(rays, count) != r->rays_hash) return fail(r, "the library cast different rays", -1), 1;
    for (int32_t i = 0; i < count; ++i)
        if (!trace_get_hit(&r->in, &rays[i], &hits[i])) return fail(r, "bad hit record", -1), 1;
    return r->result;
}

/* Reads the next callback record's head; its hits are read by the callback. */
static void read_record(replay *r) {
    r->result = trace_get_i32(&r->in);
    r->ray_count = trace_get_u32(&r->in);
    r->rays_hash = trace_get_u64(&r->in);
    r->called = 0;
}

/* A step of chars[0..count) through the two-phase API: the recorded hits as the engine's answer,
   and a recorded callback failure as the engine giving up (mfp_step_cancel). */
static mfp_status step_in_two_phases(replay *r, mfp_context *ctx, mfp_character **chars,
                                     const mfp_frame_input *inputs, mfp_frame_output *outputs, int32_t count) {
    static mfp_ray rays[MAX_RAYS];
    static mfp_hit hits[MAX_RAYS];
    int32_t ray_count = 0;
    mfp_status s = mfp_step_begin(ctx, chars, inputs, count, rays, MAX_RAYS, &ray_count);
    if (s != MFP_OK) return s;
    if (ray_count > 0) {
        memset(hits, 0, sizeof *hits * (size_t)ray_count);
        if (replay_callback(rays, hits, ray_count, r) != 0) {
            mfp_step_cancel(ctx);
            return MFP_ERR_CALLBACK;
        }
    }
    return mfp_step_end(ctx, hits, ray_count, outputs);
}

static mfp_status step_many(replay *r, mfp_context *ctx, mfp_character **chars, const mfp_frame_input *inputs,
                            mfp_frame_output *outputs, int32_t count) {
    if (g_two_phase) return step_in_two_phases(r, ctx, chars, inputs, outputs, count);
    return mfp_step_many(ctx, chars, inputs, outputs, count);
}

static mfp_status step_one(replay *r, mfp_context *ctx, mfp_character *ch, const mfp_frame_input *in,
                           mfp_frame_output *out) {
    if (g_two_phase) return step_in_two_phases(r, ctx, &ch, in, out, 1);
    return mfp_step(ch, in, out);
}

static int check_step(replay *r, mfp_status got, int character) {
    mfp_status want = trace_get_i32(&r->in);
    if (r->failed) return 0;
    if (r->called != (r->ray_count > 0)) return fail(r, "the raycast callback was not called as recorded", character);
    if (got != want) {
        char why[128];
        snprintf(why, sizeof why, "step returned %s, recorded %s", mfp_status_name(got), mfp_status_name(want));
        return fail(r, why, character);
    }
    return 1;
}

static int apply_call(replay *r, mfp_character **chars, uint32_t count, uint8_t (*slots)[MFP_STATE_MAX_SIZE],
                      size_t *slot_sizes) {
    trace_call call;
    if (!trace_get_call(&r->in, &call)) return fail(r, "unknown call", (int)call.character);
    if (call.character >= count) return fail(r, "a call names no character", (int)call.character);
    const uint32_t c = call.character;
    if (trace_apply_call(&call, chars[c], slots[c], &slot_sizes[c]) != MFP_OK)
        return fail(r, "a recorded run-time call failed", (int)c);
    return 1;
}

static int run(replay *r, uint32_t *frames_out) {
    trace_in *in = &r->in;
    if (!trace_strip_checksum(in)) return fail(r, "too short, or file checksum mismatch", -1);
    uint32_t version, count, frames;
    const char *refused = trace_get_header(in, &version, &count, &frames);
    if (refused) return fail(r, refused, -1);
    if (count == 0 || count > MAX_CHARACTERS) return fail(r, "bad character count", -1);

    mfp_context_def cdef;
    mfp_context_def_default(&cdef);
    /* Two phases: a context with no callback, which can step no other way. */
    cdef.raycast = g_two_phase ? NULL : replay_callback;
    cdef.raycast_user = r;
    mfp_context *ctx = NULL;
    if (mfp_context_create(&cdef, &ctx) != MFP_OK) return fail(r, "context_create failed", -1);
    static mfp_character *chars[MAX_CHARACTERS];
    static uint32_t limbs[MAX_CHARACTERS];
    static mfp_frame_input inputs[MAX_CHARACTERS];
    static mfp_frame_output outputs[MAX_CHARACTERS];
    static uint8_t slots[MAX_CHARACTERS][MFP_STATE_MAX_SIZE];
    static size_t slot_sizes[MAX_CHARACTERS];
    for (uint32_t i = 0; i < count; ++i) {
        trace_character c;
        if (!trace_get_character(in, &c)) return fail(r, "bad character record", (int)i);
        limbs[i] = c.limbs_present;
        const mfp_character_def def = trace_character_def(&c);
        if (mfp_character_create(ctx, &def, &chars[i]) != MFP_OK) return fail(r, "character_create failed", (int)i);
    }

    for (r->frame = 0; (uint32_t)r->frame < frames && !r->failed && !in->failed; ++r->frame) {
        const uint32_t mode = trace_get_u8(in), calls = trace_get_u16(in);
        for (uint32_t c = 0; c < calls && !r->failed; ++c) apply_call(r, chars, count, slots, slot_sizes);
        for (uint32_t i = 0; i < count; ++i) {
            trace_get_frame_input(in, &inputs[i], limbs[i]);
            memset(&outputs[i], 0, sizeof outputs[i]);
            outputs[i].struct_size = sizeof outputs[i];
        }
        if (mode == TRACE_STEP_MANY) {
            read_record(r);
            check_step(r, step_many(r, ctx, chars, inputs, outputs, (int32_t)count), -1);
        } else {
            for (uint32_t i = 0; i < count && !r->failed; ++i) {
                read_record(r);
                check_step(r, step_one(r, ctx, chars[i], &inputs[i], &outputs[i]), (int)i);
            }
        }
        for (uint32_t i = 0; i < count && !r->failed; ++i) {
            uint64_t want_output = trace_get_u64(in), want_state = trace_get_u64(in), state = 0;
            mfp_state_hash(chars[i], &state);
            if (trace_output_hash(&outputs[i]) != want_output) fail(r, "output hash differs", (int)i);
            else if (state != want_state) fail(r, "state hash differs", (int)i);
        }
    }
    mfp_context_destroy(ctx);
    if (r->failed) return 0;
    if (in->failed || in->pos != in->size) return fail(r, "malformed trace", -1);
    *frames_out = frames;
    return 1;
}

static uint8_t *read_file(const char *path, size_t *size) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 20, got;
    uint8_t *data = (uint8_t *)malloc(cap);
    *size = 0;
    while (data && (got = fread(data + *size, 1, cap - *size, f)) > 0) {
        *size += got;
        if (*size == cap) data = (uint8_t *)realloc(data, cap *= 2);
    }
    fclose(f);
    return data;
}

static int replay_bytes(const char *name, const uint8_t *data, size_t size, uint32_t *frames, char *why) {
    replay r;
    memset(&r, 0, sizeof r);
    r.name = name;
    r.in.data = data, r.in.size = size;
    int ok = run(&r, frames);
    if (!ok && why) strcpy(why, r.why);
    return ok;
}

static int replay_file(const char *path, uint32_t *frames) {
    size_t size;
    uint8_t *data = read_file(path, &size);
    if (!data) return printf("FAIL %s: cannot read\n", path), 0;
    char why[256];
    int ok = replay_bytes(path, data, size, frames, why);
    if (ok) printf("ok   %s: %u frames\n", path, *frames);
    else printf("FAIL %s: %s\n", path, why);
    free(data);
    return ok;
}

/* The replayer must be able to fail: a wrong magic, a wrong expected output
   hash and a wrong expected state hash (those of the last character in the
   last frame, just before the trailer) must each be caught, with the file's
   checksum re-sealed so only the replay itself can notice. (A flip elsewhere
   may be legitimately invisible: a hip position when nothing uses it.) */
static int corrupt_file(const char *path) {
    size_t size;
    uint8_t *data = read_file(path, &size);
    if (!data || size < 64) return printf("FAIL %s: cannot read\n", path), 0;
    const size_t at[3] = {0, size - 8 - 16, size - 8 - 1};
    static const char *const what[3] = {"magic", "expected output hash", "expected state hash"};
    int caught = 0;
    for (int k = 0; k < 3; ++k) {
        data[at[k]] ^= 0x10;
        uint64_t sum = XXH64(data, size - 8, 0);
        for (int i = 0; i < 8; ++i) data[size - 8 + i] = (uint8_t)(sum >> (8 * i));
        uint32_t frames = 0;
        char why[256];
        if (!replay_bytes(path, data, size, &frames, why)) caught++;
        else printf("MISSED %s: a wrong %s replayed clean\n", path, what[k]);
        data[at[k]] ^= 0x10;
    }
    free(data);
    printf("%s %s: %d of 3 corruptions caught\n", caught == 3 ? "ok  " : "FAIL", path, caught);
    return caught == 3;
}

int main(int argc, char **argv) {
    if (argc >= 2 && strcmp(argv[1], "--two-phase") == 0) {
        g_two_phase = 1;
        argv++, argc--;
    }
    if (argc >= 3 && strcmp(argv[1], "--corrupt") == 0) {
        int ok = 1;
        for (int i = 2; i < argc; ++i) ok &= corrupt_file(argv[i]);
        return ok ? 0 : 1;
    }
    if (argc < 2) {
        fprintf(stderr, "usage: mfp-replay [--two-phase] TRACE...  |  mfp-replay [--two-phase] --corrupt TRACE...\n");
        return 2;
    }
    int failed = 0;
    unsigned long total = 0;
    for (int i = 1; i < argc; ++i) {
        uint32_t frames = 0;
        if (!replay_file(argv[i], &frames)) failed++;
        total += frames;
    }
    printf("%d of %d traces match (%lu frames)%s\n", argc - 1 - failed, argc - 1, total,
           g_two_phase ? " in two phases" : "");
    return failed ? 1 : 0;
}
