// Fuzz target: sequences of C API calls on a context with a hostile raycast callback, and
// two-phase steps (begin, fuzzed hits, end or cancel) with other calls interleaved while open.
// Invariants (docs/DESIGN.md, "Bad input"): every status is documented; successful steps give
// in-range outputs with unit rotations, and a body_rotation within the pelvis's align_limit (the
// identity without align_body); a struct_size outside the accepted range (mfp.h, "Conventions")
// is never accepted, and MFP_ERR_STRUCT_SIZE comes only from one; a failed call leaves the state
// hash of every character it names unchanged; while a step is open, every call that would
// change, save, load or step one of its characters, or grow or step the context, gives
// MFP_ERR_IN_STEP; a cancelled step changes nothing; and the same sequence run again on a second
// context gives identical statuses and hashes. Besides arbitrary frames, characters now and then
// stand still for a few frames on tame hits (every limb grounded), so that their bodies align.
// The first run steps batches by the parallel forms (mfp_step_many_parallel,
// mfp_step_begin_parallel, mfp_step_end_parallel) on a parallel-for that splits each pass in a
// fuzzed way and runs it in a fuzzed order on this thread, now and then leaving a range out,
// running one twice, handing out ranges out of bounds or failing; the second run steps them by
// the serial forms, and must log the same statuses, state hashes and output hashes.
#include <algorithm>
#include <utility>
#include <vector>

#include "fuzzed_inputs.h"
#include "output_checks.h"
#include "trace_io.h"

namespace {

const int kMaxCharacters = 4;

// Whether a struct's struct_size is one the library accepts.
bool size_ok(const mfp_limb_def &d) { return fuzz::size_accepted(d.struct_size, MFP_SIZE_2_0_LIMB_DEF, sizeof d); }
bool size_ok(const mfp_pelvis_def &d) { return fuzz::size_accepted(d.struct_size, MFP_SIZE_2_0_PELVIS_DEF, sizeof d); }
bool size_ok(const mfp_character_def &d) {
    return fuzz::size_accepted(d.struct_size, MFP_SIZE_2_0_CHARACTER_DEF, sizeof d);
}
bool size_ok(const mfp_frame_input &d) { return fuzz::size_accepted(d.struct_size, MFP_SIZE_2_0_FRAME_INPUT, sizeof d); }
bool size_ok(const mfp_frame_output &d) {
    return fuzz::size_accepted(d.struct_size, MFP_SIZE_2_0_FRAME_OUTPUT, sizeof d);
}
template <class T>
bool sizes_ok(const T *array, int32_t count) {
    for (int32_t i = 0; i < count; ++i)
        if (!size_ok(array[i])) return false;
    return true;
}

// A call's status against the struct_sizes it was given (all_ok: each one accepted).
void check_sizes(mfp_status status, bool all_ok) {
    if (!all_ok && status == MFP_OK) fuzz::violation("a struct_size outside the accepted range was accepted", 0);
    if (all_ok && status == MFP_ERR_STRUCT_SIZE) fuzz::violation("MFP_ERR_STRUCT_SIZE with every struct_size accepted", 0);
}

// The parallel-for of the first run: [0, count) cut into ranges at random, run in a random
// order, and one pass in two misbehaving one way or another, all of which mfp must make up for.
// Its choices come from a seed drawn from the input's bytes without consuming them, so both runs
// read the same bytes. calls counts its calls, passes those a successful step must have made.
struct Splitter {
    uint64_t state;
    int calls = 0;

    uint32_t next() {
        state ^= state << 13, state ^= state >> 7, state ^= state << 17;
        return uint32_t(state >> 32);
    }
    static int32_t parallel_for(mfp_job_fn run, void *job, int32_t count, void *user) {
        Splitter &s = *static_cast<Splitter *>(user);
        ++s.calls;
        std::vector<std::pair<int32_t, int32_t>> ranges;
        for (int32_t first = 0; first < count;) {
            const int32_t n = std::min<int32_t>(count - first, 1 + int32_t(s.next() % uint32_t(count)));
            ranges.emplace_back(first, n);
            first += n;
        }
        for (size_t i = ranges.size(); i > 1; --i) std::swap(ranges[i - 1], ranges[s.next() % i]);
        const uint32_t misbehaviour = s.next() % 8;  // 0..3 misbehave, 4..7 do not
        for (size_t r = 0; r < ranges.size(); ++r) {
            if (misbehaviour == 0 && r == 0) continue;  // left out
            run(job, ranges[r].first, ranges[r].second);
            if (misbehaviour == 1 && r == 0) run(job, ranges[r].first, ranges[r].second);  // twice
        }
        if (misbehaviour == 2) run(job, count - 1, 2), run(job, -1, 1), run(job, 0, -1);  // out of bounds
        return misbehaviour == 3 ? 1 : 0;
    }
};

// FNV-1a of the input: the splitter's seed.
uint64_t seed_of(const uint8_t *bytes, size_t size) {
    uint64_t h = 1469598103934665603u;
    for (size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 1099511628211u;
    return h | 1;
}

struct Slot {
    mfp_character *character = nullptr;
    uint32_t limbs = 0;  // a bit per limb id it has
    std::vector<uint8_t> saved;
    uint64_t saved_hash = 0;  // the state hash when saved
};

// One run of the sequence; log gets every status and hash, for the second run to match.
class Session {
public:
    // parallel: step batches by the parallel forms (the first run), else by the serial ones.
    Session(const uint8_t *bytes, size_t size, bool parallel)
        : data_(bytes, size), split_{seed_of(bytes, size)}, parallel_(parallel) {
        raycast_.data = &data_;
        mfp_context_def def;
        mfp_context_def_default(&def);
        def.raycast = fuzz::hostile_raycast;
        def.raycast_user = &raycast_;
        if (mfp_context_create(&def, &context_) != MFP_OK) fuzz::violation("context_create failed", 0);
    }
    ~Session() { mfp_context_destroy(context_); }

    std::vector<uint64_t> run() {
        for (int op = 0; op < 64 && data_.remaining_bytes() > 0; ++op) call(data_.ConsumeIntegralInRange<int>(0, 16));
        return log_;
    }

private:
    // The status of a call on slot `s`: documented, logged, and when an error, nothing changed.
    void after(mfp_status status, int s, uint64_t hash_before) {
        fuzz::check_status(status);
        log_.push_back(uint64_t(int64_t(status)));
        if (s >= 0 && slots_[s].character) {
            const uint64_t now = hash(s);
            if (status != MFP_OK && now != hash_before) fuzz::violation("a failed call changed the state", status);
            log_.push_back(now);
        }
    }
    uint64_t hash(int s) const {
        uint64_t h = 0;
        if (slots_[s].character) mfp_state_hash(slots_[s].character, &h);
        return h;
    }
    int pick() { return data_.ConsumeIntegralInRange<int>(0, kMaxCharacters - 1); }
    // Slot s's output of a successful step.
    void check_step_output(const mfp_frame_output &out, int s) {
        fuzz::check_output(out, slots_[s].limbs);
        fuzz::check_body_rotation(out.body_rotation, slots_[s].character);
    }
    int32_t limb() { return data_.ConsumeIntegralInRange<int32_t>(-1, MFP_LIMB_COUNT); }

    void create(int s) {
        mfp_limb_def limbs[MFP_LIMB_COUNT];
        mfp_pelvis_def pelvis;
        mfp_character_def def;
        mfp_character_def_default(&def);
        def.limb_count = data_.ConsumeIntegralInRange<int32_t>(0, MFP_LIMB_COUNT + 1);
        for (int i = 0; i < MFP_LIMB_COUNT; ++i) fuzz::limb_def(data_, &limbs[i], i);
        fuzz::pelvis_def(data_, &pelvis);
        def.limbs = limbs;
        def.pelvis = data_.ConsumeBool() ? &pelvis : nullptr;
        def.layer_mask = data_.ConsumeIntegral<uint32_t>();
        def.struct_size = fuzz::struct_size(data_, MFP_SIZE_2_0_CHARACTER_DEF, sizeof def);
        mfp_character *ch = nullptr;
        const mfp_status status = mfp_character_create(context_, &def, &ch);
        after(status, -1, 0);
        const int32_t limbs_read = def.limb_count < MFP_LIMB_COUNT ? def.limb_count : MFP_LIMB_COUNT;
        check_sizes(status, size_ok(def) && (!def.pelvis || size_ok(pelvis)) && sizes_ok(limbs, limbs_read));
        if (status != MFP_OK) return;
        mfp_character_destroy(slots_[s].character);
        slots_[s] = Slot{ch, 0, {}};
        for (int i = 0; i < def.limb_count; ++i) slots_[s].limbs |= 1u << limbs[i].limb;
    }

    void step(int s) {
        mfp_frame_input in;
        fuzz::frame_input(data_, &in);
        mfp_frame_output out;
        std::memset(&out, 0, sizeof out);
        out.struct_size = fuzz::struct_size(data_, MFP_SIZE_2_0_FRAME_OUTPUT, sizeof out);
        const mfp_frame_output before = out;
        const uint64_t h = hash(s);
        const mfp_status status = mfp_step(slots_[s].character, &in, &out);
        after(status, s, h);
        check_sizes(status, size_ok(in) && size_ok(out));
        if (status != MFP_OK) {
            if (std::memcmp(&out, &before, sizeof out) != 0) fuzz::violation("a failed step wrote its output", status);
            return;
        }
        check_step_output(out, s);
        log_.push_back(trace_output_hash(&out));
    }

    // A batch for step_many or a two-phase step: some of the characters (now and then one twice),
    // their inputs and blank outputs, and every slot's hash before.
    struct Batch {
        mfp_character *chars[kMaxCharacters + 1];
        mfp_frame_input inputs[kMaxCharacters + 1];
        mfp_frame_output outputs[kMaxCharacters + 1];
        int slot_of[kMaxCharacters + 1];
        int32_t count = 0;
        uint64_t before[kMaxCharacters];
    };
    void pick_batch(Batch *b) {
        for (int s = 0; s < kMaxCharacters; ++s)
            if (slots_[s].character && data_.ConsumeBool()) b->slot_of[b->count] = s, b->chars[b->count++] = slots_[s].character;
        if (b->count > 0 && data_.ConsumeIntegralInRange<int>(0, 7) == 0)
            b->slot_of[b->count] = b->slot_of[0], b->chars[b->count] = b->chars[0], b->count++;
        for (int s = 0; s < kMaxCharacters; ++s) b->before[s] = hash(s);
        for (int32_t i = 0; i < b->count; ++i) {
            fuzz::frame_input(data_, &b->inputs[i]);
            std::memset(&b->outputs[i], 0, sizeof b->outputs[i]);
            b->outputs[i].struct_size = fuzz::struct_size(data_, MFP_SIZE_2_0_FRAME_OUTPUT, sizeof b->outputs[i]);
        }
    }

    // The batch steps, by the parallel forms in the first run. A pass is one parallel-for call,
    // and a step makes all of its passes when it gets past its checks.
    mfp_status many(Batch &b) {
        if (!parallel_) return mfp_step_many(context_, b.chars, b.inputs, b.outputs, b.count);
        const int calls = split_.calls;
        const mfp_status status =
            mfp_step_many_parallel(context_, b.chars, b.inputs, b.outputs, b.count, &Splitter::parallel_for, &split_);
        if (status == MFP_OK && split_.calls != calls + (b.count > 0 ? 3 : 0))
            fuzz::violation("step_many_parallel did not make one parallel-for call per pass", status);
        return status;
    }
    mfp_status begin(Batch &b, mfp_ray *rays, int32_t capacity, int32_t *ray_count) {
        return parallel_ ? mfp_step_begin_parallel(context_, b.chars, b.inputs, b.count, rays, capacity, ray_count,
                                                   &Splitter::parallel_for, &split_)
                         : mfp_step_begin(context_, b.chars, b.inputs, b.count, rays, capacity, ray_count);
    }
    mfp_status end(const mfp_hit *hits, int32_t hit_count, mfp_frame_output *outputs) {
        return parallel_ ? mfp_step_end_parallel(context_, hits, hit_count, outputs, &Splitter::parallel_for, &split_)
                         : mfp_step_end(context_, hits, hit_count, outputs);
    }
    // Each output of a successful batch step, checked and logged.
    void log_outputs(const Batch &b) {
        for (int32_t i = 0; i < b.count; ++i) {
            if (slots_[b.slot_of[i]].character != b.chars[i]) continue;
            check_step_output(b.outputs[i], b.slot_of[i]);
            log_.push_back(trace_output_hash(&b.outputs[i]));
        }
    }

    void step_many() {
        Batch b;
        pick_batch(&b);
        const mfp_status status = many(b);
        fuzz::check_status(status);
        check_sizes(status, sizes_ok(b.inputs, b.count) && sizes_ok(b.outputs, b.count));
        log_.push_back(uint64_t(int64_t(status)));
        for (int s = 0; s < kMaxCharacters; ++s) {
            if (status != MFP_OK && hash(s) != b.before[s]) fuzz::violation("a failed step_many changed a state", status);
            log_.push_back(hash(s));
        }
        if (status == MFP_OK) log_outputs(b);
    }

    // Whether slot s's character is in the open two-phase step.
    bool in_step(int s) const { return open_ && slots_[s].character && in_step_[s]; }

    // A call made while a step is open: the refusals of mfp.h (mfp_step_begin) must hold.
    void call_while_open(int op) {
        const int s = pick();
        const size_t logged = log_.size();
        // On an empty slot every op is a create. Refused for every character: create, the steps
        // (9, 13, 14, 16) and reserve (12); for the step's: the changes (2..8) and save or load (10).
        const bool creates = op == 0 || !slots_[s].character;
        const bool refused_for_all = creates || op == 9 || op == 12 || op == 13 || op == 14 || op == 16;
        const bool refused_for_step = refused_for_all || (op >= 2 && op <= 8) || op == 10;
        const bool must_refuse = refused_for_all || (in_step(s) && refused_for_step);
        call(op, s);
        if (!must_refuse || log_.size() == logged) return;
        const mfp_status status = mfp_status(int64_t(log_[logged]));
        if (status != MFP_ERR_IN_STEP) fuzz::violation("a call that an open step forbids was not refused", status);
    }

    void step_in_two_phases() {
        Batch b;
        pick_batch(&b);
        static const int32_t kRays = 6 * MFP_LIMB_COUNT * (kMaxCharacters + 1);
        mfp_ray rays[kRays];
        mfp_hit hits[kRays];
        const int32_t capacity = data_.ConsumeIntegralInRange<int>(0, 7) == 0 ? data_.ConsumeIntegralInRange<int32_t>(-1, 12) : kRays;
        int32_t ray_count = -1;
        mfp_status status = begin(b, rays, capacity, &ray_count);
        fuzz::check_status(status);
        check_sizes(status, sizes_ok(b.inputs, b.count));
        log_.push_back(uint64_t(int64_t(status)));
        if (status != MFP_OK) {
            for (int s = 0; s < kMaxCharacters; ++s)
                if (hash(s) != b.before[s]) fuzz::violation("a failed step_begin changed a state", status);
            return;
        }
        open_ = true;
        for (int s = 0; s < kMaxCharacters; ++s) in_step_[s] = false;
        for (int32_t i = 0; i < b.count; ++i) in_step_[b.slot_of[i]] = true;
        // Other calls while the step is open.
        const int interleaved = data_.ConsumeIntegralInRange<int>(0, 4);
        for (int k = 0; k < interleaved && data_.remaining_bytes() > 0; ++k) call_while_open(data_.ConsumeIntegralInRange<int>(0, 16));
        for (int s = 0; s < kMaxCharacters; ++s)
            if (in_step(s) && hash(s) != b.before[s]) fuzz::violation("a character changed while its step was open", 0);
        // The engine's answer: fuzzed hits, sometimes the wrong number of them (the step stays open).
        fuzz::hostile_raycast(rays, hits, ray_count, &raycast_);
        if (data_.ConsumeIntegralInRange<int>(0, 7) == 0) {
            status = end(hits, ray_count + data_.ConsumeIntegralInRange<int32_t>(1, 3), b.outputs);
            if (status != MFP_ERR_INVALID_ARG) fuzz::violation("a wrong hit b.count was not refused", status);
            if (mfp_context_reserve(context_, 1) != MFP_ERR_IN_STEP) fuzz::violation("the step closed on a wrong hit b.count", 0);
        }
        if (data_.ConsumeBool()) {
            mfp_step_cancel(context_);
            open_ = false;
            log_.push_back(2);
            for (int s = 0; s < kMaxCharacters; ++s)
                if (in_step(s) && hash(s) != b.before[s]) fuzz::violation("a cancelled step changed a state", 0);
            return;
        }
        status = end(hits, ray_count, b.outputs);
        check_sizes(status, sizes_ok(b.outputs, b.count));
        if (!sizes_ok(b.outputs, b.count)) {  // refused, the step still open: end it with sound outputs
            if (mfp_context_reserve(context_, 1) != MFP_ERR_IN_STEP) fuzz::violation("a refused step_end closed the step", 0);
            for (int32_t i = 0; i < b.count; ++i) b.outputs[i].struct_size = sizeof b.outputs[i];
            status = end(hits, ray_count, b.outputs);
        }
        open_ = false;
        fuzz::check_status(status);
        log_.push_back(uint64_t(int64_t(status)));
        if (status != MFP_OK) fuzz::violation("step_end of a sound open step failed", status);
        for (int s = 0; s < kMaxCharacters; ++s) log_.push_back(hash(s));
        log_outputs(b);
    }

    void save_or_load(int s) {
        Slot &slot = slots_[s];
        const uint64_t h = hash(s);
        if (data_.ConsumeBool() || slot.saved.empty()) {
            uint8_t buffer[MFP_STATE_MAX_SIZE];
            size_t written = 0;
            const size_t capacity = data_.ConsumeBool() ? sizeof buffer : data_.ConsumeIntegralInRange<size_t>(0, sizeof buffer);
            const mfp_status status = mfp_save_state(slot.character, buffer, capacity, &written);
            after(status, s, h);
            if (status == MFP_OK) slot.saved.assign(buffer, buffer + written), slot.saved_hash = h;
            return;
        }
        std::vector<uint8_t> bytes = slot.saved;
        const bool corrupt = data_.ConsumeBool();
        if (corrupt)  // one byte changed: the checksum must catch it
            bytes[data_.ConsumeIntegralInRange<size_t>(0, bytes.size() - 1)] ^= data_.ConsumeIntegralInRange<uint8_t>(1, 255);
        const mfp_status status = mfp_load_state(slot.character, bytes.data(), bytes.size());
        after(status, s, h);
        if (in_step(s)) return;  // refused: call_while_open checks the status
        if (corrupt && status != MFP_ERR_BAD_STATE) fuzz::violation("a corrupted state loaded", status);
        if (!corrupt && (status != MFP_OK || hash(s) != slot.saved_hash)) fuzz::violation("a saved state did not round-trip", status);
    }

    // A getter's output at a struct_size the fuzzer picks: refused outside the accepted range, and
    // then untouched; when it succeeds, its struct_size kept.
    template <class Def>
    void read_into(mfp_status status, int s, uint64_t h, const Def &got, const Def &before) {
        after(status, s, h);
        check_sizes(status, size_ok(before));
        if (status != MFP_OK && std::memcmp(&got, &before, sizeof got) != 0) fuzz::violation("a failed getter wrote", status);
        if (status == MFP_OK && got.struct_size != before.struct_size) fuzz::violation("a getter changed struct_size", 0);
    }
    void read_definitions(int s) {
        const uint64_t h = hash(s);
        mfp_limb_def limb_out;
        mfp_pelvis_def pelvis_out;
        std::memset(&limb_out, 0xA5, sizeof limb_out);
        std::memset(&pelvis_out, 0xA5, sizeof pelvis_out);
        limb_out.struct_size = fuzz::struct_size(data_, MFP_SIZE_2_0_LIMB_DEF, sizeof limb_out);
        pelvis_out.struct_size = fuzz::struct_size(data_, MFP_SIZE_2_0_PELVIS_DEF, sizeof pelvis_out);
        const mfp_limb_def limb_before = limb_out;
        const mfp_pelvis_def pelvis_before = pelvis_out;
        read_into(mfp_get_limb_def(slots_[s].character, limb(), &limb_out), s, h, limb_out, limb_before);
        read_into(mfp_get_pelvis_def(slots_[s].character, &pelvis_out), s, h, pelvis_out, pelvis_before);
    }

    // A few frames of slot s standing still on tame ground: its limbs grounded, its body aligning.
    void walk(int s) {
        const mfp_vec3 root = {fuzz::fixed_in(data_, -2, 2), MFP_FIXED_ONE, fuzz::fixed_in(data_, -2, 2)};
        const int frames = data_.ConsumeIntegralInRange<int>(1, 16);
        raycast_.tame = true;
        for (int f = 0; f < frames && slots_[s].character; ++f) {
            mfp_frame_input in;
            fuzz::stance_input(data_, &in, root);
            mfp_frame_output out;
            std::memset(&out, 0, sizeof out);
            out.struct_size = sizeof out;
            const uint64_t h = hash(s);
            const mfp_status status = mfp_step(slots_[s].character, &in, &out);
            after(status, s, h);
            if (status != MFP_OK) break;
            check_step_output(out, s);
            log_.push_back(trace_output_hash(&out));
        }
        raycast_.tame = false;
    }

    void call(int op) { call(op, pick()); }

    void call(int op, int s) {
        Slot &slot = slots_[s];
        if (op == 0 || !slot.character) return create(s);
        const uint64_t h = hash(s);
        mfp_character *ch = slot.character;
        switch (op) {
            case 1: mfp_character_destroy(ch), slot = Slot{}; log_.push_back(1); return;
            case 2: return after(mfp_set_limb_active(ch, limb(), data_.ConsumeIntegralInRange<int32_t>(-1, 2)), s, h);
            case 3: return after(mfp_set_layer_mask(ch, data_.ConsumeIntegral<uint32_t>()), s, h);
            case 4: return after(mfp_enable_plant(ch, limb(), fuzz::fixed_in(data_, -1, 10)), s, h);
            case 5: return after(mfp_disable_plant(ch, limb(), fuzz::fixed_in(data_, -1, 10)), s, h);
            case 6: return after(mfp_set_plant_blend_weight(ch, limb(), fuzz::fixed_in(data_, -0.5, 1.5)), s, h);
            case 7: {
                mfp_limb_def def;
                fuzz::limb_def(data_, &def, limb());
                const mfp_status status = mfp_set_limb_def(ch, &def);
                check_sizes(status, size_ok(def));
                return after(status, s, h);
            }
            case 8: {
                mfp_pelvis_def def;
                fuzz::pelvis_def(data_, &def);
                const mfp_status status = mfp_set_pelvis_def(ch, &def);
                check_sizes(status, size_ok(def));
                return after(status, s, h);
            }
            case 9: return step_many();
            case 10: return save_or_load(s);
            case 11: {
                mfp_debug_ray rays[3 * 2 * MFP_LIMB_COUNT];
                int32_t count = 0;
                const int32_t capacity = data_.ConsumeIntegralInRange<int32_t>(-1, 24);
                return after(mfp_get_debug_rays(ch, capacity > 0 ? rays : nullptr, capacity, &count), s, h);
            }
            case 12: return after(mfp_context_reserve(context_, data_.ConsumeIntegralInRange<int32_t>(-2, 8)), s, h);
            case 13: return step(s);
            case 15: return read_definitions(s);
            case 16: return walk(s);
            default: {
                if (!open_) return step_in_two_phases();
                mfp_frame_input in;
                fuzz::frame_input(data_, &in);
                Batch b;
                b.chars[0] = ch, b.inputs[0] = in, b.count = 1;
                int32_t ray_count = 0;
                return after(begin(b, nullptr, 0, &ray_count), s, h);
            }
        }
    }

    FuzzedDataProvider data_;
    Splitter split_;
    const bool parallel_;
    fuzz::HostileRaycast raycast_;
    mfp_context *context_ = nullptr;
    Slot slots_[kMaxCharacters];
    bool open_ = false;                   // a two-phase step is open
    bool in_step_[kMaxCharacters] = {};   // which slots' characters it holds
    std::vector<uint64_t> log_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *bytes, size_t size) {
    const std::vector<uint64_t> parallel = Session(bytes, size, true).run();
    const std::vector<uint64_t> serial = Session(bytes, size, false).run();
    if (parallel != serial)
        fuzz::violation("the same calls on a second context, by the serial forms, gave different results", 0);
    return 0;
}
