//! FrameOutput::body_rotation through the binding (PelvisDef::align_body), held to the geometry
//! of a quadruped standing on a slope: the body turns the legs' up onto the slope's normal, at
//! most align_speed a second and at most align_limit in all; a biped, or alignment off, stays
//! upright.
mod common;

use common::rotate;
use mfp::{CharacterDef, Context, Fixed, FrameInput, FrameOutput, Ground, Limb, LimbDef, PelvisDef, Quat, Vec3};

/// A plane through the origin rising toward +z by `degrees`: normal (0, cos, -sin), height
/// y = z tan.
fn slope(degrees: f64) -> Ground {
    let a = degrees.to_radians();
    let mut ground = Ground::new().unwrap();
    ground.add_plane(Vec3::ZERO, Vec3::from_f64(0.0, a.cos(), -a.sin()), 0).unwrap();
    ground
}

/// Feet 0.4 m behind the root, hands 0.4 m ahead, left and right 0.15 m to each side, every
/// ankle 5 cm over the slope with its knee and hip straight above; dt 1/60 s.
fn standing_on(degrees: f64, limbs: &[Limb]) -> FrameInput {
    let mut input = FrameInput::new(Fixed::from_f64(1.0 / 60.0));
    input.root_position = Vec3::from_f64(0.0, 0.7, 0.0);
    for &limb in limbs {
        let x = if matches!(limb, Limb::LeftFoot | Limb::LeftHand) { -0.15 } else { 0.15 };
        let z = if matches!(limb, Limb::LeftHand | Limb::RightHand) { 0.4 } else { -0.4 };
        let y = z * degrees.to_radians().tan() + 0.05;
        let pose = input.limb_mut(limb);
        pose.foot_position = Vec3::from_f64(x, y, z);
        pose.foot_rotation = Quat::IDENTITY;
        pose.knee_position = Vec3::from_f64(x, y + 0.3, z + 0.05);
        pose.hip_position = Vec3::from_f64(x, y + 0.6, z);
    }
    input
}

/// Each output of `frames` steps of a character with `limbs` on the slope.
fn run(degrees: f64, limbs: &[Limb], pelvis: PelvisDef, frames: usize) -> Vec<FrameOutput> {
    let ground = slope(degrees);
    let ctx = Context::with_ground(&ground).unwrap();
    let def = CharacterDef { pelvis, ..CharacterDef::new(limbs.iter().map(|&l| LimbDef::new(l)).collect()) };
    let mut ch = ctx.create_character(&def).unwrap();
    let input = standing_on(degrees, limbs);
    (0..frames).map(|_| ch.step(&input).unwrap()).collect()
}

const QUADRUPED: [Limb; 4] = [Limb::LeftFoot, Limb::RightFoot, Limb::LeftHand, Limb::RightHand];
/// Alignment on, at mfp.h's defaults: 90 deg/s, at most 30 degrees.
fn aligned() -> PelvisDef {
    PelvisDef { align_body: true, ..PelvisDef::default() }
}

/// The rotation's angle in degrees.
fn angle(q: Quat) -> f64 {
    let [x, y, z, w] = q.to_f64();
    2.0 * (w.abs() / (x * x + y * y + z * z + w * w).sqrt()).acos().to_degrees()
}

/// The angle in degrees between two directions.
fn between(a: [f64; 3], b: [f64; 3]) -> f64 {
    let dot: f64 = (0..3).map(|i| a[i] * b[i]).sum();
    let len = |v: [f64; 3]| v.iter().map(|c| c * c).sum::<f64>().sqrt();
    (dot / (len(a) * len(b))).clamp(-1.0, 1.0).acos().to_degrees()
}

/// Where the body rotation takes the legs' up (+y).
fn turned_up(out: &FrameOutput) -> [f64; 3] {
    rotate(out.body_rotation, [0.0, 1.0, 0.0])
}

#[test]
fn a_quadruped_on_a_slope_turns_its_up_onto_the_slope_normal() {
    let out = run(20.0, &QUADRUPED, aligned(), 60); // 1 s: 20 degrees at 90 deg/s take 0.22 s
    let last = out.last().unwrap();
    let normal = [0.0, 20f64.to_radians().cos(), -20f64.to_radians().sin()];
    assert!(between(turned_up(last), normal) < 0.01, "up turned to {:?}", turned_up(last));
    let turned = angle(last.body_rotation);
    assert!((turned - 20.0).abs() < 0.01, "the shortest turn: {turned} degrees");
    assert_eq!(out[out.len() - 2].body_rotation, last.body_rotation, "settled exactly");
}

#[test]
fn the_body_turns_at_most_align_speed() {
    let out = run(20.0, &QUADRUPED, aligned(), 3);
    // mfp.h: a turn of 4 atan(a / 4) a step, a = align_speed * dt in radians (dt as Q16.16 holds it).
    let a = (90.0 * Fixed::from_f64(1.0 / 60.0).to_f64()).to_radians();
    let step = (4.0 * (a / 4.0).atan()).to_degrees();
    assert!(step <= a.to_degrees() && step > 0.999 * a.to_degrees());
    for (k, o) in out.iter().enumerate() {
        let turned = angle(o.body_rotation);
        assert!((turned - step * (k + 1) as f64).abs() < 0.01, "step {k}: {turned} degrees, {step} a step");
        let up = turned_up(o);
        assert!(up[0].abs() < 1e-4 && up[2] < 0.0, "step {k}: toward the slope's normal, up {up:?}");
    }
}

#[test]
fn the_body_turns_at_most_align_limit() {
    let out = run(40.0, &QUADRUPED, aligned(), 60);
    let last = out.last().unwrap();
    assert!((angle(last.body_rotation) - 30.0).abs() < 0.01, "{} degrees", angle(last.body_rotation));
    let toward = [0.0, 30f64.to_radians().cos(), -30f64.to_radians().sin()];
    assert!(between(turned_up(last), toward) < 0.01, "30 degrees toward the normal: {:?}", turned_up(last));
}

#[test]
fn a_biped_or_alignment_off_stays_upright() {
    let biped = [Limb::LeftFoot, Limb::RightFoot];
    assert!(run(20.0, &biped, aligned(), 30).iter().all(|o| o.body_rotation == Quat::IDENTITY), "two limbs grounded");
    let off = PelvisDef { align_body: false, ..aligned() };
    assert!(run(20.0, &QUADRUPED, off, 30).iter().all(|o| o.body_rotation == Quat::IDENTITY), "align_body off");
}
