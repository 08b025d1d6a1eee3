// mfp C++ binding: Character, one animated character's limbs.
#ifndef MFP_CPP_CHARACTER_HPP
#define MFP_CPP_CHARACTER_HPP

#include <cstdint>
#include <memory>
#include <vector>

#include "context.hpp"

namespace mfp {

// A character of a Context (mfp_character): its limbs, their run-time state, stepping, and its
// state for rollback. Move-only. It keeps its context's core alive, so it may outlive the Context
// object it was made from. Every try_ call returns its failing status, and then nothing changed.
class Character {
public:
    // Up to four limbs with distinct ids, copied. pelvis NULL: defaults.
    static Result<Character> try_create(const Context &context, const std::vector<LimbDef> &limbs,
                                        const mfp_pelvis_def *pelvis = nullptr, uint32_t layer_mask = 0xFFFFFFFFu) {
        std::vector<mfp_limb_def> defs(limbs.begin(), limbs.end());
        mfp_character_def def;
        mfp_character_def_default(&def);
        def.layer_mask = layer_mask;
        def.pelvis = pelvis;
        def.limb_count = int32_t(defs.size());
        def.limbs = defs.data();
        return try_create(context, def);
    }
    // From a full C definition.
    static Result<Character> try_create(const Context &context, const mfp_character_def &def) {
        mfp_character *character = nullptr;
        const mfp_status status = mfp_character_create(context.get(), &def, &character);
        if (status != MFP_OK) return Result<Character>::failure(status, "mfp_character_create");
        return Character(context.core_, character);
    }

    ~Character() { mfp_character_destroy(character_); }
    Character(Character &&other) noexcept
        : core_(std::move(other.core_)), character_(std::exchange(other.character_, nullptr)) {}
    Character &operator=(Character &&other) noexcept {
        if (this != &other) {
            mfp_character_destroy(character_);
            character_ = std::exchange(other.character_, nullptr);
            core_ = std::move(other.core_);
        }
        return *this;
    }
    Character(const Character &) = delete;
    Character &operator=(const Character &) = delete;

    // One step (mfp_step): the raycaster runs once; with exceptions, what it throws is rethrown.
    Status try_step(const mfp_frame_input &in, mfp_frame_output &out) {
        const mfp_status status = mfp_step(character_, &in, &out);
        if (core_) return core_->finish(status, "mfp_step");
        return Status(status, "mfp_step");  // moved from: MFP_ERR_NULL
    }
    Result<FrameOutput> try_step(const mfp_frame_input &in) {
        FrameOutput out;
        const Status status = try_step(in, out);
        if (!status) return detail::forward_failure<FrameOutput>(status);
        return out;
    }

    // Phase one of a two-phase step of this character alone (see Context::try_step_begin): rays
    // gets the rays to cast; end the returned step with their hits, which writes out. out must live
    // until then.
    Result<OpenStep> try_step_begin(const mfp_frame_input &in, std::vector<Ray> &rays, mfp_frame_output &out) {
        return detail::begin_step(core_, &character_, &in, 1, rays, &out);
    }

    Status try_set_limb_active(int32_t limb, bool active) noexcept {
        return Status(mfp_set_limb_active(character_, limb, active ? 1 : 0), "mfp_set_limb_active");
    }
    Result<bool> try_limb_active(int32_t limb) const {
        int32_t active = 0;
        const mfp_status status = mfp_is_limb_active(character_, limb, &active);
        return detail::outcome(status, "mfp_is_limb_active", active != 0);
    }
    Status try_set_layer_mask(uint32_t mask) noexcept {
        return Status(mfp_set_layer_mask(character_, mask), "mfp_set_layer_mask");
    }
    Result<uint32_t> try_layer_mask() const {
        uint32_t mask = 0;
        const mfp_status status = mfp_get_layer_mask(character_, &mask);
        return detail::outcome(status, "mfp_get_layer_mask", mask);
    }

    // Planting (see "Planting" in mfp.h): ramps of the plant blend weight, per second.
    Status try_enable_plant(int32_t limb, Fixed blend_speed) noexcept {
        return Status(mfp_enable_plant(character_, limb, blend_speed.raw()), "mfp_enable_plant");
    }
    Status try_disable_plant(int32_t limb, Fixed blend_speed) noexcept {
        return Status(mfp_disable_plant(character_, limb, blend_speed.raw()), "mfp_disable_plant");
    }
    Status try_set_plant_blend_weight(int32_t limb, Fixed weight) noexcept {
        return Status(mfp_set_plant_blend_weight(character_, limb, weight.raw()), "mfp_set_plant_blend_weight");
    }
    Result<Fixed> try_plant_blend_weight(int32_t limb) const {
        mfp_fixed weight = 0;
        const mfp_status status = mfp_get_plant_blend_weight(character_, limb, &weight);
        return detail::outcome(status, "mfp_get_plant_blend_weight", Fixed::from_raw(weight));
    }

    // Re-tuning at run time; def.limb picks the limb. The first limb to turn debug rays on
    // allocates their room (MFP_ERR_NO_MEMORY, nothing changed, when that fails).
    Status try_set_limb_def(const mfp_limb_def &def) noexcept {
        return Status(mfp_set_limb_def(character_, &def), "mfp_set_limb_def");
    }
    Result<LimbDef> try_limb_def(int32_t limb) const {
        LimbDef def(limb);
        const mfp_status status = mfp_get_limb_def(character_, limb, &def);
        return detail::outcome(status, "mfp_get_limb_def", def);
    }
    Status try_set_pelvis_def(const mfp_pelvis_def &def) noexcept {
        return Status(mfp_set_pelvis_def(character_, &def), "mfp_set_pelvis_def");
    }
    Result<PelvisDef> try_pelvis_def() const {
        PelvisDef def;
        const mfp_status status = mfp_get_pelvis_def(character_, &def);
        return detail::outcome(status, "mfp_get_pelvis_def", def);
    }

    // The last step's rays of limbs with debug_rays on, into out (its capacity is reused).
    Status try_debug_rays(std::vector<mfp_debug_ray> &out) const {
        int32_t count = 0;
        const Status asked(mfp_get_debug_rays(character_, nullptr, 0, &count), "mfp_get_debug_rays");
        if (!asked) return asked;
        out.resize(size_t(count));
        return Status(mfp_get_debug_rays(character_, out.data(), count, &count), "mfp_get_debug_rays");
    }

    // Rollback: the state's bytes (at most MFP_STATE_MAX_SIZE), portable across platforms.
    Result<std::vector<uint8_t>> try_save_state() const {
        std::vector<uint8_t> bytes(MFP_STATE_MAX_SIZE);
        size_t written = 0;
        const mfp_status status = mfp_save_state(character_, bytes.data(), bytes.size(), &written);
        bytes.resize(written);
        return detail::outcome(status, "mfp_save_state", std::move(bytes));
    }
    // Into a caller's buffer (no allocation): the bytes written.
    Result<size_t> try_save_state(void *buffer, size_t capacity) const {
        size_t written = 0;
        const mfp_status status = mfp_save_state(character_, buffer, capacity, &written);
        return detail::outcome(status, "mfp_save_state", written);
    }
    // MFP_ERR_BAD_STATE for malformed bytes; MFP_ERR_NO_MEMORY when a state with more limbs
    // (or debug rays) than the character has room for cannot be given it. Either way unchanged.
    Status try_load_state(const void *bytes, size_t size) noexcept {
        return Status(mfp_load_state(character_, bytes, size), "mfp_load_state");
    }
    Status try_load_state(const std::vector<uint8_t> &bytes) noexcept { return try_load_state(bytes.data(), bytes.size()); }
    // Compare across clients every frame to detect a desync.
    Result<uint64_t> try_state_hash() const {
        uint64_t hash = 0;
        const mfp_status status = mfp_state_hash(character_, &hash);
        return detail::outcome(status, "mfp_state_hash", hash);
    }

#if MFP_CPP_EXCEPTIONS
    // The throwing forms: each is its try_ twin, throwing Error on failure (nothing changed).
    Character(const Context &context, const std::vector<LimbDef> &limbs, const mfp_pelvis_def *pelvis = nullptr,
              uint32_t layer_mask = 0xFFFFFFFFu)
        : Character(try_create(context, limbs, pelvis, layer_mask).value()) {}
    Character(const Context &context, const mfp_character_def &def) : Character(try_create(context, def).value()) {}
    void step(const mfp_frame_input &in, mfp_frame_output &out) { try_step(in, out).value(); }
    FrameOutput step(const mfp_frame_input &in) { return try_step(in).value(); }
    OpenStep step_begin(const mfp_frame_input &in, std::vector<Ray> &rays, mfp_frame_output &out) {
        return try_step_begin(in, rays, out).value();
    }
    void set_limb_active(int32_t limb, bool active) { try_set_limb_active(limb, active).value(); }
    bool limb_active(int32_t limb) const { return try_limb_active(limb).value(); }
    void set_layer_mask(uint32_t mask) { try_set_layer_mask(mask).value(); }
    uint32_t layer_mask() const { return try_layer_mask().value(); }
    void enable_plant(int32_t limb, Fixed blend_speed) { try_enable_plant(limb, blend_speed).value(); }
    void disable_plant(int32_t limb, Fixed blend_speed) { try_disable_plant(limb, blend_speed).value(); }
    void set_plant_blend_weight(int32_t limb, Fixed weight) { try_set_plant_blend_weight(limb, weight).value(); }
    Fixed plant_blend_weight(int32_t limb) const { return try_plant_blend_weight(limb).value(); }
    void set_limb_def(const mfp_limb_def &def) { try_set_limb_def(def).value(); }
    LimbDef limb_def(int32_t limb) const { return try_limb_def(limb).value(); }
    void set_pelvis_def(const mfp_pelvis_def &def) { try_set_pelvis_def(def).value(); }
    PelvisDef pelvis_def() const { return try_pelvis_def().value(); }
    void debug_rays(std::vector<mfp_debug_ray> &out) const { try_debug_rays(out).value(); }
    std::vector<mfp_debug_ray> debug_rays() const {
        std::vector<mfp_debug_ray> out;
        debug_rays(out);
        return out;
    }
    std::vector<uint8_t> save_state() const { return try_save_state().value(); }
    size_t save_state(void *buffer, size_t capacity) const { return try_save_state(buffer, capacity).value(); }
    void load_state(const void *bytes, size_t size) { try_load_state(bytes, size).value(); }
    void load_state(const std::vector<uint8_t> &bytes) { try_load_state(bytes).value(); }
    uint64_t state_hash() const { return try_state_hash().value(); }
#endif

    mfp_character *get() const noexcept { return character_; }  // NULL once moved from

private:
    Character(std::shared_ptr<detail::ContextCore> core, mfp_character *character) noexcept
        : core_(std::move(core)), character_(character) {}

    std::shared_ptr<detail::ContextCore> core_;
    mfp_character *character_ = nullptr;
};

inline size_t Batch::add(const Character &character) {
    characters_.push_back(character.get());
    inputs_.emplace_back();
    outputs_.emplace_back();
    return characters_.size() - 1;
}

}  // namespace mfp

#endif
