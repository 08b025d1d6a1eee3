# A consumer that builds mfp as part of itself: add_subdirectory(<mfp>) and mfp::mfp, for the
# golden-trace replayer (tools/trace/replay.c). C-only, like tests/cmake/consumer.
# Driven by tests/check-cmake.sh.
cmake_minimum_required(VERSION 3.16)
project(mfp_subdirectory C)

set(MFP_SOURCE_ROOT "${CMAKE_CURRENT_LIST_DIR}/../../.." CACHE PATH "The mfp repository")

add_subdirectory("${MFP_SOURCE_ROOT}" mfp-build)

include("${CMAKE_CURRENT_LIST_DIR}/../replayer.cmake")
