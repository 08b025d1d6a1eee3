//! ABI 2.0's struct sizes (MFP_SIZE_2_0_*): the values a C program compiled against mfp.h
//! printed on x86_64 Linux (gcc 12), and the library's own answer: it takes a struct of its 2.0
//! size and refuses one 4 bytes short of it (mfp.h's "Conventions").
use mfp::sys::*;

#[test]
fn the_2_0_sizes_are_the_c_ones() {
    assert_eq!(MFP_SIZE_2_0_LIMB_DEF, 136);
    assert_eq!(MFP_SIZE_2_0_PELVIS_DEF, 44);
    assert_eq!(MFP_SIZE_2_0_FRAME_INPUT, 244);
    assert_eq!(MFP_SIZE_2_0_FRAME_OUTPUT, 512);
}

/// The pointer-holding two, where pointers are 8 bytes.
#[cfg(target_pointer_width = "64")]
#[test]
fn the_2_0_sizes_of_the_pointer_holding_structs_are_the_c_ones() {
    assert_eq!((MFP_SIZE_2_0_CONTEXT_DEF, MFP_SIZE_2_0_CHARACTER_DEF), (32, 32));
}

/// Each MFP_SIZE_2_0_* is the smallest struct_size the library accepts.
#[test]
fn the_library_accepts_the_2_0_sizes_and_nothing_shorter() {
    // SAFETY: every struct is filled by its _default function; the getters and setters read and
    // write at most struct_size bytes of it, and the pointers stay NULL or point at live values.
    unsafe {
        let mut ctx_def: mfp_context_def = core::mem::zeroed();
        mfp_context_def_default(&mut ctx_def);
        let mut ctx = core::ptr::null_mut();
        ctx_def.struct_size = MFP_SIZE_2_0_CONTEXT_DEF - 4;
        assert_eq!(mfp_context_create(&ctx_def, &mut ctx), MFP_ERR_STRUCT_SIZE, "context def, 4 short");
        ctx_def.struct_size = MFP_SIZE_2_0_CONTEXT_DEF;
        assert_eq!(mfp_context_create(&ctx_def, &mut ctx), MFP_OK, "context def");

        let mut limb = mfp_limb_def::default();
        mfp_limb_def_default(&mut limb, MFP_LIMB_LEFT_FOOT);
        let (mut short_limb, mut char_def) = (limb, core::mem::zeroed::<mfp_character_def>());
        short_limb.struct_size = MFP_SIZE_2_0_LIMB_DEF - 4;
        limb.struct_size = MFP_SIZE_2_0_LIMB_DEF;
        mfp_character_def_default(&mut char_def);
        char_def.limb_count = 1;
        char_def.limbs = &limb;
        let mut ch = core::ptr::null_mut();
        char_def.struct_size = MFP_SIZE_2_0_CHARACTER_DEF - 4;
        assert_eq!(mfp_character_create(ctx, &char_def, &mut ch), MFP_ERR_STRUCT_SIZE, "character def, 4 short");
        char_def.struct_size = MFP_SIZE_2_0_CHARACTER_DEF;
        char_def.limbs = &short_limb;
        assert_eq!(mfp_character_create(ctx, &char_def, &mut ch), MFP_ERR_STRUCT_SIZE, "limb def, 4 short");
        char_def.limbs = &limb;
        assert_eq!(mfp_character_create(ctx, &char_def, &mut ch), MFP_OK, "character and limb defs");

        let mut pelvis = mfp_pelvis_def::default();
        mfp_pelvis_def_default(&mut pelvis);
        pelvis.struct_size = MFP_SIZE_2_0_PELVIS_DEF - 4;
        assert_eq!(mfp_set_pelvis_def(ch, &pelvis), MFP_ERR_STRUCT_SIZE, "pelvis def, 4 short");
        pelvis.struct_size = MFP_SIZE_2_0_PELVIS_DEF;
        assert_eq!(mfp_set_pelvis_def(ch, &pelvis), MFP_OK, "pelvis def");

        // The context has no raycaster: the step goes in two phases, mfp_step_begin checking the
        // input and mfp_step_end the output (a refused output leaves the step open).
        let mut input = mfp_frame_input::default();
        input.dt = MFP_FIXED_ONE / 60;
        input.root_rotation.w = MFP_FIXED_ONE;
        input.limbs[0].foot_rotation.w = MFP_FIXED_ONE;
        let (chars, mut rays, mut ray_count) = ([ch], [mfp_ray::default(); 6], 0);
        input.struct_size = MFP_SIZE_2_0_FRAME_INPUT - 4;
        let begun = mfp_step_begin(ctx, chars.as_ptr(), &input, 1, rays.as_mut_ptr(), 6, &mut ray_count);
        assert_eq!(begun, MFP_ERR_STRUCT_SIZE, "frame input, 4 short");
        input.struct_size = MFP_SIZE_2_0_FRAME_INPUT;
        let begun = mfp_step_begin(ctx, chars.as_ptr(), &input, 1, rays.as_mut_ptr(), 6, &mut ray_count);
        assert_eq!(begun, MFP_OK, "frame input");
        let hits = vec![mfp_hit::default(); ray_count as usize];
        let mut output = mfp_frame_output { struct_size: MFP_SIZE_2_0_FRAME_OUTPUT - 4, ..Default::default() };
        let ended = mfp_step_end(ctx, hits.as_ptr(), ray_count, &mut output);
        assert_eq!(ended, MFP_ERR_STRUCT_SIZE, "frame output, 4 short");
        output.struct_size = MFP_SIZE_2_0_FRAME_OUTPUT;
        assert_eq!(mfp_step_end(ctx, hits.as_ptr(), ray_count, &mut output), MFP_OK, "frame output");
        mfp_context_destroy(ctx);
    }
}
