//! Safe Rust binding of **mfp**, deterministic foot placement: a C++17 core
//! in Q16.16 fixed point behind the stable C ABI of `capi/include/mfp.h`
//! (the raw declarations are the `mfp-sys` crate, re-exported as [`sys`]).
//!
//! A [`Context`] owns a [`Raycaster`] (a closure, or the reference
//! [`Ground`]) or none; [`Character`]s borrow their context, or the context
//! owns them ([`CharacterId`]); each [`Character::step`] casts its rays in
//! one call and returns where the feet go. [`Character::step_with`] casts
//! them with a raycaster passed per call, and [`Context::step_begin`] hands
//! them to the engine and takes the hits back ([`OpenStep`]). Every number
//! is a [`Fixed`]; the same inputs give bit-identical outputs everywhere,
//! on every stepping path. Failures are [`Error`]s named by the library's
//! status. A context, with the characters it owns, is `Send`.
//!
//! ```
//! use mfp::{CharacterDef, Context, Fixed, FrameInput, Ground, Limb, LimbDef, Quat, Vec3};
//!
//! let mut ground = Ground::new()?;
//! ground.add_plane(Vec3::ZERO, Vec3::Y, 0)?;
//! let ctx = Context::new(&ground)?;
//!
//! let def = CharacterDef::new(vec![LimbDef::new(Limb::LeftFoot), LimbDef::new(Limb::RightFoot)]);
//! let mut biped = ctx.create_character(&def)?;
//!
//! let mut input = FrameInput::new(Fixed::from_f64(1.0 / 60.0));
//! input.root_position = Vec3::from_f64(0.0, 1.0, 0.0);
//! for (limb, x) in [(Limb::LeftFoot, -0.1), (Limb::RightFoot, 0.1)] {
//!     let pose = input.limb_mut(limb);
//!     pose.foot_position = Vec3::from_f64(x, 0.08, 0.0);
//!     pose.foot_rotation = Quat::IDENTITY;
//!     pose.knee_position = Vec3::from_f64(x, 0.55, 0.05);
//!     pose.hip_position = Vec3::from_f64(x, 1.0, 0.0);
//! }
//! for _ in 0..30 {
//!     let out = biped.step(&input)?;
//!     let left = out.limb(Limb::LeftFoot);
//!     assert!(left.flags.contains(mfp::LimbFlags::GROUNDED));
//! }
//! // Half a second later the foot is fully placed, 0.1 m above the floor.
//! let out = biped.step(&input)?;
//! assert_eq!(out.limb(Limb::LeftFoot).ik_weight, Fixed::ONE);
//! assert_eq!(out.limb(Limb::LeftFoot).ik_position.y, Fixed::from_f64(0.1));
//! # Ok::<(), mfp::Error>(())
//! ```
#![warn(missing_docs)]

/// The raw C ABI of `capi/include/mfp.h` (the `mfp-sys` crate).
pub use mfp_sys as sys;

mod character;
mod character_def;
mod character_id;
mod context;
mod error;
mod fixed;
mod frame;
mod ground;
mod limb;
mod limb_def;
mod open_step;
mod raycast;
mod step_with;
mod two_bone;
mod vector;

pub use character::Character;
pub use character_def::{CharacterDef, PelvisDef};
pub use character_id::CharacterId;
pub use context::Context;
pub use error::{status_name, Error, Result};
pub use fixed::Fixed;
pub use frame::{DebugRay, FrameInput, FrameOutput, LimbFlags, LimbOutput, LimbPose};
pub use ground::Ground;
pub use limb::{Limb, RayKind, TransitionCurve};
pub use limb_def::LimbDef;
pub use open_step::OpenStep;
pub use raycast::{Hit, RaycastError, Raycaster, Ray};
pub use two_bone::{solve_two_bone, TwoBoneInput, TwoBoneOutput};
pub use vector::{Quat, Vec3};

/// README.md's examples, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeExamples;

/// The version of the library actually linked: MAJOR << 16 | MINOR << 8 | PATCH.
pub fn version() -> u32 {
    // SAFETY: no arguments, no state.
    unsafe { sys::mfp_version() }
}
