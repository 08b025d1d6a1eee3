//! Placement through the binding, checked against geometry: a foot rests
//! foot_height above a flat floor (with thin rays or a sphere foot), and
//! takes a slope's pitch.
mod common;

use common::{biped, floor, rotate, standing};
use mfp::{Context, Fixed, FrameOutput, Ground, Limb, LimbFlags, Quat, Vec3};

/// Steps until the feet are fully placed (ik_weight 1) and returns that output.
fn settle(ch: &mut mfp::Character<'_>, input: &mfp::FrameInput) -> FrameOutput {
    for frame in 0..120 {
        let out = ch.step(input).unwrap();
        if out.limbs.iter().take(2).all(|l| l.ik_weight == Fixed::ONE) {
            return out;
        }
        assert!(frame < 100, "never fully placed");
    }
    unreachable!()
}

#[test]
fn a_foot_rests_foot_height_above_a_flat_floor() {
    let floor_y = 0.25;
    let ground = floor(floor_y);
    let ctx = Context::with_ground(&ground).unwrap(); // the native callback
    let mut ch = ctx.create_character(&biped()).unwrap();
    let input = standing(floor_y + 0.04); // the animation sinks the feet 6 cm
    let out = settle(&mut ch, &input);
    let foot_height = mfp::LimbDef::new(Limb::LeftFoot).foot_height;
    for limb in [Limb::LeftFoot, Limb::RightFoot] {
        let l = out.limb(limb);
        assert_eq!(l.ik_position.y, Fixed::from_f64(floor_y) + foot_height, "{limb:?}");
        assert_eq!(l.ik_position.x, input.limbs[limb.index()].foot_position.x);
        assert_eq!(l.ik_rotation, Quat::IDENTITY, "flat: no tilt");
        assert_eq!(l.contact_normal, Vec3::Y);
        assert!(l.flags.contains(LimbFlags::GROUNDED) && l.flags.contains(LimbFlags::ACTIVE));
    }

    // The same ground through the Rust trampoline gives bit-identical results.
    let ctx2 = Context::new(&ground).unwrap();
    let mut ch2 = ctx2.create_character(&biped()).unwrap();
    assert_eq!(settle(&mut ch2, &input), out);
    assert_eq!(ch2.state_hash(), ch.state_hash());
}

#[test]
fn a_foot_takes_the_pitch_of_a_20_degree_slope() {
    // A plane through the origin rising toward +z (the feet's forward) by
    // 20 degrees: its normal is (0, cos 20, -sin 20), its height y = z tan 20.
    let slope = 20f64.to_radians();
    let mut ground = Ground::new().unwrap();
    ground.add_plane(Vec3::ZERO, Vec3::from_f64(0.0, slope.cos(), -slope.sin()), 0).unwrap();
    let ctx = Context::new(ground).unwrap(); // the context owns its ground
    let mut ch = ctx.create_character(&biped()).unwrap();
    let out = settle(&mut ch, &standing(0.02));
    for limb in [Limb::LeftFoot, Limb::RightFoot] {
        let l = out.limb(limb);
        assert!(l.flags.contains(LimbFlags::TOE_HIT), "{limb:?}");
        let forward = rotate(l.ik_rotation, [0.0, 0.0, 1.0]);
        let pitch = forward[1].atan2((forward[0] * forward[0] + forward[2] * forward[2]).sqrt()).to_degrees();
        assert!((pitch - 20.0).abs() < 0.1, "{limb:?}: pitch {pitch} degrees");
        let side = rotate(l.ik_rotation, [1.0, 0.0, 0.0]);
        assert!(side[1].abs() < 0.1f64.to_radians().sin(), "{limb:?}: no roll on a slope along z ({side:?})");
    }
}

/// A limb's foot_radius reaches the ground as each ray's radius: the sphere's
/// centre stops the radius above the floor, its contact straight below, and
/// the ankle still rests foot_height above the floor.
#[test]
fn a_sphere_foot_stops_its_radius_above_the_floor() {
    let floor_y = 0.25;
    let ground = floor(floor_y);
    let radius = Fixed::from_f64(0.03);
    let mut seen = Vec::new();
    let ctx = Context::new(|rays: &[mfp::Ray], hits: &mut [mfp::Hit]| {
        ground.raycast(rays, hits);
        seen.extend(rays.iter().zip(hits.iter()).map(|(r, h)| (*r, *h)));
        Ok(())
    })
    .unwrap();
    let legs = [Limb::LeftFoot, Limb::RightFoot].map(|limb| mfp::LimbDef { foot_radius: radius, ..mfp::LimbDef::new(limb) });
    let mut ch = ctx.create_character(&mfp::CharacterDef::new(legs.to_vec())).unwrap();
    let input = standing(floor_y + 0.04);
    let out = settle(&mut ch, &input);
    for limb in [Limb::LeftFoot, Limb::RightFoot] {
        assert_eq!(out.limb(limb).ik_position.y, Fixed::from_f64(floor_y) + legs[0].foot_height, "{limb:?}");
    }
    drop(ch);
    drop(ctx);
    assert!(!seen.is_empty());
    for (ray, hit) in seen {
        assert_eq!(ray.radius, radius, "every ray carries the limb's foot_radius");
        assert!(hit.is_hit());
        assert_eq!(hit.distance, ray.origin.y - Fixed::from_f64(floor_y) - radius, "the centre stops r above the floor");
        assert_eq!(hit.point, Vec3::new(ray.origin.x, Fixed::from_f64(floor_y), ray.origin.z), "the contact below it");
    }
}
