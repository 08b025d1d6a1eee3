//! Little-endian reading of a trace (tools/trace/trace_io.h's decoders):
//! running past the end sets `failed` and reads zeros, as in C.
use mfp::sys;
use mfp::{Fixed, LimbDef, PelvisDef, Quat, Vec3};

pub struct Reader {
    pub data: Vec<u8>,
    pub pos: usize,
    /// The readable end (the trailer excluded once checked).
    pub end: usize,
    pub failed: bool,
}

impl Reader {
    pub fn new(data: Vec<u8>) -> Reader {
        let end = data.len();
        Reader { data, pos: 0, end, failed: false }
    }

    fn get(&mut self, bytes: usize) -> u64 {
        if self.failed || self.end - self.pos < bytes {
            self.failed = true;
            return 0;
        }
        let v = self.data[self.pos..self.pos + bytes].iter().rev().fold(0u64, |v, &b| v << 8 | b as u64);
        self.pos += bytes;
        v
    }

    pub fn u8(&mut self) -> u32 {
        self.get(1) as u32
    }
    pub fn u16(&mut self) -> u32 {
        self.get(2) as u32
    }
    pub fn u32(&mut self) -> u32 {
        self.get(4) as u32
    }
    pub fn u64(&mut self) -> u64 {
        self.get(8)
    }
    pub fn i32(&mut self) -> i32 {
        self.get(4) as u32 as i32
    }
    pub fn fixed(&mut self) -> Fixed {
        Fixed::from_raw(self.i32())
    }
    pub fn vec3(&mut self) -> Vec3 {
        Vec3::new(self.fixed(), self.fixed(), self.fixed())
    }
    pub fn quat(&mut self) -> Quat {
        Quat::new(self.fixed(), self.fixed(), self.fixed(), self.fixed())
    }

    /// 33 i32 (trace format 2): every field of mfp_limb_def after struct_size, in order.
    pub fn limb_def(&mut self) -> Option<LimbDef> {
        let mut d = LimbDef::new(mfp::Limb::LeftFoot).to_raw();
        d.limb = self.i32();
        d.plant_foot = self.i32();
        d.disable_plant_distance = self.i32();
        d.disable_plant_angle = self.i32();
        d.forward = self.raw_vec3();
        d.up = self.raw_vec3();
        d.ik_hint_offset = self.raw_vec3();
        for field in [
            &mut d.foot_offset_distance,
            &mut d.foot_length,
            &mut d.foot_half_width,
            &mut d.foot_height,
            &mut d.foot_rotation_limit,
            &mut d.transition_time,
            &mut d.extra_ray_distance,
            &mut d.auto_extra_ray_distance,
            &mut d.foot_ground_threshold,
            &mut d.extra_ray_distance_min,
            &mut d.extra_ray_distance_max,
            &mut d.debug_rays,
            &mut d.solve_leg,
            &mut d.leg_soften,
            &mut d.foot_radius,
            &mut d.height_smoothing_time,
            &mut d.rotation_smoothing_time,
            &mut d.sole_on_slope,
            &mut d.disable_plant_speed,
            &mut d.transition_curve,
        ] {
            *field = self.i32();
        }
        LimbDef::try_from(d).ok()
    }

    fn raw_vec3(&mut self) -> sys::mfp_vec3 {
        sys::mfp_vec3 { x: self.i32(), y: self.i32(), z: self.i32() }
    }

    /// 10 i32: 1.x's adjust_vertically, damp, max, min, speed, then 2.0's max_offset,
    /// damp_time, align_body, align_speed, align_limit.
    pub fn pelvis_def(&mut self) -> Option<PelvisDef> {
        let mut d = PelvisDef::default().to_raw();
        for field in [
            &mut d.adjust_vertically,
            &mut d.damp,
            &mut d.max_leg_length,
            &mut d.min_leg_length,
            &mut d.adjust_speed,
            &mut d.max_offset,
            &mut d.damp_time,
            &mut d.align_body,
            &mut d.align_speed,
            &mut d.align_limit,
        ] {
            *field = self.i32();
        }
        PelvisDef::try_from(d).ok()
    }
}
