# A consumer of an installed mfp: the golden-trace replayer (tools/trace/replay.c, C99 on the
# C ABI only) built against find_package(mfp). A C-only project on purpose: linking a static
# mfp from C must work too. Driven by tests/check-cmake.sh.
cmake_minimum_required(VERSION 3.16)
project(mfp_consumer C)

set(MFP_SOURCE_ROOT "${CMAKE_CURRENT_LIST_DIR}/../../.." CACHE PATH "The mfp repository (for tools/trace)")

find_package(mfp CONFIG REQUIRED)

include("${CMAKE_CURRENT_LIST_DIR}/../replayer.cmake")
