// Fuzz target: the state loader. Arbitrary bytes never crash it and, unless they are a valid
// state, change nothing (MFP_ERR_BAD_STATE). Half the inputs start from a valid state and edit it
// with the checksum re-sealed, so the fuzzer reaches the field checks behind the checksum. A state
// that loads saves back to the very same bytes, and loads into a second character with the same
// hash.
#include <cstring>
#include <vector>

#include "fuzzed_inputs.h"
#include "output_checks.h"

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace {

int32_t flat_ground(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *) {
    for (int32_t i = 0; i < count; ++i) {  // the plane y = 0, seen from above
        hits[i] = mfp_hit{};
        if (rays[i].direction.y >= 0 || rays[i].origin.y < 0) continue;
        const int64_t distance = (int64_t(rays[i].origin.y) << 16) / -rays[i].direction.y;
        if (distance > rays[i].max_distance) continue;
        hits[i].hit = 1;
        hits[i].distance = mfp_fixed(distance);
        hits[i].point = fuzz::along(rays[i], hits[i].distance);
        hits[i].normal = {0, MFP_FIXED_ONE, 0};
    }
    return 0;
}

struct World {
    mfp_context *context = nullptr;
    mfp_character *a = nullptr, *b = nullptr;
    explicit World(FuzzedDataProvider &d) {
        mfp_context_def def;
        mfp_context_def_default(&def);
        def.raycast = flat_ground;
        mfp_context_create(&def, &context);
        mfp_limb_def limbs[MFP_LIMB_COUNT];
        for (int i = 0; i < MFP_LIMB_COUNT; ++i) mfp_limb_def_default(&limbs[i], i);
        mfp_character_def cdef;
        mfp_character_def_default(&cdef);
        cdef.limb_count = d.ConsumeIntegralInRange<int32_t>(1, MFP_LIMB_COUNT);
        cdef.limbs = limbs;
        mfp_character_create(context, &cdef, &a);
        mfp_character_create(context, &cdef, &b);
    }
    ~World() { mfp_context_destroy(context); }
};

uint64_t hash_of(const mfp_character *ch) {
    uint64_t h = 0;
    mfp_state_hash(ch, &h);
    return h;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *bytes, size_t size) {
    FuzzedDataProvider d(bytes, size);
    World world(d);
    if (!world.a || !world.b) fuzz::violation("setup failed", 0);
    std::vector<uint8_t> state;
    if (d.ConsumeBool()) {
        // A valid state after a few steps on flat ground, then edited and re-sealed.
        const int frames = d.ConsumeIntegralInRange<int>(0, 20);
        for (int f = 0; f < frames; ++f) {
            mfp_frame_input in;
            fuzz::frame_input(d, &in);
            mfp_frame_output out;
            std::memset(&out, 0, sizeof out);
            out.struct_size = sizeof out;
            mfp_step(world.a, &in, &out);
        }
        state.resize(MFP_STATE_MAX_SIZE);
        size_t written = 0;
        if (mfp_save_state(world.a, state.data(), state.size(), &written) != MFP_OK) fuzz::violation("save failed", 0);
        state.resize(written);
        const int edits = d.ConsumeIntegralInRange<int>(0, 8);
        for (int e = 0; e < edits && written > 8; ++e)
            state[d.ConsumeIntegralInRange<size_t>(0, written - 9)] = d.ConsumeIntegral<uint8_t>();
        if (d.ConsumeBool()) state.resize(d.ConsumeIntegralInRange<size_t>(0, written + 8));
        if (state.size() >= 8) {
            const uint64_t sum = XXH64(state.data(), state.size() - 8, 0);
            for (int i = 0; i < 8; ++i) state[state.size() - 8 + i] = uint8_t(sum >> (8 * i));
        }
    } else {
        state = d.ConsumeRemainingBytes<uint8_t>();
    }

    const uint64_t before = hash_of(world.b);
    const mfp_status status = mfp_load_state(world.b, state.data(), state.size());
    if (status != MFP_OK) {
        if (status != MFP_ERR_BAD_STATE && !(status == MFP_ERR_NULL && state.empty()))
            fuzz::violation("the loader gave an unexpected status", status);
        if (hash_of(world.b) != before) fuzz::violation("a rejected state changed the character", status);
        return 0;
    }
    // Accepted: the bytes are canonical, and a second character loads the same state.
    std::vector<uint8_t> again(MFP_STATE_MAX_SIZE);
    size_t written = 0;
    if (mfp_save_state(world.b, again.data(), again.size(), &written) != MFP_OK) fuzz::violation("re-save failed", 0);
    again.resize(written);
    if (again != state) fuzz::violation("a loaded state did not save back to the same bytes", 0);
    if (mfp_load_state(world.a, state.data(), state.size()) != MFP_OK || hash_of(world.a) != hash_of(world.b))
        fuzz::violation("the same state loaded differently", 0);
    return 0;
}
