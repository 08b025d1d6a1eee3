#!/bin/sh
# Proves that tests/check-bindings-abi.pl can fail. Each case copies mfp.h, or the bindings, into
# a temporary folder, makes one change there and requires the checker to fail with lines that name
# the changed item and the file (for a header change, in both bindings). The unchanged copies must
# pass, so that every failure below comes from its change alone.
set -e
header=capi/include/mfp.h
rust=bindings/rust/mfp-sys/src
cs=bindings/csharp/Runtime
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
cases=0

# run CASE: the checker on $tmp/CASE's mfp.h, rust and cs; its output in $tmp/CASE/out.
run() {
  perl tests/check-bindings-abi.pl "$tmp/$1/mfp.h" "$tmp/$1/rust" "$tmp/$1/cs" > "$tmp/$1/out" 2>&1
}

# copy CASE [FILE SED]: fresh copies of the header and bindings, FILE among them edited by SED.
copy() {
  mkdir -p "$tmp/$1"
  cp "$header" "$tmp/$1/mfp.h"
  cp -R "$rust" "$tmp/$1/rust"
  cp -R "$cs" "$tmp/$1/cs"
  [ $# -eq 3 ] || return 0
  sed "$3" "$tmp/$1/$2" > "$tmp/$1/edited"
  if cmp -s "$tmp/$1/$2" "$tmp/$1/edited"; then
    echo "check-bindings-abi self-test $1: the edit of $2 changed nothing"
    failed=$((failed + 1))
  fi
  mv "$tmp/$1/edited" "$tmp/$1/$2"
}

# expect CASE FILE SED PATTERN...: with FILE edited, the checker fails and prints every PATTERN.
expect() {
  name=$1 file=$2 edit=$3
  shift 3
  cases=$((cases + 1))
  copy "$name" "$file" "$edit"
  if run "$name"; then
    echo "check-bindings-abi self-test $name: the checker passed after editing $file"
    failed=$((failed + 1))
    return
  fi
  for pattern in "$@"; do
    grep -q -e "$pattern" "$tmp/$name/out" && continue
    echo "check-bindings-abi self-test $name: no line matches '$pattern'; the checker said:"
    cat "$tmp/$name/out"
    failed=$((failed + 1))
  done
}

copy unchanged
run unchanged || { echo "check-bindings-abi self-test: the unchanged copies fail:"; cat "$tmp/unchanged/out"; exit 1; }

# The header's four kinds of change, each alone.
expect constant mfp.h 's/^#define MFP_ERR_RANGE -4 /#define MFP_ERR_RANGE -40 /' \
  'Rust .*rust/constants\.rs: MFP_ERR_RANGE is -4, mfp\.h says -40' \
  'C# .*cs/NativeConstants\.cs: MFP_ERR_RANGE is -4, mfp\.h says -40'
expect renamed-field mfp.h 's/^\( *uint32_t \)layer_mask;\( *\/\* the character.s mask\)/\1layer_bits;\2/' \
  'Rust .*rust/types\.rs: mfp_ray: field layer_bits is missing' \
  'Rust .*rust/types\.rs: mfp_ray: field layer_mask is not in mfp\.h' \
  'C# .*cs/RayTypes\.cs: mfp_ray (GroundRay): field layer_bits (LayerBits) is missing' \
  'C# .*cs/RayTypes\.cs: mfp_ray (GroundRay): field LayerMask is not in mfp\.h'
expect reordered-field mfp.h '/^typedef struct mfp_hit {/,/} mfp_hit;/{/^ *int32_t hit;/{h;d;}; /^ *mfp_fixed distance;/G;}' \
  'Rust .*rust/types\.rs: mfp_hit: fields out of order: field 1 is hit, mfp\.h has distance there' \
  'C# .*cs/RayTypes\.cs: mfp_hit (GroundHit): fields out of order: field 1 is Hit, mfp\.h has Distance there'
expect parameter-type mfp.h 's/mfp_set_layer_mask(mfp_character \*ch, uint32_t mask)/mfp_set_layer_mask(mfp_character *ch, int32_t mask)/' \
  'Rust .*rust/functions\.rs: mfp_set_layer_mask parameter 2 is u32, mfp\.h.s i32 wants i32' \
  'C# .*cs/Native\.cs: mfp_set_layer_mask parameter 2 is uint, mfp\.h.s i32 wants int'
# A struct size written as where a field ends (MFP_SIZE_2_0_*): another field, a size that is not
# the field's.
expect layout-field mfp.h 's/offsetof(mfp_pelvis_def, align_limit)/offsetof(mfp_pelvis_def, align_speed)/' \
  'Rust .*rust/constants\.rs: MFP_SIZE_2_0_PELVIS_DEF is where mfp_pelvis_def\.align_limit ends, mfp\.h.s where mfp_pelvis_def\.align_speed ends' \
  'C# .*cs/NativeConstants\.cs: MFP_SIZE_2_0_PELVIS_DEF is where PelvisDef\.AlignLimit ends, mfp\.h.s where mfp_pelvis_def\.align_speed ends (PelvisDef\.AlignSpeed)'
expect layout-size mfp.h 's/offsetof(mfp_frame_output, body_rotation) + sizeof(mfp_quat)/offsetof(mfp_frame_output, body_rotation) + sizeof(mfp_vec3)/' \
  'mfp\.h .*: MFP_SIZE_2_0_FRAME_OUTPUT: .sizeof(mfp_vec3). is not the size of mfp_frame_output\.body_rotation (mfp_quat)'

# The bindings' side: a wrong type, an extra item, a wrong pointer form, a changed callback, a
# struct size of the wrong field or size, or as a number.
expect field-type cs/Definitions.cs 's/public int PlantFoot;/public uint PlantFoot;/' \
  'C# .*cs/Definitions\.cs: mfp_limb_def (LimbDef): field plant_foot (PlantFoot) is uint'
expect extra-constant cs/NativeConstants.cs 's/public const int MFP_OK = 0;/&\n        public const int MFP_EXTRA = 1;/' \
  'C# .*cs/NativeConstants\.cs: MFP_EXTRA is not in mfp\.h'
expect extra-function rust/functions.rs 's/^extern "C" {$/&\n    pub fn mfp_extra() -> i32;/' \
  'Rust .*rust/functions\.rs: function mfp_extra is not in mfp\.h'
expect out-for-const cs/Native.cs 's/mfp_set_limb_def(CharacterHandle ch, ref LimbDef def)/mfp_set_limb_def(CharacterHandle ch, out LimbDef def)/' \
  'C# .*cs/Native\.cs: mfp_set_limb_def parameter 2 is out LimbDef'
expect callback cs/RaycastTrampoline.cs 's/delegate int RaycastFn(GroundRay\* rays, GroundHit\* hits, int count/delegate int RaycastFn(GroundRay* rays, GroundHit* hits, uint count/' \
  'C# .*cs/RaycastTrampoline\.cs: delegate RaycastFn (mfp_raycast_fn) parameter 3 is uint'
expect typedef rust/types.rs 's/^pub type mfp_fixed = i32;/pub type mfp_fixed = u32;/' \
  'Rust .*rust/types\.rs: type mfp_fixed is u32, mfp\.h says i32'
expect enum-member cs/Enums.cs '/Reached = Native.MFP_FLAG_REACHED,/d' \
  'C# .*cs/Enums\.cs: enum LimbFlags lacks MFP_FLAG_REACHED'
expect function-pointer cs/RaycastTrampoline.cs 's/unmanaged\[Cdecl\]<GroundRay\*, GroundHit\*, int,/unmanaged[Cdecl]<GroundRay*, GroundHit*, uint,/' \
  'C# .*cs/RaycastTrampoline\.cs: delegate\* unmanaged<GroundRay\*, GroundHit\*, uint, IntPtr, int> is none of mfp\.h.s function-pointer typedefs'
expect layout-type rust/constants.rs 's/size_of::<mfp_fixed>()) as u32;/size_of::<mfp_vec3>()) as u32;/' \
  'Rust .*rust/constants\.rs: MFP_SIZE_2_0_PELVIS_DEF adds the size of mfp_vec3, mfp\.h.s field align_limit is mfp_fixed'
expect layout-array-part cs/NativeConstants.cs 's/EndOf(typeof(FrameInput), "RightHand")/EndOf(typeof(FrameInput), "LeftHand")/' \
  'C# .*cs/NativeConstants\.cs: MFP_SIZE_2_0_FRAME_INPUT is where FrameInput\.LeftHand ends, mfp\.h.s where mfp_frame_input\.limbs ends (FrameInput\.RightHand)'
expect layout-number cs/NativeConstants.cs 's/public static readonly uint MFP_SIZE_2_0_LIMB_DEF = EndOf(typeof(LimbDef), "TransitionCurve");/public const uint MFP_SIZE_2_0_LIMB_DEF = 136;/' \
  'C# .*cs/NativeConstants\.cs: MFP_SIZE_2_0_LIMB_DEF is a number, mfp\.h.s is where mfp_limb_def\.transition_curve ends'

if [ "$failed" -ne 0 ]; then
  echo "check-bindings-abi self-test: $failed failure(s)"
  exit 1
fi
echo "check-bindings-abi self-test: the checker fails, naming the item and the file, for each of $cases changes"
