//! Replays a golden trace through the safe API, as tools/trace/replay.c does
//! through the C ABI, on each stepping path ([`Path`]): the recorded hits
//! come back as the raycaster's (or the engine's) answer, and every frame's
//! output, state and rays hash must match.
use std::sync::{Arc, Mutex, MutexGuard};

use mfp::{Character, CharacterDef, Context, Error, FrameInput, FrameOutput, Hit, Limb, Ray, RaycastError};

use super::hashes::{canonical_point, output_hash, rays_hash};
use super::reader::Reader;
use super::xxh64::xxh64;

/// How a replay steps its characters; every path must give the recorded
/// outputs and state hashes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Path {
    /// A context with a stored raycaster (the trampoline):
    /// `Character::step` and `Context::step_many`.
    Callback,
    /// A context without a raycaster: `Context::step_begin`, the recorded
    /// hits to `OpenStep::end`, a recorded callback failure as
    /// `OpenStep::cancel` (tools/trace/replay.c --two-phase).
    TwoPhase,
    /// Characters owned by a context without a raycaster, stepped by view:
    /// `Character::step_with` and `Context::step_many_with`.
    StepWith,
}

/// Every stepping path.
pub const PATHS: [Path; 3] = [Path::Callback, Path::TwoPhase, Path::StepWith];

const MAGIC: u32 = 0x5450_464D;
/// Trace format 2: ABI 2.0's limb definitions, rays and hits.
const VERSION: u32 = 2;
const MAX_CHARACTERS: u32 = 64;

/// The stream and the callback record being replayed, shared by the
/// replayer and its raycaster closure (never locked across a step).
struct Replay {
    input: Reader,
    frame: u32,
    result: i32,
    ray_count: u32,
    rays_hash: u64,
    called: u32,
    failure: Option<String>,
}

impl Replay {
    fn fail(&mut self, why: &str, character: i64) {
        if self.failure.is_none() {
            self.failure = Some(format!("frame {}, character {character}: {why}", self.frame));
        }
    }

    fn read_record(&mut self) {
        self.result = self.input.i32();
        self.ray_count = self.input.u32();
        self.rays_hash = self.input.u64();
        self.called = 0;
    }

    /// One recorded hit for `ray` (trace_get_hit): 0 a miss, 1 a canonical
    /// hit (distance, normal; static ground), 2 every field raw; None for an
    /// unknown kind.
    fn hit(&mut self, ray: &Ray) -> Option<Hit> {
        let r = &mut self.input;
        Some(match r.u8() {
            0 => Hit::MISS,
            1 => {
                let distance = r.fixed();
                let point = canonical_point(ray, distance.raw());
                Hit { hit: 1, distance, point, normal: r.vec3(), surface_velocity: mfp::Vec3::ZERO }
            }
            2 => Hit {
                hit: r.i32(),
                distance: r.fixed(),
                point: r.vec3(),
                normal: r.vec3(),
                surface_velocity: r.vec3(),
            },
            _ => return None,
        })
    }

    fn raycast(&mut self, rays: &[Ray], hits: &mut [Hit]) -> Result<(), RaycastError> {
        self.called += 1;
        if rays.len() as u32 != self.ray_count {
            self.fail("the library cast a different number of rays", -1);
            return Err(RaycastError::new());
        }
        if rays_hash(rays) != self.rays_hash {
            self.fail("the library cast different rays", -1);
            return Err(RaycastError::new());
        }
        for (ray, hit) in rays.iter().zip(hits.iter_mut()) {
            match self.hit(ray) {
                Some(h) => *hit = h,
                None => {
                    self.fail("bad hit record", -1);
                    return Err(RaycastError::new());
                }
            }
        }
        RaycastError::with_code(self.result).map_or(Ok(()), Err)
    }

    fn check_step(&mut self, got: Result<(), Error>, character: i64) {
        let want = self.input.i32();
        if self.failure.is_some() {
            return;
        }
        if (self.called == 1) != (self.ray_count > 0) || self.called > 1 {
            return self.fail("the raycast callback was not called as recorded", character);
        }
        let got = got.err().map_or(0, Error::status);
        if got != want {
            let why = format!("step returned {}, recorded {}", mfp::status_name(got), mfp::status_name(want));
            self.fail(&why, character);
        }
    }
}

fn flag(v: i32) -> Option<bool> {
    matches!(v, 0 | 1).then_some(v == 1)
}

/// One run-time call record, applied to its character.
fn apply_call(state: &Mutex<Replay>, chars: &mut [Character<'_>], slots: &mut [Vec<u8>]) {
    let mut r = lock(state);
    let (op, c) = (r.input.u8(), r.input.u8() as usize);
    let Some(ch) = chars.get_mut(c) else { return r.fail("a call names no character", c as i64) };
    let result: Option<mfp::Result<()>> = match op {
        1 | 3 | 4 | 5 => {
            let (limb, value) = (Limb::try_from(r.input.i32()), r.input.i32());
            limb.ok().and_then(|limb| match op {
                1 => flag(value).map(|active| ch.set_limb_active(limb, active)),
                3 => Some(ch.enable_plant(limb, mfp::Fixed::from_raw(value))),
                4 => Some(ch.disable_plant(limb, mfp::Fixed::from_raw(value))),
                _ => Some(ch.set_plant_blend_weight(limb, mfp::Fixed::from_raw(value))),
            })
        }
        2 => Some(ch.set_layer_mask(r.input.u32())),
        6 => r.input.limb_def().map(|d| ch.set_limb_def(&d)),
        7 => r.input.pelvis_def().map(|d| ch.set_pelvis_def(&d)),
        8 => Some(ch.save_state().map(|bytes| slots[c] = bytes)),
        9 => Some(ch.load_state(&slots[c])),
        _ => return r.fail("unknown call", c as i64),
    };
    if result != Some(Ok(())) {
        r.fail("a recorded run-time call failed", c as i64);
    }
}

fn lock(state: &Mutex<Replay>) -> MutexGuard<'_, Replay> {
    state.lock().expect("a replay raycaster panicked")
}

/// The characters' definitions, from the trace's header.
fn read_definitions(r: &mut Reader, count: u32) -> Result<Vec<CharacterDef>, String> {
    (0..count)
        .map(|i| {
            let layer_mask = r.u32();
            let pelvis = r.pelvis_def().ok_or(format!("character {i}: bad pelvis definition"))?;
            let limb_count = r.u8();
            if !(1..=4).contains(&limb_count) {
                return Err(format!("character {i}: bad limb count"));
            }
            let limbs: Option<Vec<_>> = (0..limb_count).map(|_| r.limb_def()).collect();
            let limbs = limbs.ok_or(format!("character {i}: bad limb definition"))?;
            Ok(CharacterDef { layer_mask, pelvis, limbs })
        })
        .collect()
}

/// One recorded step of `chars` (a batch frame's, or one character's) on
/// `path`; `rays` and `hits` are the two-phase path's reused buffers.
struct Stepper<'a> {
    path: Path,
    state: &'a Mutex<Replay>,
    rays: Vec<Ray>,
    hits: Vec<Hit>,
}

impl Stepper<'_> {
    fn step(
        &mut self,
        ctx: &Context<'_>,
        batch: bool,
        chars: &mut [&mut Character<'_>],
        inputs: &[FrameInput],
        outputs: &mut [FrameOutput],
    ) -> Result<(), Error> {
        let state = self.state;
        let mut recorded = |rays: &[Ray], hits: &mut [Hit]| lock(state).raycast(rays, hits);
        match (self.path, batch, chars) {
            (Path::Callback, false, [ch]) => ch.step(&inputs[0]).map(|out| outputs[0] = out),
            (Path::Callback, _, chars) => ctx.step_many(chars, inputs, outputs),
            (Path::StepWith, false, [ch]) => ch.step_with(&inputs[0], &mut recorded).map(|out| outputs[0] = out),
            (Path::StepWith, _, chars) => ctx.step_many_with(chars, inputs, outputs, &mut recorded),
            (Path::TwoPhase, _, chars) => {
                let open = ctx.step_begin(chars, inputs, &mut self.rays)?;
                self.hits.clear();
                self.hits.resize(self.rays.len(), Hit::MISS);
                if !self.rays.is_empty() && recorded(&self.rays, &mut self.hits).is_err() {
                    open.cancel(); // the engine gives up, as the recorded callback did
                    return Err(Error::Callback);
                }
                open.end(&self.hits, outputs)
            }
        }
    }
}

/// Replays a whole trace on `path`: Ok(frames), or why it does not match.
pub fn replay(data: Vec<u8>, path: Path) -> Result<u32, String> {
    if data.len() < 8 {
        return Err("too short".into());
    }
    let body = data.len() - 8;
    if u64::from_le_bytes(data[body..].try_into().unwrap()) != xxh64(&data[..body], 0) {
        return Err("file checksum mismatch".into());
    }
    let mut input = Reader::new(data);
    input.end = body;
    if input.u32() != MAGIC {
        return Err("not a version 2 trace (no trace magic)".into());
    }
    match (input.u16(), input.u16()) {
        (VERSION, 0) => {}
        (1, _) => return Err("a version 1 trace: this replayer reads version 2 (ABI 2.0's rays and hits)".into()),
        (v, _) => return Err(format!("not a version 2 trace (version {v})")),
    }
    let (count, frames) = (input.u32(), input.u32());
    if count == 0 || count > MAX_CHARACTERS {
        return Err("bad character count".into());
    }
    let state = Arc::new(Mutex::new(Replay {
        input,
        frame: 0,
        result: 0,
        ray_count: 0,
        rays_hash: 0,
        called: 0,
        failure: None,
    }));
    let mut ctx = match path {
        Path::Callback => {
            let shared = Arc::clone(&state);
            Context::new(move |rays: &[Ray], hits: &mut [Hit]| lock(&shared).raycast(rays, hits))
        }
        Path::TwoPhase | Path::StepWith => Context::without_raycaster(),
    }
    .map_err(|e| format!("context creation failed: {e}"))?;

    let defs = read_definitions(&mut lock(&state).input, count)?;
    let created = |i: usize, e: Error| format!("character {i}: creation failed: {e}");
    let mut ids = Vec::new();
    if path == Path::StepWith {
        for (i, def) in defs.iter().enumerate() {
            ids.push(ctx.add_character(def).map_err(|e| created(i, e))?);
        }
    }
    let ctx = ctx; // from here on only shared: the characters borrow it
    let mut chars = Vec::new();
    for (i, def) in defs.iter().enumerate() {
        chars.push(match ids.get(i) {
            Some(id) => ctx.character(*id).expect("an owned character"),
            None => ctx.create_character(def).map_err(|e| created(i, e))?,
        });
    }
    let limb_sets: Vec<Vec<Limb>> = defs.iter().map(|d| d.limbs.iter().map(|l| l.limb).collect()).collect();

    let mut stepper = Stepper { path, state: &state, rays: Vec::new(), hits: Vec::new() };
    let mut slots = vec![Vec::new(); chars.len()];
    let mut inputs = vec![FrameInput::new(mfp::Fixed::ZERO); chars.len()];
    let mut outputs = vec![FrameOutput::new(); chars.len()];
    for frame in 0..frames {
        let mode = {
            let mut r = lock(&state);
            r.frame = frame;
            if r.failure.is_some() || r.input.failed {
                break;
            }
            let mode = r.input.u8();
            let calls = r.input.u16();
            drop(r);
            for _ in 0..calls {
                apply_call(&state, &mut chars, &mut slots);
            }
            let r = &mut lock(&state).input;
            for (input, limbs) in inputs.iter_mut().zip(&limb_sets) {
                *input = FrameInput::new(r.fixed());
                input.root_position = r.vec3();
                input.root_rotation = r.quat();
                for limb in Limb::ALL.iter().filter(|l| limbs.contains(l)) {
                    let pose = input.limb_mut(*limb);
                    pose.foot_position = r.vec3();
                    pose.foot_rotation = r.quat();
                    pose.knee_position = r.vec3();
                    pose.hip_position = r.vec3();
                }
            }
            mode
        };
        outputs.iter_mut().for_each(|o| *o = FrameOutput::new());
        if mode == 1 {
            lock(&state).read_record();
            let mut batch: Vec<&mut Character<'_>> = chars.iter_mut().collect();
            let got = stepper.step(&ctx, true, &mut batch, &inputs, &mut outputs);
            lock(&state).check_step(got, -1);
        } else {
            for (i, ch) in chars.iter_mut().enumerate() {
                if lock(&state).failure.is_some() {
                    break;
                }
                lock(&state).read_record();
                let got = stepper.step(&ctx, false, &mut [ch], &inputs[i..=i], &mut outputs[i..=i]);
                lock(&state).check_step(got, i as i64);
            }
        }
        let mut r = lock(&state);
        for (i, ch) in chars.iter().enumerate() {
            if r.failure.is_some() {
                break;
            }
            let (want_output, want_state) = (r.input.u64(), r.input.u64());
            if output_hash(&outputs[i]) != want_output {
                r.fail("output hash differs", i as i64);
            } else if ch.state_hash() != Ok(want_state) {
                r.fail("state hash differs", i as i64);
            }
        }
    }
    let r = lock(&state);
    if let Some(why) = &r.failure {
        return Err(why.clone());
    }
    if r.input.failed || r.input.pos != r.input.end {
        return Err("malformed trace".into());
    }
    Ok(frames)
}
