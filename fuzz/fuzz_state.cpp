// Fuzz target: the state loader. Arbitrary bytes never crash it and, unless they are a valid
// state, change nothing (MFP_ERR_BAD_STATE). Most inputs start from a valid state (a character
// stepped on a slope, its pelvis fuzzed, often standing so that its body turns) and edit it with the checksum
// re-sealed, so the fuzzer reaches the field checks behind the checksum: either any bytes, or one
// of the 2.0 fields that capi/STATE_FORMAT.md places in the character part (the pelvis's
// max_offset, damp_time, align_body, align_speed and align_limit, and the body rotation) set to
// a value whose verdict the documented ranges give, which the loader must then reach. A state
// that loads saves back to the very same bytes, loads into a second character with the same
// hash, and steps on to an output within its limits.
#include <cmath>
#include <cstring>
#include <vector>

#include "fuzzed_inputs.h"
#include "output_checks.h"

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace {

// The plane through the origin with the unit normal kSlope (a 16 degree slope), seen from above.
const double kSlope[3] = {0, 0.96, -0.28};
int32_t sloped_ground(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *) {
    for (int32_t i = 0; i < count; ++i) {
        hits[i] = mfp_hit{};
        const mfp_ray &r = rays[i];
        const double o = (r.origin.y * kSlope[1] + r.origin.z * kSlope[2]) / MFP_FIXED_ONE;
        const double toward = -(r.direction.y * kSlope[1] + r.direction.z * kSlope[2]) / MFP_FIXED_ONE;
        if (o < 0 || toward <= 0) continue;
        const double distance = o / toward;
        if (distance * MFP_FIXED_ONE > r.max_distance) continue;
        hits[i].hit = 1;
        hits[i].distance = mfp_fixed(distance * MFP_FIXED_ONE);
        hits[i].point = fuzz::along(r, hits[i].distance);
        hits[i].normal = {0, mfp_fixed(kSlope[1] * MFP_FIXED_ONE), mfp_fixed(kSlope[2] * MFP_FIXED_ONE)};
    }
    return 0;
}

struct World {
    mfp_context *context = nullptr;
    mfp_character *a = nullptr, *b = nullptr;
    explicit World(FuzzedDataProvider &d) {
        mfp_context_def def;
        mfp_context_def_default(&def);
        def.raycast = sloped_ground;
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

// capi/STATE_FORMAT.md: offsets in the payload, which starts after the 12-byte header.
const size_t kHeader = 12;
const size_t kLimbMask = 63;  // u8: bit i for limb id i
enum Kind { kFlag, kFixed, kQuat };
struct StateField {
    size_t offset;
    Kind kind;
    int64_t lo, hi;  // the values the loader accepts (mfp_pelvis_def's ranges)
};
const StateField kFields[] = {
    {18, kFixed, 0, int64_t(MFP_MAX_LENGTH) << 16},  // pelvis max_offset
    {22, kFixed, 0, int64_t(MFP_MAX_LENGTH) << 16},  // pelvis damp_time
    {26, kFlag, 0, 1},                               // pelvis align_body
    {27, kFixed, 0, int64_t(3600) << 16},            // pelvis align_speed
    {31, kFixed, 0, int64_t(90) << 16},              // pelvis align_limit
    {47, kQuat, 0, 0},                               // body rotation
};

void put_u32(std::vector<uint8_t> &state, size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) state[at + i] = uint8_t(v >> (8 * i));
}

// Writes a value into one of kFields; returns 1 when the loader must accept the state, 0 when
// it must refuse it, -1 when the ranges do not say (a rotation near the 10% bound).
int edit_field(FuzzedDataProvider &d, std::vector<uint8_t> &state) {
    const StateField &f = kFields[d.ConsumeIntegralInRange<size_t>(0, sizeof kFields / sizeof kFields[0] - 1)];
    const size_t at = kHeader + f.offset;
    if (f.kind == kFlag) {
        const uint8_t v = d.ConsumeBool() ? d.ConsumeIntegralInRange<uint8_t>(0, 2) : d.ConsumeIntegral<uint8_t>();
        state[at] = v;
        return v <= 1;
    }
    if (f.kind == kFixed) {
        // An end of the range, a raw unit either side of it, or anything.
        const int64_t end = d.ConsumeBool() ? f.lo : f.hi;
        const int64_t v = d.ConsumeBool() ? end + d.ConsumeIntegralInRange<int64_t>(-1, 1) : d.ConsumeIntegral<int32_t>();
        put_u32(state, at, uint32_t(int32_t(v)));
        return v >= f.lo && v <= f.hi;
    }
    // A rotation about a fuzzed axis, scaled to a length: unit, within 5% (accepted), 50% off
    // (refused), zero (refused), or four raw components (no verdict).
    static const double kLengths[] = {1.0, 0.95, 1.05, 0.5, 1.5, 0.0};
    const int pick = d.ConsumeIntegralInRange<int>(0, 6);
    mfp_fixed q[4];
    if (pick == 6) {
        for (mfp_fixed &c : q) c = d.ConsumeIntegral<int32_t>();
    } else {
        const double half = fuzz::fixed_in(d, 0, 3.1) / double(MFP_FIXED_ONE) / 2;
        double axis[3] = {fuzz::fixed_in(d, -1, 1) / 65536.0, fuzz::fixed_in(d, -1, 1) / 65536.0, 1};
        const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        const double s = kLengths[pick] * std::sin(half) / n * MFP_FIXED_ONE;
        q[0] = mfp_fixed(axis[0] * s), q[1] = mfp_fixed(axis[1] * s), q[2] = mfp_fixed(axis[2] * s);
        q[3] = mfp_fixed(kLengths[pick] * std::cos(half) * MFP_FIXED_ONE);
    }
    for (int i = 0; i < 4; ++i) put_u32(state, at + 4 * i, uint32_t(q[i]));
    return pick == 6 ? -1 : pick < 3;
}

// A valid state of world.a after a few steps with a fuzzed pelvis; empty if none could be made.
std::vector<uint8_t> stepped_state(FuzzedDataProvider &d, World &world) {
    mfp_pelvis_def pelvis;
    fuzz::pelvis_def(d, &pelvis);
    mfp_set_pelvis_def(world.a, &pelvis);  // refused when out of range: the defaults stay
    const int frames = d.ConsumeIntegralInRange<int>(0, 20);
    const bool stands = d.ConsumeBool();  // on four limbs over the slope: the body turns
    for (int f = 0; f < frames; ++f) {
        mfp_frame_input in;
        if (stands) fuzz::stance_input(d, &in, mfp_vec3{0, MFP_FIXED_ONE, 0});
        else fuzz::frame_input(d, &in);
        mfp_frame_output out;
        std::memset(&out, 0, sizeof out);
        out.struct_size = sizeof out;
        mfp_step(world.a, &in, &out);
    }
    std::vector<uint8_t> state(MFP_STATE_MAX_SIZE);
    size_t written = 0;
    if (mfp_save_state(world.a, state.data(), state.size(), &written) != MFP_OK) fuzz::violation("save failed", 0);
    state.resize(written);
    return state;
}

void reseal(std::vector<uint8_t> &state) {
    if (state.size() < 8) return;
    const uint64_t sum = XXH64(state.data(), state.size() - 8, 0);
    for (int i = 0; i < 8; ++i) state[state.size() - 8 + i] = uint8_t(sum >> (8 * i));
}

// A loaded character steps on: its body within align_limit, and, when the state is a sound one
// (sound: a saved state, or one with a 2.0 field changed within its range), its whole output in
// range. (The loader takes any contact normal and held rotation within the documented ranges, so
// other edits may step on to a contact normal or a rotation that is not unit.)
void steps_on(FuzzedDataProvider &d, mfp_character *ch, uint32_t limbs, bool sound) {
    mfp_frame_input in;
    if (d.ConsumeBool()) fuzz::frame_input(d, &in);
    else fuzz::stance_input(d, &in, mfp_vec3{0, MFP_FIXED_ONE, 0});  // also when the bytes ran out
    mfp_frame_output out;
    std::memset(&out, 0, sizeof out);
    out.struct_size = sizeof out;
    if (mfp_step(ch, &in, &out) != MFP_OK) return;
    if (sound) fuzz::check_output(out, limbs);
    fuzz::check_body_rotation(out.body_rotation, ch);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *bytes, size_t size) {
    FuzzedDataProvider d(bytes, size);
    World world(d);
    if (!world.a || !world.b) fuzz::violation("setup failed", 0);
    std::vector<uint8_t> state;
    int verdict = -1;  // 1: the loader must accept, 0: refuse, -1: not known
    const int mode = d.ConsumeIntegralInRange<int>(0, 3);
    if (mode == 0) {
        state = d.ConsumeRemainingBytes<uint8_t>();
    } else {
        state = stepped_state(d, world);
        const size_t written = state.size();
        if (mode == 1) {
            verdict = edit_field(d, state);
        } else {
            const int edits = d.ConsumeIntegralInRange<int>(0, 8);
            for (int e = 0; e < edits && written > 8; ++e)
                state[d.ConsumeIntegralInRange<size_t>(0, written - 9)] = d.ConsumeIntegral<uint8_t>();
            if (d.ConsumeBool()) state.resize(d.ConsumeIntegralInRange<size_t>(0, written + 8));
            verdict = edits == 0 && state.size() == written ? 1 : -1;
        }
        reseal(state);
    }

    const uint64_t before = hash_of(world.b);
    const mfp_status status = mfp_load_state(world.b, state.data(), state.size());
    if (verdict == 1 && status != MFP_OK) fuzz::violation("a state within every documented range was refused", status);
    if (verdict == 0 && status == MFP_OK) fuzz::violation("a state with a field out of its range loaded", 0);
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
    steps_on(d, world.b, state[kHeader + kLimbMask], verdict == 1);
    return 0;
}
