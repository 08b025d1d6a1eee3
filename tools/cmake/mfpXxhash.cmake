# mfp_use_xxhash(target): puts xxhash.h on target's include path. mfp (core/state_codec.cpp) and
# the trace replayer use xxHash header-only (XXH_INLINE_ALL), so the build machine's header
# serves every target. A cross build must not search the host's /usr/include (its C headers
# are glibc's): it gets a folder in the build tree holding a copy of that one header.
function(mfp_use_xxhash target)
  # BOTH: the target's sysroot first, then the host (a cross toolchain's find root hides it);
  # PATHS: the host's usual folders, which Emscripten's platform does not search.
  find_path(MFP_XXHASH_INCLUDE_DIR xxhash.h CMAKE_FIND_ROOT_PATH_BOTH
            PATHS /usr/local/include /usr/include
            DOC "The folder holding xxhash.h (Debian: libxxhash-dev)")
  if(NOT MFP_XXHASH_INCLUDE_DIR)
    message(FATAL_ERROR "mfp: xxhash.h not found: install it (Debian: libxxhash-dev) or set "
                        "MFP_XXHASH_INCLUDE_DIR to its folder")
  endif()
  if(CMAKE_CROSSCOMPILING)
    set(_dir "${CMAKE_BINARY_DIR}/mfp-host-include")
    file(COPY "${MFP_XXHASH_INCLUDE_DIR}/xxhash.h" DESTINATION "${_dir}")
  else()
    set(_dir "${MFP_XXHASH_INCLUDE_DIR}")
  endif()
  target_include_directories(${target} PRIVATE "$<BUILD_INTERFACE:${_dir}>")
endfunction()
