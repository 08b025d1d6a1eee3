//! The trace's hashes and canonical hit points (tools/trace/trace_io.h):
//! XXH64 over every field, little-endian, in struct order.
use mfp::{FrameOutput, Quat, Ray, Vec3};

use super::xxh64::xxh64;

#[derive(Default)]
struct Bytes(Vec<u8>);

impl Bytes {
    fn i32(&mut self, v: i32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn vec3(&mut self, v: Vec3) {
        [v.x, v.y, v.z].iter().for_each(|c| self.i32(c.raw()));
    }
    fn quat(&mut self, q: Quat) {
        [q.x, q.y, q.z, q.w].iter().for_each(|c| self.i32(c.raw()));
    }
}

pub fn rays_hash(rays: &[Ray]) -> u64 {
    let mut b = Bytes::default();
    for r in rays {
        b.vec3(r.origin);
        b.vec3(r.direction);
        b.i32(r.max_distance.raw());
        b.i32(r.radius.raw());
        b.i32(r.layer_mask as i32);
        [r.character, r.limb, r.kind, r.from_plant].iter().for_each(|&v| b.i32(v));
    }
    xxh64(&b.0, 0)
}

pub fn output_hash(f: &FrameOutput) -> u64 {
    let mut b = Bytes::default();
    b.vec3(f.pelvis_offset);
    for x in &f.limbs {
        b.vec3(x.ik_position);
        b.quat(x.ik_rotation);
        b.vec3(x.hint_position);
        b.i32(x.ik_weight.raw());
        b.i32(x.plant_weight.raw());
        b.i32(x.flags.bits());
        b.vec3(x.contact_point);
        b.vec3(x.contact_normal);
        b.quat(x.thigh_rotation);
        b.quat(x.calf_rotation);
        b.vec3(x.knee_solved);
    }
    b.quat(f.body_rotation);
    xxh64(&b.0, 0)
}

/// Per component origin + direction * distance, the product rounded half
/// away from zero and the sum saturated (trace_canonical_point), in i64.
pub fn canonical_point(ray: &Ray, distance: i32) -> Vec3 {
    let component = |o: mfp::Fixed, d: mfp::Fixed| {
        let product = d.raw() as i64 * distance as i64;
        let rounded = if product >= 0 { (product + 32768) / 65536 } else { -((-product + 32768) / 65536) };
        let sum = (o.raw() as i64 + rounded).clamp(i32::MIN as i64, i32::MAX as i64);
        mfp::Fixed::from_raw(sum as i32)
    };
    let (o, d) = (ray.origin, ray.direction);
    Vec3::new(component(o.x, d.x), component(o.y, d.y), component(o.z, d.z))
}
