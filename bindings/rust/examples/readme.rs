use mfp::{CharacterDef, Context, Fixed, FrameInput, Ground, Limb, LimbDef, Vec3};

fn main() -> Result<(), mfp::Error> {
    let mut ground = Ground::new()?; // the reference ground: a level plane at y = 0
    ground.add_plane(Vec3::ZERO, Vec3::Y, 0)?;
    let context = Context::with_ground(&ground)?; // or Context::new(|rays: &[Ray], hits: &mut [Hit]| { ...; Ok(()) })
    let mut hero = context.create_character(&CharacterDef::new(vec![LimbDef::new(Limb::LeftFoot)]))?;

    let mut input = FrameInput::new(Fixed::from_f64(1.0 / 60.0)); // identity rotations
    let pose = input.limb_mut(Limb::LeftFoot);
    pose.foot_position = Vec3::from_f64(0.0, 0.08, 0.0);
    pose.knee_position = Vec3::from_f64(0.0, 0.5, 0.0);
    pose.hip_position = Vec3::from_f64(0.0, 0.95, 0.0);
    let mut output = hero.step(&input)?;
    for _ in 1..30 {
        output = hero.step(&input)?; // Err(mfp::Error) on failure; a raycaster's panic resumes here
    }
    let placed = output.limb(Limb::LeftFoot);
    println!("placed ankle y = {:.4}, ik weight {:.2}", placed.ik_position.y.to_f64(), placed.ik_weight.to_f64());
    Ok(())
}
