// An engine frame with mfp, in C++: the worked example of docs/INTEGRATION.md, through the
// header-only binding, with GLM as the engine's maths (<mfp/glm.hpp> converts) and mfp's reference
// ground standing in for the engine's physics. The scene is the C example's: a floor, a 10 cm step
// under the left foot, a crate lid under the right one on a layer the feet ignore, and an idle pose
// authored on flat ground at the step's height. Each frame: sample the animation, hand mfp the
// pose, step, then apply the outputs (the pelvis first, then each leg from the thigh down).
#include <cstdio>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <mfp.hpp>
#include <mfp/glm.hpp>

namespace {

constexpr int32_t kGroundLayer = 0;
constexpr int32_t kDebrisLayer = 3;  // loose props: feet must not stand on them
constexpr int32_t kLimbOfLeg[2] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT};

// The engine's skeleton: world-space joints, as sampled from the animation.
struct Leg {
    glm::vec3 hip, knee, ankle, toe;
    glm::quat foot_rotation;  // the foot bone's world rotation
};
struct Skeleton {
    glm::vec3 root;
    glm::quat root_rotation;
    glm::vec3 pelvis;
    Leg legs[2];  // left (-x), right (+x)
};

// The animation: hips 0.95 m above the root (on the step's top), ankles 0.1 m, knees bent a little
// forward (+z), toes 15 cm ahead.
Skeleton sample_animation() {
    const glm::quat identity(1.0f, 0.0f, 0.0f, 0.0f);  // GLM's constructor takes w first
    Skeleton s{glm::vec3(0.0f, 0.1f, 0.0f), identity, glm::vec3(0.0f, 1.05f, 0.0f), {}};
    for (int i = 0; i < 2; ++i) {
        const float x = i == 0 ? -0.1f : 0.1f;
        s.legs[i] = Leg{glm::vec3(x, 1.05f, 0.0f), glm::vec3(x, 0.62f, 0.06f), glm::vec3(x, 0.2f, 0.0f),
                        glm::vec3(x, 0.12f, 0.15f), identity};
    }
    return s;
}

void fill_input(const Skeleton &s, mfp::FrameInput &in) {
    in.root_position = mfp::from_glm(s.root);
    in.root_rotation = mfp::from_glm(s.root_rotation);
    for (int i = 0; i < 2; ++i) {
        mfp_limb_pose &pose = in.limbs[kLimbOfLeg[i]];
        pose.foot_position = mfp::from_glm(s.legs[i].ankle);
        pose.foot_rotation = mfp::from_glm(s.legs[i].foot_rotation);
        pose.knee_position = mfp::from_glm(s.legs[i].knee);
        pose.hip_position = mfp::from_glm(s.legs[i].hip);
    }
}

void apply_outputs(const mfp_frame_output &out, Skeleton &s) {
    const glm::vec3 offset = mfp::to_vec3(out.pelvis_offset);  // 1. the pelvis, which carries the legs
    s.pelvis += offset;
    for (Leg &leg : s.legs) {
        leg.hip += offset;
        leg.knee += offset;
        leg.ankle += offset;
        leg.toe += offset;
    }
    for (int i = 0; i < 2; ++i) {  // 2. each leg from the top down: world deltas on the FK bones
        Leg &leg = s.legs[i];
        const mfp_limb_output &o = out.limbs[kLimbOfLeg[i]];
        const glm::vec3 knee = leg.hip + mfp::to_quat(o.thigh_rotation) * (leg.knee - leg.hip);
        const glm::vec3 ankle = knee + mfp::to_quat(o.calf_rotation) * (leg.ankle - leg.knee);
        const glm::quat foot = mfp::to_quat(o.ik_rotation);  // the foot's new world rotation
        leg.toe = ankle + (foot * glm::inverse(leg.foot_rotation)) * (leg.toe - leg.ankle);
        leg.knee = knee;
        leg.ankle = ankle;
        leg.foot_rotation = foot;
    }
}

}  // namespace

int main() {
    try {
        // excerpt: create
        mfp::Ground ground;  // the reference ground: exact, integer ray casts, the same on every client
        ground.add_plane(mfp::Vec3(), mfp::Vec3::from_float(0, 1, 0), kGroundLayer)  // the floor
            .add_box(mfp::Vec3::from_float(-1, 0.05f, 0), mfp::Vec3::from_float(1, 0.05f, 2), mfp::Quat(),
                     kGroundLayer)  // the step, its top 10 cm up, left of x = 0
            .add_box(mfp::Vec3::from_float(0.175f, 0.025f, 0.05f), mfp::Vec3::from_float(0.125f, 0.025f, 0.35f),
                     mfp::Quat(), kDebrisLayer);  // a crate lid under the right foot
        mfp::Context context(ground);  // or on the engine's physics: mfp::Context([&](RaySpan, HitSpan) {...})

        std::vector<mfp::LimbDef> legs;
        for (int32_t limb : kLimbOfLeg) {
            mfp::LimbDef leg(limb);  // the defaults: forward +z, up +y
            leg.foot_height = mfp::Fixed::from_float(0.1f).raw();
            leg.foot_length = mfp::Fixed::from_float(0.15f).raw();
            leg.extra_ray_distance = mfp::Fixed::from_float(0.25f).raw();
            leg.solve_leg = 1;
            leg.foot_radius = mfp::Fixed::from_float(0.02f).raw();  // cast 2 cm spheres: no falling through gaps
            legs.push_back(leg);
        }
        mfp::PelvisDef pelvis;
        pelvis.adjust_vertically = 1;
        pelvis.max_leg_length = mfp::Fixed::from_float(0.85f).raw();
        mfp::Character hero(context, legs, &pelvis, 1u << kGroundLayer);
        // excerpt end

        mfp::FrameInput in;  // dt 1/60 s
        mfp::FrameOutput out;
        Skeleton s;
        for (int frame = 0; frame < 60; ++frame) {
            s = sample_animation();
            fill_input(s, in);
            hero.step(in, out);  // throws mfp::Error, and then nothing changed
            apply_outputs(out, s);
        }

        std::printf("placed: pelvis_offset_y=%.4f left_ankle_y=%.4f right_ankle_y=%.4f\n",
                    mfp::Fixed::from_raw(out.pelvis_offset.y).to_double(),
                    mfp::Fixed::from_raw(out.limbs[MFP_LIMB_LEFT_FOOT].ik_position.y).to_double(),
                    mfp::Fixed::from_raw(out.limbs[MFP_LIMB_RIGHT_FOOT].ik_position.y).to_double());
        std::printf("skeleton: pelvis_y=%.4f left_ankle_y=%.4f right_ankle_y=%.4f left_toe_y=%.4f right_toe_y=%.4f\n",
                    double(s.pelvis.y), double(s.legs[0].ankle.y), double(s.legs[1].ankle.y), double(s.legs[0].toe.y),
                    double(s.legs[1].toe.y));
        return 0;
    } catch (const mfp::Error &e) {
        std::fprintf(stderr, "engine_frame: %s\n", e.what());
        return 1;
    }
}
