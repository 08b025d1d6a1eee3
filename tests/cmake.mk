# test-cmake: the CMake build for consumers (CMakeLists.txt): mfp installed static and shared and
# found by find_package from a C project, and built through add_subdirectory; each build's
# replayer must replay every golden trace (tests/check-cmake.sh). The cross variants,
# tests/check-cmake.sh --toolchain windows|wasm, run in test-windows and test-wasm.
.PHONY: test-cmake
test-cmake:
	@tests/check-cmake.sh

ifeq ($(CROSS)$(PLATFORM),elf)
TEST_EXTRA += test-cmake
endif
