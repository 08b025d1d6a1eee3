//! A biped standing still, and a rotation in doubles, shared by the behaviour tests.
#![allow(dead_code)]
use mfp::{Character, CharacterDef, Fixed, FrameInput, Limb, LimbDef, Quat, Vec3};

/// Two feet with the library's defaults.
pub fn biped() -> CharacterDef {
    CharacterDef::new(vec![LimbDef::new(Limb::LeftFoot), LimbDef::new(Limb::RightFoot)])
}

/// A sixtieth of a second with the feet at `foot_y`, 0.2 m apart, legs
/// slightly bent, the root 1 m above them.
pub fn standing(foot_y: f64) -> FrameInput {
    let mut input = FrameInput::new(Fixed::from_f64(1.0 / 60.0));
    input.root_position = Vec3::from_f64(0.0, foot_y + 1.0, 0.0);
    for (limb, x) in [(Limb::LeftFoot, -0.1), (Limb::RightFoot, 0.1)] {
        let pose = input.limb_mut(limb);
        pose.foot_position = Vec3::from_f64(x, foot_y, 0.0);
        pose.foot_rotation = Quat::IDENTITY;
        pose.knee_position = Vec3::from_f64(x, foot_y + 0.5, 0.05);
        pose.hip_position = Vec3::from_f64(x, foot_y + 1.0, 0.0);
    }
    input
}

/// A flat floor at `y` as a closure-free raycaster: a `Ground`.
pub fn floor(y: f64) -> mfp::Ground {
    let mut g = mfp::Ground::new().unwrap();
    g.add_plane(Vec3::from_f64(0.0, y, 0.0), Vec3::Y, 0).unwrap();
    g
}

/// Steps `ch` five frames standing at 0.05 on its context's raycaster, so
/// that its state is not the initial one.
pub fn warm(ch: &mut Character<'_>) {
    for _ in 0..5 {
        ch.step(&standing(0.05)).unwrap();
    }
}

/// v rotated by the unit quaternion q, in doubles.
pub fn rotate(q: Quat, v: [f64; 3]) -> [f64; 3] {
    let [x, y, z, w] = q.to_f64();
    let n = (x * x + y * y + z * z + w * w).sqrt();
    let (x, y, z, w) = (x / n, y / n, z / n, w / n);
    let t = [2.0 * (y * v[2] - z * v[1]), 2.0 * (z * v[0] - x * v[2]), 2.0 * (x * v[1] - y * v[0])];
    [
        v[0] + w * t[0] + (y * t[2] - z * t[1]),
        v[1] + w * t[1] + (z * t[0] - x * t[2]),
        v[2] + w * t[2] + (x * t[1] - y * t[0]),
    ]
}
