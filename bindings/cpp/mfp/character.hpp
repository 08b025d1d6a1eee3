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
// object it was made from. Every method throws Error on a failing status, and then nothing changed.
class Character {
public:
    // Up to four limbs with distinct ids, copied. pelvis NULL: defaults.
    Character(const Context &context, const std::vector<LimbDef> &limbs, const mfp_pelvis_def *pelvis = nullptr,
              uint32_t layer_mask = 0xFFFFFFFFu)
        : core_(context.core_) {
        std::vector<mfp_limb_def> defs(limbs.begin(), limbs.end());
        mfp_character_def def;
        mfp_character_def_default(&def);
        def.layer_mask = layer_mask;
        def.pelvis = pelvis;
        def.limb_count = int32_t(defs.size());
        def.limbs = defs.data();
        detail::check(mfp_character_create(context.get(), &def, &character_), "mfp_character_create");
    }
    // From a full C definition.
    Character(const Context &context, const mfp_character_def &def) : core_(context.core_) {
        detail::check(mfp_character_create(context.get(), &def, &character_), "mfp_character_create");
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

    // One step (mfp_step): the raycaster runs once, and what it throws is rethrown here.
    void step(const mfp_frame_input &in, mfp_frame_output &out) {
        const mfp_status status = mfp_step(character_, &in, &out);
        if (core_) return core_->finish(status, "mfp_step");
        detail::check(status, "mfp_step");  // moved from: MFP_ERR_NULL
    }
    FrameOutput step(const mfp_frame_input &in) {
        FrameOutput out;
        step(in, out);
        return out;
    }

    void set_limb_active(int32_t limb, bool active) {
        detail::check(mfp_set_limb_active(character_, limb, active ? 1 : 0), "mfp_set_limb_active");
    }
    bool limb_active(int32_t limb) const {
        int32_t active = 0;
        detail::check(mfp_is_limb_active(character_, limb, &active), "mfp_is_limb_active");
        return active != 0;
    }
    void set_layer_mask(uint32_t mask) { detail::check(mfp_set_layer_mask(character_, mask), "mfp_set_layer_mask"); }
    uint32_t layer_mask() const {
        uint32_t mask = 0;
        detail::check(mfp_get_layer_mask(character_, &mask), "mfp_get_layer_mask");
        return mask;
    }

    // Planting (see "Planting" in mfp.h): ramps of the plant blend weight, per second.
    void enable_plant(int32_t limb, Fixed blend_speed) {
        detail::check(mfp_enable_plant(character_, limb, blend_speed.raw()), "mfp_enable_plant");
    }
    void disable_plant(int32_t limb, Fixed blend_speed) {
        detail::check(mfp_disable_plant(character_, limb, blend_speed.raw()), "mfp_disable_plant");
    }
    void set_plant_blend_weight(int32_t limb, Fixed weight) {
        detail::check(mfp_set_plant_blend_weight(character_, limb, weight.raw()), "mfp_set_plant_blend_weight");
    }
    Fixed plant_blend_weight(int32_t limb) const {
        mfp_fixed weight = 0;
        detail::check(mfp_get_plant_blend_weight(character_, limb, &weight), "mfp_get_plant_blend_weight");
        return Fixed::from_raw(weight);
    }

    // Re-tuning at run time; def.limb picks the limb. The first limb to turn debug rays on
    // allocates their room (Error MFP_ERR_NO_MEMORY, nothing changed, when that fails).
    void set_limb_def(const mfp_limb_def &def) { detail::check(mfp_set_limb_def(character_, &def), "mfp_set_limb_def"); }
    LimbDef limb_def(int32_t limb) const {
        LimbDef def(limb);
        detail::check(mfp_get_limb_def(character_, limb, &def), "mfp_get_limb_def");
        return def;
    }
    void set_pelvis_def(const mfp_pelvis_def &def) {
        detail::check(mfp_set_pelvis_def(character_, &def), "mfp_set_pelvis_def");
    }
    PelvisDef pelvis_def() const {
        PelvisDef def;
        detail::check(mfp_get_pelvis_def(character_, &def), "mfp_get_pelvis_def");
        return def;
    }

    // The last step's rays of limbs with debug_rays on, into out (its capacity is reused).
    void debug_rays(std::vector<mfp_debug_ray> &out) const {
        int32_t count = 0;
        detail::check(mfp_get_debug_rays(character_, nullptr, 0, &count), "mfp_get_debug_rays");
        out.resize(size_t(count));
        detail::check(mfp_get_debug_rays(character_, out.data(), count, &count), "mfp_get_debug_rays");
    }
    std::vector<mfp_debug_ray> debug_rays() const {
        std::vector<mfp_debug_ray> out;
        debug_rays(out);
        return out;
    }

    // Rollback: the state's bytes (at most MFP_STATE_MAX_SIZE), portable across platforms.
    std::vector<uint8_t> save_state() const {
        std::vector<uint8_t> bytes(MFP_STATE_MAX_SIZE);
        bytes.resize(save_state(bytes.data(), bytes.size()));
        return bytes;
    }
    // Into a caller's buffer (no allocation); returns the bytes written.
    size_t save_state(void *buffer, size_t capacity) const {
        size_t written = 0;
        detail::check(mfp_save_state(character_, buffer, capacity, &written), "mfp_save_state");
        return written;
    }
    // MFP_ERR_BAD_STATE for malformed bytes; MFP_ERR_NO_MEMORY when a state with more limbs
    // (or debug rays) than the character has room for cannot be given it. Either way unchanged.
    void load_state(const void *bytes, size_t size) {
        detail::check(mfp_load_state(character_, bytes, size), "mfp_load_state");
    }
    void load_state(const std::vector<uint8_t> &bytes) { load_state(bytes.data(), bytes.size()); }
    // Compare across clients every frame to detect a desync.
    uint64_t state_hash() const {
        uint64_t hash = 0;
        detail::check(mfp_state_hash(character_, &hash), "mfp_state_hash");
        return hash;
    }

    mfp_character *get() const noexcept { return character_; }  // NULL once moved from

private:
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
