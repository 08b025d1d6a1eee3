//! An engine frame with mfp, in Rust: the worked example of docs/INTEGRATION.md. The scene is the
//! C example's: a floor, a 10 cm step under the left foot, a crate lid under the right one on a
//! layer the feet ignore, and an idle pose authored on flat ground at the step's height. The
//! engine casts mfp's rays with its own physics (a plain function as the raycaster). Each frame:
//! sample the animation, hand mfp the pose, step, then apply the outputs (the pelvis first, then
//! each leg from the thigh down).
use mfp::{
    CharacterDef, Context, Fixed, FrameInput, FrameOutput, Hit, Limb, LimbDef, PelvisDef, Quat, Ray, RaycastError, Vec3,
};

const GROUND_LAYER: u32 = 0;
const DEBRIS_LAYER: u32 = 3; // loose props: feet must not stand on them
const LIMB_OF_LEG: [Limb; 2] = [Limb::LeftFoot, Limb::RightFoot];

// The engine's maths: vectors, and quaternions (x, y, z, w) where q * v * conj(q) rotates v.
type V = [f64; 3];
type Q = [f64; 4];

fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn scale(a: V, s: f64) -> V {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn cross(a: V, b: V) -> V {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn mul(a: Q, b: Q) -> Q {
    let ([ax, ay, az, aw], [bx, by, bz, bw]) = (a, b);
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}
fn inverse(q: Q) -> Q {
    [-q[0], -q[1], -q[2], q[3]]
}
fn rotate(q: Q, v: V) -> V {
    let u = [q[0], q[1], q[2]];
    let t = scale(cross(u, v), 2.0);
    add(add(v, scale(t, q[3])), cross(u, t))
}

// Engine numbers to mfp's Q16.16 and back: exact, bit for bit, on every platform.
fn to_mfp(v: V) -> Vec3 {
    Vec3::from_f64(v[0], v[1], v[2])
}
fn to_mfp_quat(q: Q) -> Quat {
    Quat::from_f64(q[0], q[1], q[2], q[3])
}

// The engine's physics: horizontal surfaces (the tops of things), each on a layer, each with a
// velocity (m/s: a moving platform's; zero for static things).
struct Surface {
    x: (f64, f64),
    z: (f64, f64),
    y: f64,
    layer: u32,
    velocity: V,
}

const WORLD: [Surface; 3] = [
    Surface { x: (0.0, 2.0), z: (-2.0, 2.0), y: 0.0, layer: GROUND_LAYER, velocity: [0.0; 3] }, // the floor
    Surface { x: (-2.0, 0.0), z: (-2.0, 2.0), y: 0.1, layer: GROUND_LAYER, velocity: [0.0; 3] }, // the step
    Surface { x: (0.05, 0.3), z: (-0.3, 0.4), y: 0.05, layer: DEBRIS_LAYER, velocity: [0.0; 3] }, // a crate lid
];

/// What the engine's cast found: how far the centre travelled, the contact on the surface, the
/// normal from the contact toward the centre, the surface's velocity.
struct Contact {
    distance: f64,
    point: V,
    normal: V,
    velocity: V,
}

/// The engine's sphere cast (a ray cast when `radius` is 0): the nearest surface within
/// `max_distance` on a layer in `layer_mask` that a sphere of `radius`, swept from `origin` along
/// `direction`, touches, on a top's face or, centred past its rim, on the rim. Exact for this
/// engine's casts, which go straight down or up.
fn physics_cast(origin: V, direction: V, max_distance: f64, radius: f64, layer_mask: u32) -> Option<Contact> {
    let mut nearest: Option<Contact> = None;
    for s in WORLD.iter().filter(|s| layer_mask & (1 << s.layer) != 0 && direction[1] != 0.0) {
        let through = (s.y - origin[1]) / direction[1]; // where the centre crosses the top's plane
        let centre = add(origin, scale(direction, through));
        let rim = [centre[0].clamp(s.x.0, s.x.1), s.y, centre[2].clamp(s.z.0, s.z.1)];
        let gap2 = (centre[0] - rim[0]).powi(2) + (centre[2] - rim[2]).powi(2);
        if gap2 > radius * radius {
            continue; // the sphere passes beside the top
        }
        let t = through - (radius * radius - gap2).sqrt() / direction[1].abs();
        if !(0.0..=max_distance).contains(&t) || nearest.as_ref().is_some_and(|n| t >= n.distance) {
            continue;
        }
        let normal = if radius > 0.0 { sub(add(origin, scale(direction, t)), rim) } else { [0.0, -direction[1].signum(), 0.0] };
        nearest = Some(Contact { distance: t, point: rim, normal, velocity: s.velocity });
    }
    nearest
}

// excerpt: raycast
/// mfp's raycaster: every ray of the step in one call, each to the engine's query as a sphere
/// cast of the ray's radius (the limb's foot_radius; 0 is a plain ray cast).
fn raycast(rays: &[Ray], hits: &mut [Hit]) -> Result<(), RaycastError> {
    for (ray, hit) in rays.iter().zip(hits.iter_mut()) {
        let (origin, direction) = (ray.origin.to_f64(), ray.direction.to_f64());
        let found = physics_cast(origin, direction, ray.max_distance.to_f64(), ray.radius.to_f64(), ray.layer_mask);
        if let Some(c) = found {
            *hit = Hit {
                hit: 1,
                distance: Fixed::from_f64(c.distance), // how far the sphere's centre went
                point: to_mfp(c.point),                // the contact, on the surface
                normal: to_mfp(c.normal),              // facing the ray's origin; any length
                surface_velocity: to_mfp(c.velocity),  // the hit body's: a planted foot rides along
            };
        } // else: hits start as misses
    }
    Ok(()) // an Err fails the step (mfp::Error::Callback), and nothing changes
}
// excerpt end

// The engine's skeleton: world-space joints, as sampled from the animation.
struct Leg {
    hip: V,
    knee: V,
    ankle: V,
    toe: V,
    foot_rotation: Q, // the foot bone's world rotation
}

struct Skeleton {
    root: V,
    root_rotation: Q,
    pelvis: V,
    legs: [Leg; 2], // left (-x), right (+x)
}

/// The animation: hips 0.95 m above the root (on the step's top), ankles 0.1 m, knees bent a
/// little forward (+z), toes 15 cm ahead.
fn sample_animation() -> Skeleton {
    let identity = [0.0, 0.0, 0.0, 1.0];
    let leg = |x: f64| Leg {
        hip: [x, 1.05, 0.0],
        knee: [x, 0.62, 0.06],
        ankle: [x, 0.2, 0.0],
        toe: [x, 0.12, 0.15],
        foot_rotation: identity,
    };
    Skeleton { root: [0.0, 0.1, 0.0], root_rotation: identity, pelvis: [0.0, 1.05, 0.0], legs: [leg(-0.1), leg(0.1)] }
}

fn fill_input(s: &Skeleton, input: &mut FrameInput) {
    input.root_position = to_mfp(s.root);
    input.root_rotation = to_mfp_quat(s.root_rotation);
    for (leg, limb) in s.legs.iter().zip(LIMB_OF_LEG) {
        let pose = input.limb_mut(limb);
        pose.foot_position = to_mfp(leg.ankle);
        pose.foot_rotation = to_mfp_quat(leg.foot_rotation);
        pose.knee_position = to_mfp(leg.knee);
        pose.hip_position = to_mfp(leg.hip);
    }
}

fn apply_outputs(out: &FrameOutput, s: &mut Skeleton) {
    let offset = out.pelvis_offset.to_f64(); // 1. the pelvis, which carries the legs
    s.pelvis = add(s.pelvis, offset);
    for leg in &mut s.legs {
        for joint in [&mut leg.hip, &mut leg.knee, &mut leg.ankle, &mut leg.toe] {
            *joint = add(*joint, offset);
        }
    }
    for (leg, limb) in s.legs.iter_mut().zip(LIMB_OF_LEG) {
        // 2. each leg from the top down: world deltas on the FK bones; the foot's new world rotation
        let o = out.limb(limb);
        let knee = add(leg.hip, rotate(o.thigh_rotation.to_f64(), sub(leg.knee, leg.hip)));
        let ankle = add(knee, rotate(o.calf_rotation.to_f64(), sub(leg.ankle, leg.knee)));
        let foot = o.ik_rotation.to_f64();
        leg.toe = add(ankle, rotate(mul(foot, inverse(leg.foot_rotation)), sub(leg.toe, leg.ankle)));
        (leg.knee, leg.ankle, leg.foot_rotation) = (knee, ankle, foot);
    }
}

fn main() -> Result<(), mfp::Error> {
    // excerpt: create
    let context = Context::new(raycast)?; // any FnMut(&[Ray], &mut [Hit]), or a Ground
    let legs = LIMB_OF_LEG.map(|limb| LimbDef {
        foot_height: Fixed::from_f64(0.1),
        foot_length: Fixed::from_f64(0.15),
        extra_ray_distance: Fixed::from_f64(0.25),
        solve_leg: true,
        foot_radius: Fixed::from_f64(0.02), // cast 2 cm spheres: no falling through gaps
        ..LimbDef::new(limb) // forward +z, up +y
    });
    let pelvis = PelvisDef { adjust_vertically: true, max_leg_length: Fixed::from_f64(0.85), ..PelvisDef::default() };
    let def = CharacterDef { layer_mask: 1 << GROUND_LAYER, pelvis, limbs: legs.to_vec() };
    let mut hero = context.create_character(&def)?;
    // excerpt end

    let mut input = FrameInput::new(Fixed::from_raw(Fixed::ONE.raw() / 60));
    let mut frame = || -> Result<(Skeleton, FrameOutput), mfp::Error> {
        let mut skeleton = sample_animation();
        fill_input(&skeleton, &mut input);
        let output = hero.step(&input)?; // Err(mfp::Error), and then nothing changed
        apply_outputs(&output, &mut skeleton);
        Ok((skeleton, output))
    };
    let mut last = frame()?;
    for _ in 1..60 {
        last = frame()?;
    }
    let (skeleton, output) = last;

    let placed = |limb| output.limb(limb).ik_position.y.to_f64();
    println!(
        "placed: pelvis_offset_y={:.4} left_ankle_y={:.4} right_ankle_y={:.4}",
        output.pelvis_offset.y.to_f64(),
        placed(Limb::LeftFoot),
        placed(Limb::RightFoot)
    );
    let [left, right] = &skeleton.legs;
    println!(
        "skeleton: pelvis_y={:.4} left_ankle_y={:.4} right_ankle_y={:.4} left_toe_y={:.4} right_toe_y={:.4}",
        skeleton.pelvis[1], left.ankle[1], right.ankle[1], left.toe[1], right.toe[1]
    );
    Ok(())
}
