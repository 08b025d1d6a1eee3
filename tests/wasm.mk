# WebAssembly, built by emscripten and proven under node:
#
#   make deps-wasm      emscripten and node (Debian packages), and the upstream sources of
#                       libfixmath and cmocka into $(DEPS_DIR)/src
#   make wasm           a self-contained, em++-built libmfp.a (libfixmath's fix16.o inside) in
#                       $(B)/wasm: the static library Unity's WebGL player (or any emscripten
#                       program) links
#   make test-wasm      every cmocka test program but test_threads (the library is built
#                       single-threaded, as WebGL players link it), every golden trace and the
#                       simulator's golden under node; libfixmath from source against the system's;
#                       the CMake build under emcmake (tests/check-cmake.sh --toolchain wasm)
#
# make CC=emcc CXX=em++ builds the same into $(BUILD_DIR) directly.

WASM_DIR := $(B)/wasm
wasm_make = $(MAKE) --no-print-directory -s CROSS= CC=emcc CXX=em++ BUILD_DIR=$(WASM_DIR) \
  DEPS_DIR=$(abspath $(DEPS_DIR))

# emcc's JavaScript passes need node modules that Debian keeps here.
ifeq ($(PLATFORM),wasm)
export NODE_PATH := /usr/share/nodejs
endif

.PHONY: wasm test-wasm
wasm: deps-wasm
	+@$(wasm_make) all
	@echo "wasm: $(WASM_DIR)/libmfp.a"

test-wasm: deps-wasm $(B)/fixmath-digest
	+@$(wasm_make) all test-platform $(WASM_DIR)/fixmath-digest.js
	@tests/check-fixmath.sh $(B)/fixmath-digest $(WASM_DIR)/fixmath-digest.js tools/node-run.sh
	@MFP_LIBFIXMATH_SOURCE_DIR=$(abspath $(DEPS_DIR))/src/libfixmath tests/check-cmake.sh --toolchain wasm

ifeq ($(CROSS)$(PLATFORM),elf)
TEST_EXTRA += test-wasm
endif
