# mfp for CMake consumers: builds and installs the same library as the Makefile (which stays
# the project's own build and test driver), for find_package(mfp CONFIG) and add_subdirectory.
#
#   cmake -S . -B build-cmake [-DBUILD_SHARED_LIBS=ON] && cmake --build build-cmake -j2
#   cmake --install build-cmake --prefix /usr/local
#
# Options (cache variables):
#   BUILD_SHARED_LIBS          OFF: libmfp.a; ON: libmfp.so.2 (ELF) or mfp.dll + libmfp.dll.a
#                              (mingw). Not under Emscripten.
#   MFP_LIBFIXMATH_SOURCE_DIR  libfixmath's upstream source tree (holding libfixmath/fix16.c):
#                              fix16.c is then compiled into mfp itself. Takes precedence over
#                              an installed libfixmath; cross builds need it.
#   MFP_INSTALL                install rules (default: ON when this is the top-level project).
#   MFP_WARNINGS_AS_ERRORS     -Werror on mfp's own sources (OFF: a consumer's newer compiler
#                              must not break its build over a new warning).
#
# Consumers: find_package(mfp CONFIG REQUIRED) or add_subdirectory(mfp), then
# target_link_libraries(app PRIVATE mfp::mfp).
# 3.16 at least; the newer policies where CMake has them (3.21's CMP0126: a parent project's
# plain variable, such as MFP_LIBFIXMATH_SOURCE_DIR, survives the cache entry declared below).
cmake_minimum_required(VERSION 3.16...3.25)

# The version lives in one place, mfp.h.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/capi/include/mfp.h" _mfp_version_lines
     REGEX "^#define MFP_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "MFP_VERSION_${_part} +([0-9]+)" _match "${_mfp_version_lines}")
  if(NOT _match)
    message(FATAL_ERROR "mfp: no #define MFP_VERSION_${_part} in capi/include/mfp.h")
  endif()
  set(_mfp_version_${_part} "${CMAKE_MATCH_1}")
endforeach()

# C as well as C++: libfixmath's fix16.c when it is compiled in.
project(mfp
  VERSION "${_mfp_version_MAJOR}.${_mfp_version_MINOR}.${_mfp_version_PATCH}"
  DESCRIPTION "Deterministic fixed-point foot placement"
  LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(_mfp_top_level ON)
else()
  set(_mfp_top_level OFF)
endif()

option(BUILD_SHARED_LIBS "Build mfp as a shared library (default: static)" OFF)
option(MFP_INSTALL "Generate mfp's install rules and package config" ${_mfp_top_level})
option(MFP_WARNINGS_AS_ERRORS "Compile mfp's own sources with -Werror" OFF)
set(MFP_LIBFIXMATH_SOURCE_DIR "" CACHE PATH
    "libfixmath's source tree (holding libfixmath/fix16.c), compiled into mfp; empty: use an installed libfixmath")

# The Makefile's -O3 when nobody chose a build type (single-config generators only).
get_property(_mfp_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(_mfp_top_level AND NOT _mfp_multi_config AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(EMSCRIPTEN AND BUILD_SHARED_LIBS)
  message(FATAL_ERROR "mfp: BUILD_SHARED_LIBS=ON under Emscripten: WebAssembly has no shared "
                      "libraries to link at run time here; build mfp static (-DBUILD_SHARED_LIBS=OFF) "
                      "and link it into the module.")
endif()

# ------------------------------------------------------------------ sources
# capi/library-sources.txt is the one list of the library's sources (the Makefile reads it too).
set(_mfp_source_list "${CMAKE_CURRENT_SOURCE_DIR}/capi/library-sources.txt")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_mfp_source_list}")
file(STRINGS "${_mfp_source_list}" _mfp_lines)
set(_mfp_sources "")
foreach(_line IN LISTS _mfp_lines)
  string(STRIP "${_line}" _line)
  if(_line STREQUAL "" OR _line MATCHES "^#")
    continue()
  endif()
  list(APPEND _mfp_sources "${CMAKE_CURRENT_SOURCE_DIR}/${_line}")
endforeach()
if(NOT _mfp_sources)
  message(FATAL_ERROR "mfp: ${_mfp_source_list} lists no sources")
endif()

add_library(mfp ${_mfp_sources})
add_library(mfp::mfp ALIAS mfp)
get_target_property(_mfp_type mfp TYPE)

set_target_properties(mfp PROPERTIES
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
if(NOT EMSCRIPTEN)
  # The static library too, so that it can go into a consumer's shared library (the Makefile's
  # libmfp.a is -fPIC as well). WebAssembly builds are static only: no -fPIC, as in the Makefile.
  set_target_properties(mfp PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

include(GNUInstallDirs)
target_include_directories(mfp
  PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/capi/include>"
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/bindings/cpp>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
  PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/core")

include("${CMAKE_CURRENT_SOURCE_DIR}/tools/cmake/mfpXxhash.cmake")
mfp_use_xxhash(mfp)

# MFP_EXPORTS: the library's own sources refuse to compile without it (capi/src/export.h).
target_compile_definitions(mfp PRIVATE MFP_EXPORTS)
if(_mfp_type STREQUAL "SHARED_LIBRARY" AND (WIN32 OR CYGWIN))
  # dllexport while building, dllimport for whoever links the DLL (MFP_API in mfp.h).
  target_compile_definitions(mfp PUBLIC MFP_DLL)
endif()

if(MSVC)
  target_compile_options(mfp PRIVATE $<$<COMPILE_LANGUAGE:CXX>:/GR- /EHs-c->)
else()
  target_compile_options(mfp PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -Wall -Wextra -Wno-psabi>)
  if(MFP_WARNINGS_AS_ERRORS)
    target_compile_options(mfp PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
  endif()
endif()

# ------------------------------------------------------------------ libfixmath
# How mfp gets libfixmath, in order: a source tree given by MFP_LIBFIXMATH_SOURCE_DIR (fix16.c
# compiled in, so libmfp.a needs nothing more), an installed CMake package, an installed library.
# _mfp_fixmath_mode records which, for mfpConfig.cmake: source, package or library.
if(MFP_LIBFIXMATH_SOURCE_DIR)
  get_filename_component(_fx_dir "${MFP_LIBFIXMATH_SOURCE_DIR}" ABSOLUTE)
  if(NOT EXISTS "${_fx_dir}/libfixmath/fix16.c" OR NOT EXISTS "${_fx_dir}/libfixmath/fix16.h")
    message(FATAL_ERROR "mfp: MFP_LIBFIXMATH_SOURCE_DIR=${MFP_LIBFIXMATH_SOURCE_DIR} holds no "
                        "libfixmath/fix16.c and libfixmath/fix16.h (it is the root of libfixmath's source)")
  endif()
  # fix16.c only: the one libfixmath file mfp calls into, and it keeps no writable state
  # (the cached trig and exp files are left out: no global mutable state, tests/check-no-globals.sh).
  target_sources(mfp PRIVATE "${_fx_dir}/libfixmath/fix16.c")
  target_include_directories(mfp PRIVATE "$<BUILD_INTERFACE:${_fx_dir}>")
  set(_mfp_fixmath_mode source)
  message(STATUS "mfp: libfixmath's fix16.c compiled in from ${_fx_dir}")
else()
  find_package(libfixmath CONFIG QUIET)
  if(TARGET libfixmath::libfixmath)
    target_link_libraries(mfp PRIVATE libfixmath::libfixmath)
    set(_mfp_fixmath_mode package)
    message(STATUS "mfp: libfixmath from its CMake package (${libfixmath_DIR})")
  else()
    find_path(MFP_LIBFIXMATH_INCLUDE_DIR libfixmath/fix16.h)
    # Debian's is liblibfixmath.a (-llibfixmath).
    find_library(MFP_LIBFIXMATH_LIBRARY NAMES libfixmath liblibfixmath)
    if(NOT MFP_LIBFIXMATH_INCLUDE_DIR OR NOT MFP_LIBFIXMATH_LIBRARY)
      message(FATAL_ERROR "mfp: libfixmath not found: install it (Debian: libfixmath-dev), or set "
                          "MFP_LIBFIXMATH_SOURCE_DIR to libfixmath's source tree (make deps-windows or "
                          "make deps-wasm fetch it into build/deps/src/libfixmath).")
    endif()
    target_include_directories(mfp PRIVATE "$<BUILD_INTERFACE:${MFP_LIBFIXMATH_INCLUDE_DIR}>")
    # BUILD_INTERFACE: the build tree links this path; an installed static mfp finds libfixmath
    # again in mfpConfig.cmake instead of carrying this machine's path. (INTERFACE for a static
    # mfp: an archive links nothing itself, and its export then names nothing at all.)
    if(_mfp_type STREQUAL "STATIC_LIBRARY")
      target_link_libraries(mfp INTERFACE "$<BUILD_INTERFACE:${MFP_LIBFIXMATH_LIBRARY}>")
    else()
      target_link_libraries(mfp PRIVATE "${MFP_LIBFIXMATH_LIBRARY}")
    endif()
    set(_mfp_fixmath_mode library)
    message(STATUS "mfp: libfixmath ${MFP_LIBFIXMATH_LIBRARY}")
  endif()
endif()

# A static mfp is C++ inside: a C program links it with the C driver, which leaves out the C++
# runtime, so name it then (today's sources need nothing from it, but nothing promises that).
# The installed package does the same in mfpConfig.cmake ($<LINK_LANGUAGE> needs CMake 3.18,
# which a consumer of the installed package may not have).
if(_mfp_type STREQUAL "STATIC_LIBRARY" AND NOT MSVC AND NOT EMSCRIPTEN
   AND NOT CMAKE_VERSION VERSION_LESS 3.18)
  if(APPLE)
    set(_mfp_cxx_runtime c++)
  else()
    set(_mfp_cxx_runtime stdc++ m)
  endif()
  target_link_libraries(mfp INTERFACE
    "$<BUILD_INTERFACE:$<$<NOT:$<LINK_LANGUAGE:CXX>>:${_mfp_cxx_runtime}>>")
endif()

# ------------------------------------------------------------------ shared library
if(_mfp_type STREQUAL "SHARED_LIBRARY")
  if(WIN32 OR CYGWIN)
    # mfp.dll with the import library libmfp.dll.a (mingw), as the Makefile's Windows build names them.
    set_target_properties(mfp PROPERTIES PREFIX "")
    if(MINGW)
      # VERSION: the DLL's image version (major.minor); it does not change mingw's file names.
      set_target_properties(mfp PROPERTIES IMPORT_PREFIX "lib" IMPORT_SUFFIX ".dll.a"
        VERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
      # -static: libgcc, libstdc++ and winpthread go inside the DLL, so it needs only system DLLs.
      # --exclude-all-symbols: nothing exported but what MFP_API marks dllexport.
      target_link_options(mfp PRIVATE -static -Wl,--exclude-all-symbols)
    endif()
  elseif(NOT APPLE)
    # ELF: export mfp_* only (capi/mfp.map), nothing of libfixmath or the C++ runtime.
    set(_mfp_map "${CMAKE_CURRENT_SOURCE_DIR}/capi/mfp.map")
    set_target_properties(mfp PROPERTIES
      VERSION "${PROJECT_VERSION}"
      SOVERSION "${PROJECT_VERSION_MAJOR}"
      LINK_DEPENDS "${_mfp_map}")
    target_link_options(mfp PRIVATE
      "-Wl,--version-script=${_mfp_map}" "-Wl,--exclude-libs,ALL" "-Wl,--no-undefined")
  else()
    set_target_properties(mfp PROPERTIES
      VERSION "${PROJECT_VERSION}" SOVERSION "${PROJECT_VERSION_MAJOR}")
  endif()
endif()

# ------------------------------------------------------------------ install
if(MFP_INSTALL)
  include(CMakePackageConfigHelpers)
  set(MFP_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/mfp" CACHE STRING
      "Where mfpConfig.cmake is installed, relative to the prefix")

  install(TARGETS mfp EXPORT mfpTargets
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  # The C header and the C++ binding's headers, as the Makefile's install target lays them out.
  install(FILES capi/include/mfp.h bindings/cpp/mfp.hpp DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(DIRECTORY bindings/cpp/mfp/ DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/mfp"
    FILES_MATCHING PATTERN "*.hpp")

  install(EXPORT mfpTargets NAMESPACE mfp:: FILE mfpTargets.cmake
    DESTINATION "${MFP_INSTALL_CMAKEDIR}")

  # What mfpConfig.cmake has to add to an installed static mfp::mfp.
  if(_mfp_type STREQUAL "STATIC_LIBRARY")
    set(MFP_CONFIG_STATIC ON)
  else()
    set(MFP_CONFIG_STATIC OFF)
  endif()
  set(MFP_CONFIG_FIXMATH_MODE "${_mfp_fixmath_mode}")
  configure_package_config_file(tools/cmake/mfpConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/mfpConfig.cmake"
    INSTALL_DESTINATION "${MFP_INSTALL_CMAKEDIR}")
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/mfpConfigVersion.cmake"
    VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/mfpConfig.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/mfpConfigVersion.cmake"
    DESTINATION "${MFP_INSTALL_CMAKEDIR}")
endif()
