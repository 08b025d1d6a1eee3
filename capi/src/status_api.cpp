// Status names, the version and the struct sizes bindings check against.
#include "export.h"
#include "mfp.h"

MFP_EXPORT const char *mfp_status_name(mfp_status s) {
  switch (s) {
    case MFP_OK: return "MFP_OK";
    case MFP_ERR_NULL: return "MFP_ERR_NULL";
    case MFP_ERR_STRUCT_SIZE: return "MFP_ERR_STRUCT_SIZE";
    case MFP_ERR_INVALID_ARG: return "MFP_ERR_INVALID_ARG";
    case MFP_ERR_RANGE: return "MFP_ERR_RANGE";
    case MFP_ERR_NO_MEMORY: return "MFP_ERR_NO_MEMORY";
    case MFP_ERR_CALLBACK: return "MFP_ERR_CALLBACK";
    case MFP_ERR_BAD_STATE: return "MFP_ERR_BAD_STATE";
    case MFP_ERR_BUFFER_TOO_SMALL: return "MFP_ERR_BUFFER_TOO_SMALL";
    case MFP_ERR_NO_LIMB: return "MFP_ERR_NO_LIMB";
    case MFP_ERR_IN_STEP: return "MFP_ERR_IN_STEP";
    default: return "MFP_ERR_UNKNOWN";
  }
}

MFP_EXPORT uint32_t mfp_version(void) {
  return (uint32_t)MFP_VERSION_MAJOR << 16 | (uint32_t)MFP_VERSION_MINOR << 8 | (uint32_t)MFP_VERSION_PATCH;
}

MFP_EXPORT int32_t mfp_abi_sizeof(int32_t type_id) {
  switch (type_id) {
    case MFP_TYPE_VEC3: return (int32_t)sizeof(mfp_vec3);
    case MFP_TYPE_QUAT: return (int32_t)sizeof(mfp_quat);
    case MFP_TYPE_RAY: return (int32_t)sizeof(mfp_ray);
    case MFP_TYPE_HIT: return (int32_t)sizeof(mfp_hit);
    case MFP_TYPE_ALLOCATOR: return (int32_t)sizeof(mfp_allocator);
    case MFP_TYPE_CONTEXT_DEF: return (int32_t)sizeof(mfp_context_def);
    case MFP_TYPE_LIMB_DEF: return (int32_t)sizeof(mfp_limb_def);
    case MFP_TYPE_PELVIS_DEF: return (int32_t)sizeof(mfp_pelvis_def);
    case MFP_TYPE_CHARACTER_DEF: return (int32_t)sizeof(mfp_character_def);
    case MFP_TYPE_LIMB_POSE: return (int32_t)sizeof(mfp_limb_pose);
    case MFP_TYPE_FRAME_INPUT: return (int32_t)sizeof(mfp_frame_input);
    case MFP_TYPE_LIMB_OUTPUT: return (int32_t)sizeof(mfp_limb_output);
    case MFP_TYPE_FRAME_OUTPUT: return (int32_t)sizeof(mfp_frame_output);
    case MFP_TYPE_DEBUG_RAY: return (int32_t)sizeof(mfp_debug_ray);
    case MFP_TYPE_TWO_BONE_INPUT: return (int32_t)sizeof(mfp_two_bone_input);
    case MFP_TYPE_TWO_BONE_OUTPUT: return (int32_t)sizeof(mfp_two_bone_output);
    default: return -1;
  }
}
