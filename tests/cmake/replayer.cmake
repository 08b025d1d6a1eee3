# The golden-trace replayer (tools/trace/replay.c, C99 on the C ABI only) linked against mfp::mfp,
# as the target `replay`: what each consumer project under tests/cmake builds.
add_executable(replay "${MFP_SOURCE_ROOT}/tools/trace/replay.c")
set_target_properties(replay PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(replay PRIVATE "${MFP_SOURCE_ROOT}/tools/trace")
target_link_libraries(replay PRIVATE mfp::mfp)
# trace_io.h includes xxhash.h (header-only).
include("${MFP_SOURCE_ROOT}/tools/cmake/mfpXxhash.cmake")
mfp_use_xxhash(replay)
