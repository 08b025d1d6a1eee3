// The golden traces (tools/trace/TRACE_FORMAT.md) replayed through the C++ binding: mfp::Context
// with a lambda raycaster that feeds back the recorded hits, mfp::Character for every call, and
// mfp::Batch for the step_many frames. Every frame's output and state hash must be the recorded
// one, as with the C replayer; a step's recorded error must come back as the same mfp::Error.
//
// With --two-phase, every step goes through the two-phase API instead (Context::step_begin and
// Character::step_begin on a context without a raycaster, OpenStep::end with the recorded hits),
// and must give the same; a recorded callback failure becomes the engine giving up between the
// phases (the OpenStep destroyed unended, which cancels the step).
//
//   replay-cpp [--two-phase] TRACE...     exit 0 when every trace matches
// With --corrupt (after --two-phase, if any), each trace's last expected state hash is flipped
// (checksum re-sealed) and the replay must catch it.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include <mfp.hpp>

#include "trace_io.h"

namespace {

struct Mismatch {
    std::string why;
};

// What the raycaster throws for a recorded callback failure; the step rethrows it.
struct RecordedCallbackFailure {};

// The callback record of the step being replayed.
struct Record {
    int32_t result = 0;
    uint32_t ray_count = 0;
    uint64_t rays_hash = 0;
    int calls = 0;
};

class Replay {
public:
    Replay(const std::vector<uint8_t> &bytes, bool two_phase)
        : in_{bytes.data(), bytes.size(), 0, 0}, two_phase_(two_phase) {}

    // Returns the frame count; throws Mismatch.
    uint32_t run() {
        if (!trace_strip_checksum(&in_)) throw Mismatch{"too short, or file checksum mismatch"};
        uint32_t version = 0, count = 0, frames = 0;
        if (const char *refused = trace_get_header(&in_, &version, &count, &frames)) throw Mismatch{refused};
        if (count == 0 || count > 64) throw Mismatch{"bad character count"};

        std::optional<mfp::Context> context;
        if (two_phase_) context.emplace(mfp::two_phase_only);
        else context.emplace([this](mfp::RaySpan rays, mfp::HitSpan hits) { feed(rays, hits); });
        for (uint32_t i = 0; i < count; ++i) characters_.push_back(create(*context));
        for (const mfp::Character &c : characters_) batch_.add(c);
        slots_.resize(count);

        for (frame_ = 0; frame_ < frames; ++frame_) {
            const uint32_t mode = trace_get_u8(&in_), calls = trace_get_u16(&in_);
            for (uint32_t k = 0; k < calls; ++k) apply_call();
            for (uint32_t i = 0; i < count; ++i) {
                trace_get_frame_input(&in_, &batch_.input(i), limbs_[i]);
                outputs_[i] = mfp::FrameOutput();
            }
            if (mode == TRACE_STEP_MANY && two_phase_) {
                step([&] { cast_and_end(context->step_begin(batch_, rays_)); });
                for (uint32_t i = 0; i < count; ++i) outputs_[i] = batch_.output(i);
            } else if (mode == TRACE_STEP_MANY) {
                step([&] { context->step_many(batch_); });
                for (uint32_t i = 0; i < count; ++i) outputs_[i] = batch_.output(i);
            } else if (two_phase_) {
                for (uint32_t i = 0; i < count; ++i)
                    step([&] { cast_and_end(characters_[i].step_begin(batch_.input(i), rays_, outputs_[i])); });
            } else {
                for (uint32_t i = 0; i < count; ++i)
                    step([&] { characters_[i].step(batch_.input(i), outputs_[i]); });
            }
            for (uint32_t i = 0; i < count; ++i) {
                const uint64_t want_output = trace_get_u64(&in_), want_state = trace_get_u64(&in_);
                if (trace_output_hash(&outputs_[i]) != want_output) fail("output hash differs", i);
                if (characters_[i].state_hash() != want_state) fail("state hash differs", i);
            }
            if (in_.failed) throw Mismatch{"malformed trace"};
        }
        if (in_.pos != in_.size) throw Mismatch{"trailing bytes"};
        return frames;
    }

private:
    mfp::Character create(const mfp::Context &context) {
        trace_character c;
        if (!trace_get_character(&in_, &c)) throw Mismatch{"bad character record"};
        limbs_.push_back(c.limbs_present);
        outputs_.emplace_back();
        // Through the binding's limb-list constructor, as an engine would build a character.
        const std::vector<mfp::LimbDef> limbs(c.limbs, c.limbs + c.limb_count);
        return mfp::Character(context, limbs, &c.pelvis, c.layer_mask);
    }

    // A step with its recorded callback record and status: a recorded error must be thrown as
    // mfp::Error with that status, and the callback must run iff the record has rays.
    template <class Step>
    void step(Step &&run_step) {
        record_.result = trace_get_i32(&in_);
        record_.ray_count = trace_get_u32(&in_);
        record_.rays_hash = trace_get_u64(&in_);
        record_.calls = 0;
        mfp_status got = MFP_OK;
        try {
            run_step();
        } catch (const mfp::Error &e) {
            got = e.status();
        } catch (const RecordedCallbackFailure &) {
            got = MFP_ERR_CALLBACK;  // the C ABI's status when the callback fails
        }
        const mfp_status want = trace_get_i32(&in_);
        if (record_.calls != (record_.ray_count > 0 ? 1 : 0)) fail("raycaster not called as recorded", 0);
        if (got != want) fail(std::string("step gave ") + mfp_status_name(got) + ", recorded " + mfp_status_name(want), 0);
    }

    void feed(mfp::RaySpan rays, mfp::HitSpan hits) {
        ++record_.calls;
        if (rays.size() != record_.ray_count) fail("a different number of rays", 0);
        if (trace_rays_hash(rays.data(), int32_t(rays.size())) != record_.rays_hash) fail("different rays", 0);
        for (size_t i = 0; i < rays.size(); ++i)
            if (!trace_get_hit(&in_, &rays[i], &hits[i])) fail("bad hit record", 0);
        // The recorded callback result: a non-zero one fails the step, as the engine's did.
        if (record_.result != 0) throw RecordedCallbackFailure{};
    }

    // The engine's half of a two-phase step: the recorded hits for its rays (none cast when it has
    // none, as the callback is not called then). A recorded failure throws out of feed, and the
    // step, never ended, is cancelled as it is destroyed.
    void cast_and_end(mfp::OpenStep open) {
        hits_.assign(rays_.size(), mfp::Hit{});
        if (!rays_.empty())
            feed(mfp::RaySpan(rays_.data(), int32_t(rays_.size())), mfp::HitSpan(hits_.data(), int32_t(hits_.size())));
        open.end(hits_);
    }

    // The recorded call through the binding (its decoding is trace_io.h's).
    void apply_call() {
        trace_call call;
        if (!trace_get_call(&in_, &call)) fail("unknown call", call.character);
        if (call.character >= characters_.size()) fail("a call names no character", call.character);
        mfp::Character &ch = characters_[call.character];
        const mfp::Fixed value = mfp::Fixed::from_raw(call.value);
        switch (call.op) {
            case TRACE_OP_SET_LIMB_ACTIVE: ch.set_limb_active(call.limb, call.value != 0); break;
            case TRACE_OP_ENABLE_PLANT: ch.enable_plant(call.limb, value); break;
            case TRACE_OP_DISABLE_PLANT: ch.disable_plant(call.limb, value); break;
            case TRACE_OP_SET_PLANT_BLEND: ch.set_plant_blend_weight(call.limb, value); break;
            case TRACE_OP_SET_LAYER_MASK: ch.set_layer_mask(uint32_t(call.value)); break;
            case TRACE_OP_SET_LIMB_DEF: ch.set_limb_def(call.limb_def); break;
            case TRACE_OP_SET_PELVIS_DEF: ch.set_pelvis_def(call.pelvis_def); break;
            case TRACE_OP_SAVE_STATE: slots_[call.character] = ch.save_state(); break;
            default: ch.load_state(slots_[call.character]); break;
        }
    }

    [[noreturn]] void fail(const std::string &why, uint32_t character) {
        throw Mismatch{"frame " + std::to_string(frame_) + ", character " + std::to_string(character) + ": " + why};
    }

    trace_in in_;
    bool two_phase_;
    std::vector<mfp::Ray> rays_;  // the open two-phase step's rays and their hits
    std::vector<mfp::Hit> hits_;
    uint32_t frame_ = 0;
    Record record_;
    std::vector<mfp::Character> characters_;
    std::vector<uint32_t> limbs_;  // per character, a bit per limb id present
    std::vector<mfp::FrameOutput> outputs_;
    std::vector<std::vector<uint8_t>> slots_;
    mfp::Batch batch_;
};

std::optional<std::vector<uint8_t>> read(const char *path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) return std::nullopt;
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(file), {});
}

// Returns the frame count, or throws Mismatch (an mfp::Error from a recorded call that failed is
// a mismatch too).
uint32_t replay(const std::vector<uint8_t> &bytes, bool two_phase) {
    try {
        return Replay(bytes, two_phase).run();
    } catch (const mfp::Error &e) {
        throw Mismatch{std::string("a recorded call failed: ") + e.what()};
    }
}

}  // namespace

int main(int argc, char **argv) {
    int first = 1;
    const bool two_phase = argc > first && std::string(argv[first]) == "--two-phase";
    first += two_phase ? 1 : 0;
    const bool corrupt = argc > first && std::string(argv[first]) == "--corrupt";
    first += corrupt ? 1 : 0;
    int failed = 0, traces = 0;
    unsigned long frames = 0;
    for (int a = first; a < argc; ++a, ++traces) {
        std::optional<std::vector<uint8_t>> bytes = read(argv[a]);
        if (!bytes || bytes->size() < 64) {
            std::printf("FAIL %s: cannot read\n", argv[a]), ++failed;
            continue;
        }
        if (corrupt) {
            std::vector<uint8_t> &b = *bytes;
            b[b.size() - 8 - 1] ^= 0x10;
            const uint64_t sum = XXH64(b.data(), b.size() - 8, 0);
            for (int i = 0; i < 8; ++i) b[b.size() - 8 + i] = uint8_t(sum >> (8 * i));
        }
        try {
            frames += replay(*bytes, two_phase);
            if (corrupt) std::printf("MISSED %s: a wrong state hash replayed clean\n", argv[a]), ++failed;
        } catch (const Mismatch &m) {
            // A corrupted copy must be caught by the hash check itself, not by anything else.
            if (!corrupt) std::printf("FAIL %s: %s\n", argv[a], m.why.c_str()), ++failed;
            else if (m.why.find("state hash differs") == std::string::npos)
                std::printf("FAIL %s: caught for the wrong reason: %s\n", argv[a], m.why.c_str()), ++failed;
        }
    }
    const char *path = two_phase ? " in two phases" : "";
    if (corrupt) std::printf("%d of %d corrupted traces caught%s\n", traces - failed, traces, path);
    else std::printf("%d of %d traces match (%lu frames)%s\n", traces - failed, traces, frames, path);
    return failed || traces == 0 ? 1 : 0;
}
