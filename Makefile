# mfp: one Makefile for the library, tests, demo and install.
#
#   make            libmfp.a and libmfp.so.<version> in $(BUILD_DIR); installs nothing
#   make deps       installs the Debian packages that make test needs (the only
#                   target that installs; make demo and make test call it first)
#   make test       the whole suite (cmocka tests, ABI and install checks,
#                   the C#, Rust and C++ bindings, Windows, WebAssembly, CMake)
#   make check      the edit-build-test loop, in under two minutes: the cmocka
#                   suite, the golden traces and the simulator with this build
#   make test-bindings  only the bindings' suites
#   make demo       runs mfp-sim on its built-in course
#   make windows    mfp.dll, libmfp.dll.a and libmfp.a for Windows x86-64 in
#                   $(BUILD_DIR)/windows (mingw-w64; tests/windows.mk)
#   make wasm       libmfp.a for WebAssembly in $(BUILD_DIR)/wasm (emscripten;
#                   tests/wasm.mk)
#   make unity-package  the Unity package with its Linux, Windows and WebGL plugins, and
#                   its tarball, in $(BUILD_DIR)/unity (bindings/csharp/unity.mk)
#   make bench      the benchmarks (figures, no pass/fail); make bench-compilers: their
#                   fixed/float ratios under gcc and clang, -O2 and -O3
#   make install    PREFIX=/usr/local DESTDIR=
#   make clean
#
# Honours CC, CXX, OPT (optimisation and extra flags), BUILD_DIR (out-of-tree
# builds; several may coexist) and CROSS (a cross prefix such as
# aarch64-linux-gnu-; tests then run under qemu-user, or wine for
# x86_64-w64-mingw32-). FIXMATH_SRC (libfixmath's upstream source) builds
# libfixmath's fix16.c into libmfp.a instead of linking the system's.

CROSS     ?=
BUILD_DIR ?= build
# -O3: the library runs 3-7% faster than at -O2 (pinned, alternating runs; README: Performance),
# and the determinism matrix holds every golden at -O0, -O2 and -O3 alike.
OPT       ?= -O3 -g
PREFIX    ?= /usr/local
DESTDIR   ?=

ifeq ($(origin CC),default)
CC = $(CROSS)gcc
endif
ifeq ($(origin CXX),default)
CXX = $(CROSS)g++
endif
AR = $(CROSS)ar
NM = $(CROSS)nm

# What kind of binary the compilers make: windows (mingw-w64), wasm
# (emscripten's em++), else elf (Linux, natively or under CROSS).
PLATFORM := elf
ifneq ($(findstring mingw32,$(CROSS)),)
PLATFORM := windows
endif
ifneq ($(findstring em++,$(notdir $(CXX))),)
PLATFORM := wasm
AR = emar
endif

# The version's one home is mfp.h.
version_part = $(shell sed -n 's/^.define MFP_VERSION_$(1) \([0-9]*\)$$/\1/p' capi/include/mfp.h)
VERSION := $(call version_part,MAJOR).$(call version_part,MINOR).$(call version_part,PATCH)
SOMAJOR := $(call version_part,MAJOR)

# Sources fetched by make deps-windows / deps-wasm (libfixmath and cmocka have
# no package for those platforms), shared by every build folder below this one.
DEPS_DIR ?= $(BUILD_DIR)/deps

B := $(BUILD_DIR)
# -Wno-psabi: armhf's gcc otherwise notes, at -O3, that the std::map and std::vector code it
# inlines into the tools passes iterators as it has since GCC 7.1 (not a warning; nothing to fix).
WARN := -Wall -Wextra -Werror -Wno-psabi

# Per platform: the programs' suffix, position-independent code, the shared
# library, what links the test programs statically, and what runs them.
EXE :=
PIC := -fPIC
LINK_EXTRA :=
PLATFORM_DEFINES :=
TEST_WARN :=
ifeq ($(PLATFORM),windows)
EXE := .exe
PIC :=
SHARED := $(B)/mfp.dll
IMPLIB := $(B)/libmfp.dll.a
# Every program is self-contained: libgcc, libstdc++ and winpthread linked in.
LINK_EXTRA := -static
# C99's printf (%zu, %lld) rather than msvcrt's, for the tests and tools.
PLATFORM_DEFINES := -D__USE_MINGW_ANSI_STDIO=1
# cmocka.h declares print_error with gcc's printf archetype, which mingw-w64
# checks against msvcrt's printf (no %zu), although cmocka.c is built with
# C99's stdio above: the test programs alone skip that check.
TEST_WARN := -Wno-format
RUN := $(CURDIR)/tools/wine-run.sh $(abspath $(B))/wineprefix
else ifeq ($(PLATFORM),wasm)
EXE := .js
PIC :=
SHARED :=
# The programs run under node: the host's files (traces, scenarios) directly,
# the module compiled synchronously (emscripten 3.1.6's loader fails with node
# 20's fetch), and exit() returning the program's status.
LINK_EXTRA := -sNODERAWFS=1 -sWASM_ASYNC_COMPILATION=0 -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1
RUN := $(CURDIR)/tools/node-run.sh
# cmocka.h defines its own uintptr_t unless told that the C library has one
# (it guesses from glibc's macros, and gets the type wrong for wasm32).
PLATFORM_DEFINES := -D_UINTPTR_T_DEFINED
else
SHARED := $(B)/libmfp.so.$(VERSION)
# Under CROSS, test binaries run through qemu-user (tools/qemu-run.sh).
ifneq ($(CROSS),)
RUN := $(CURDIR)/tools/qemu-run.sh $(CROSS:%-=%)
else
RUN :=
endif
endif

# libfixmath: the system's (-llibfixmath), or fix16.c from FIXMATH_SRC built
# into libmfp.a itself. fix16.c is the only file mfp calls into, and it holds
# no writable data (tests/check-no-globals.sh). Windows and WebAssembly have
# no package of libfixmath or cmocka: there both come from the sources that
# make deps-windows / deps-wasm fetch.
ifneq ($(PLATFORM),elf)
FIXMATH_SRC ?= $(DEPS_DIR)/src/libfixmath
CMOCKA_SRC ?= $(DEPS_DIR)/src/cmocka
endif
FIXMATH_SRC ?=
ifneq ($(FIXMATH_SRC),)
FIXMATH_INC := -I$(FIXMATH_SRC)
FIXMATH_OBJ := $(B)/obj/deps/libfixmath/fix16.o
FIXMATH_LIB :=
else
FIXMATH_INC :=
FIXMATH_OBJ :=
FIXMATH_LIB := -llibfixmath
endif

# cmocka: the system's, or its one source file from CMOCKA_SRC.
CMOCKA_SRC ?=
ifneq ($(CMOCKA_SRC),)
CMOCKA_INC := -I$(CMOCKA_SRC)/include
CMOCKA_LIB := $(B)/obj/deps/cmocka/cmocka.o
else
CMOCKA_INC :=
CMOCKA_LIB := -lcmocka
endif

# The header-only libraries (xxhash, used with XXH_INLINE_ALL; GLM and
# nlohmann-json in the tools and tests) are the host's packages for every
# target. mingw-w64 and emscripten do not search /usr/include, whose C headers
# are glibc's, so they get a folder of links to those three alone.
ifneq ($(PLATFORM),elf)
HOST_HEADERS := $(B)/obj/deps/include
HOST_HEADER_LINKS := $(HOST_HEADERS)/xxhash.h $(HOST_HEADERS)/glm $(HOST_HEADERS)/nlohmann
HOST_HEADER_INC := -I$(HOST_HEADERS)
endif

CPPFLAGS_ALL := -Icore -Icapi/include -Itools/trace $(FIXMATH_INC) $(CMOCKA_INC) $(HOST_HEADER_INC) $(PLATFORM_DEFINES) -MMD -MP -D_FILE_OFFSET_BITS=64
CXXFLAGS_ALL := -std=c++17 $(WARN) $(PIC) -fno-exceptions -fno-rtti -fvisibility=hidden $(OPT)
CFLAGS_ALL   := -std=c99 $(WARN) $(PIC) $(OPT)

# The library's sources: one list, which CMakeLists.txt reads too. Its comment
# lines start with #; they are dropped as lines not starting with a path's
# lower-case letter, since before GNU make 4.3 a # in $(shell ...) ends the line.
LIB_SRC  := $(shell sed -e '/^[[:space:]]*$$/d' -e '/^[^a-z]/d' capi/library-sources.txt)
CORE_SRC := $(filter core/%,$(LIB_SRC))
CAPI_SRC := $(filter capi/%,$(LIB_SRC))
LIB_OBJ  := $(patsubst %.cpp,$(B)/obj/%.o,$(CORE_SRC) $(CAPI_SRC))
# The library's own sources see MFP_EXPORTS (MFP_API in mfp.h).
$(LIB_OBJ): CPPFLAGS_ALL += -DMFP_EXPORTS

TEST_C_SRC   := $(sort $(wildcard tests/test_*.c))
TEST_CXX_SRC := $(sort $(wildcard tests/test_*.cpp))
TEST_SUPPORT := $(sort $(wildcard tests/support/*.c))
TEST_SUPPORT_OBJ := $(patsubst %.c,$(B)/obj/%.o,$(TEST_SUPPORT))
# WebAssembly: libmfp.a is built single-threaded, as Unity's WebGL player links
# it, so test_threads (contexts on several threads) runs natively and on every
# other platform only.
ifeq ($(PLATFORM),wasm)
TEST_C_SRC := $(filter-out tests/test_threads.c,$(TEST_C_SRC))
THREADS :=
else
THREADS := -pthread
endif
TEST_BIN := $(patsubst tests/%.c,$(B)/tests/%$(EXE),$(TEST_C_SRC)) $(patsubst tests/%.cpp,$(B)/tests/%$(EXE),$(TEST_CXX_SRC))

SIM_SRC := $(sort $(wildcard tools/mfp-sim/*.cpp tools/mfp-sim/svg/*.cpp))
SIM_OBJ := $(patsubst %.cpp,$(B)/obj/%.o,$(SIM_SRC))
# The simulator without its main(): test_sim_output and test_sim_measures link it.
SIM_LIB_OBJ := $(filter-out $(B)/obj/tools/mfp-sim/main.o,$(SIM_OBJ))

# Golden traces: the recorder (C++, runs the scenarios), the replayer (C,
# the C ABI only: what every build and platform checks itself with) and the
# upgrade of 1.x's version-1 traces (tests/trace-upgrade.mk).
RECORD_OBJ := $(patsubst %,$(B)/obj/tools/trace/%.o,record scenarios scenarios_feet scenarios_body scenario_kit)
REPLAY_OBJ := $(B)/obj/tools/trace/replay.o
UPGRADE_OBJ := $(B)/obj/tools/trace/upgrade.o
TRACES := $(sort $(wildcard tests/golden/traces/*.mfpt))

STATIC := $(B)/libmfp.a
SIM := $(B)/mfp-sim$(EXE)
REPLAY := $(B)/mfp-replay$(EXE)

.PHONY: all deps test test-suite check test-sanitize test-traces golden-traces demo install clean check-prerequisites
# Keep intermediate objects (test support) between runs.
.SECONDARY:
.DEFAULT_GOAL := all

# A plain make builds and installs nothing else.
all: $(STATIC) $(SHARED) $(IMPLIB)

# The only target that installs (Debian packages, for CROSS too); on a machine
# without dpkg it says what it would need instead.
deps:
	@tools/install-deps.sh $(CROSS)

# Says what is missing, before the first compiler error would.
check-prerequisites: $(HOST_HEADER_LINKS)
	@CXX="$(CXX)" FIXMATH_SRC="$(FIXMATH_SRC)" tools/check-prerequisites.sh

$(HOST_HEADER_LINKS):
	@mkdir -p $(dir $@)
	@ln -sfn /usr/include/$(notdir $@) $@

$(B)/obj/%.o: %.cpp | check-prerequisites
	@mkdir -p $(dir $@)
	$(CXX) $(CPPFLAGS_ALL) $(CXXFLAGS_ALL) -c $< -o $@

$(B)/obj/%.o: %.c | check-prerequisites
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS_ALL) -Itests/support $(CFLAGS_ALL) -c $< -o $@

# libfixmath's fix16.c from its upstream source (FIXMATH_SRC), with no flag of
# ours: Debian builds it with none either (tests/check-fixmath.sh holds the two
# builds' results equal).
$(B)/obj/deps/libfixmath/fix16.o: $(FIXMATH_SRC)/libfixmath/fix16.c
	@mkdir -p $(dir $@)
	$(CC) $(PIC) $(OPT) -I$(FIXMATH_SRC) -c $< -o $@

# cmocka's one source file (CMOCKA_SRC), configured by defines instead of its
# CMake: the headers every target here has.
CMOCKA_DEFINES := -DHAVE_SIGNAL_H -DHAVE_INTTYPES_H -DHAVE_STDINT_H -DHAVE_STRUCT_TIMESPEC \
  -DHAVE_CLOCK_GETTIME -DHAVE_CLOCK_REALTIME $(if $(filter windows,$(PLATFORM)),-DHAVE_MALLOC_H)
$(B)/obj/deps/cmocka/cmocka.o: $(CMOCKA_SRC)/src/cmocka.c
	@mkdir -p $(dir $@)
	$(CC) $(OPT) -std=gnu99 $(CMOCKA_DEFINES) $(PLATFORM_DEFINES) -I$(CMOCKA_SRC)/include -c $< -o $@

$(STATIC): $(LIB_OBJ) $(FIXMATH_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

# A sanitizer build's shared library leaves the sanitizer runtime to the
# program (clang links it into executables only), so --no-undefined is off.
NO_UNDEFINED := $(if $(findstring -fsanitize,$(OPT)),,-Wl,--no-undefined)

# Only mfp_* is exported (version script); libfixmath and libstdc++ helpers
# stay inside.
ifeq ($(PLATFORM),elf)
$(SHARED): $(LIB_OBJ) $(FIXMATH_OBJ) capi/mfp.map
	$(CXX) -shared $(OPT) -o $@ $(LIB_OBJ) $(FIXMATH_OBJ) -Wl,-soname,libmfp.so.$(SOMAJOR) \
	  -Wl,--version-script=capi/mfp.map -Wl,--exclude-libs,ALL $(NO_UNDEFINED) \
	  $(FIXMATH_LIB)
	ln -sf libmfp.so.$(VERSION) $(B)/libmfp.so.$(SOMAJOR)
	ln -sf libmfp.so.$(SOMAJOR) $(B)/libmfp.so
endif

# mfp.dll: the C ABI's objects again, with MFP_DLL (dllexport on exactly the
# mfp_* functions: mingw exports everything from a DLL that marks nothing),
# and libgcc, libstdc++ and winpthread linked in, so that it needs only
# system DLLs.
ifeq ($(PLATFORM),windows)
DLL_OBJ := $(patsubst %.cpp,$(B)/obj/%.o,$(CORE_SRC)) $(patsubst %.cpp,$(B)/obj-dll/%.o,$(CAPI_SRC)) $(FIXMATH_OBJ)
$(B)/obj-dll/%.o: %.cpp | check-prerequisites
	@mkdir -p $(dir $@)
	$(CXX) $(CPPFLAGS_ALL) -DMFP_EXPORTS -DMFP_DLL $(CXXFLAGS_ALL) -c $< -o $@

$(SHARED) $(IMPLIB) &: $(DLL_OBJ)
	$(CXX) -shared -static $(OPT) -o $(SHARED) $(DLL_OBJ) -Wl,--out-implib,$(IMPLIB)
endif

# Tests link the static library: C++ tests also reach core/ internals.
TEST_LIBS := $(TEST_SUPPORT_OBJ) $(STATIC) $(CMOCKA_LIB) $(FIXMATH_LIB) -lm $(THREADS) $(LINK_EXTRA)
$(B)/tests/%$(EXE): tests/%.c $(STATIC) $(TEST_SUPPORT_OBJ) $(filter %.o,$(CMOCKA_LIB)) | check-prerequisites
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS_ALL) -MT $@ -Itests/support $(CFLAGS_ALL) $(TEST_WARN) -c $< -o $@.o
	$(CXX) $(OPT) -o $@ $@.o $(TEST_LIBS)

$(B)/tests/%$(EXE): tests/%.cpp $(STATIC) $(TEST_SUPPORT_OBJ) $(filter %.o,$(CMOCKA_LIB)) | check-prerequisites
	@mkdir -p $(dir $@)
	$(CXX) $(CPPFLAGS_ALL) -Itests/support -std=c++17 $(WARN) $(TEST_WARN) $(OPT) -o $@ $< $(TEST_LIBS)

$(B)/tests/test_sim_output$(EXE) $(B)/tests/test_sim_measures$(EXE): $(SIM_LIB_OBJ)
$(B)/tests/test_sim_output$(EXE) $(B)/tests/test_sim_measures$(EXE): TEST_LIBS := $(SIM_LIB_OBJ) $(TEST_LIBS)

$(SIM): $(SIM_OBJ) $(STATIC)
	$(CXX) $(OPT) -o $@ $(SIM_OBJ) $(STATIC) $(FIXMATH_LIB) -lm $(LINK_EXTRA)

$(B)/mfp-trace-record$(EXE): $(RECORD_OBJ) $(STATIC)
	$(CXX) $(OPT) -o $@ $(RECORD_OBJ) $(STATIC) $(FIXMATH_LIB) -lm $(LINK_EXTRA)

$(B)/mfp-replay$(EXE): $(REPLAY_OBJ) $(STATIC)
	$(CXX) $(OPT) -o $@ $(REPLAY_OBJ) $(STATIC) $(FIXMATH_LIB) -lm $(LINK_EXTRA)

$(B)/mfp-trace-upgrade$(EXE): $(UPGRADE_OBJ) $(STATIC)
	$(CXX) $(OPT) -o $@ $(UPGRADE_OBJ) $(STATIC) $(FIXMATH_LIB) -lm $(LINK_EXTRA)

# Every golden trace replayed by this build (CC, CXX, OPT, CROSS as given), through
# the callback and again in two phases (mfp_step_begin / mfp_step_end), and
# corrupted copies caught. REPLAY=<another replayer> replays through that one
# (tests/windows.mk: through mfp.dll); each replayer keeps its own log.
test-traces: $(REPLAY)
	@$(RUN) $(REPLAY) $(TRACES) > $(REPLAY).log 2>&1 || { cat $(REPLAY).log; exit 1; }
	@$(RUN) $(REPLAY) --two-phase $(TRACES) >> $(REPLAY).log 2>&1 || { cat $(REPLAY).log; exit 1; }
	@$(RUN) $(REPLAY) --corrupt $(TRACES) >> $(REPLAY).log 2>&1 || { cat $(REPLAY).log; exit 1; }
	@$(RUN) $(REPLAY) --two-phase --corrupt $(TRACES) >> $(REPLAY).log 2>&1 || { cat $(REPLAY).log; exit 1; }
	@echo "test-traces: $$(grep 'traces match' $(REPLAY).log | head -n 1) through the callback and in two phases, corruptions caught [$(CXX) $(OPT)$(if $(CROSS), $(CROSS))$(if $(filter-out mfp-replay$(EXE),$(notdir $(REPLAY))), through $(notdir $(REPLAY)))]"

# Re-records the golden traces: only for a deliberate, documented change.
golden-traces: $(B)/mfp-trace-record $(SIM)
	@mkdir -p tests/golden/traces
	$(B)/mfp-trace-record tests/golden/traces
	$(SIM) | sed -n -e '/^final state hashes:/p' -e '/output hash/p' > tests/golden/mfp-sim-course.hash

# make test installs what it needs (make deps), then runs the suite.
test: deps
	+@$(MAKE) --no-print-directory test-suite

# The quick loop: what make test runs first, with this build only. It installs nothing.
check: $(TEST_BIN) $(SIM) $(REPLAY)
	@RUN="$(RUN)" tests/run-tests.sh $(TEST_BIN) > $(B)/tests.log 2>&1 || { cat $(B)/tests.log; exit 1; }
	@echo "check: $$(tail -n 1 $(B)/tests.log), $$(sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' $(B)/tests.log | awk '{ n += $$1 } END { print n }') tests passed"
	@RUN="$(RUN)" tests/check-contract-table.sh $(B)/tests/test_contract
	@$(MAKE) --no-print-directory -s test-traces
	@RUN="$(RUN)" tests/check-sim-golden.sh $(SIM) tests/golden/mfp-sim-course.hash $(REPLAY)
	@RUN="$(RUN)" tests/check-sim.sh $(SIM) $(B)/sim-check

test-suite: check $(STATIC) $(SHARED)
	@RUN="$(RUN)" tests/check-contract-table.sh --self-test $(B)/tests/test_contract
	@NM="$(NM)" tests/check-exports.sh $(SHARED)
	@tests/check-no-float.sh core
	@CC="$(CC)" CXX="$(CXX)" RUN="$(RUN)" tests/check-install.sh "$(MAKE)" "$(B)"
ifeq ($(CROSS),)
	@$(MAKE) --no-print-directory -s test-sanitize
endif
	@$(if $(strip $(TEST_EXTRA)),$(MAKE) --no-print-directory -s $(TEST_EXTRA))

# Fragments in tests/*.mk add their own targets, and checks to TEST_EXTRA,
# which make test runs last.
TEST_EXTRA :=
-include $(sort $(wildcard tests/*.mk))

# The language bindings: each bindings/<language>/<language>.mk defines
# test-<language> and adds it to BINDING_TESTS. They run on the host (mono,
# cargo), so not under CROSS.
BINDING_TESTS :=
-include $(sort $(wildcard bindings/*/*.mk))
-include fuzz/fuzz.mk
-include tools/bench/bench.mk
.PHONY: test-bindings
test-bindings: $(BINDING_TESTS)
ifeq ($(CROSS),)
TEST_EXTRA += test-bindings
endif

# The test programs again, built by clang with AddressSanitizer and
# UndefinedBehaviorSanitizer (any report fails), in their own build folder,
# with the default target (the shared library too).
SAN_DIR := $(B)/sanitize
SAN_OPT := -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
test-sanitize:
	@$(MAKE) --no-print-directory -s CC=clang CXX=clang++ OPT="$(SAN_OPT)" BUILD_DIR=$(SAN_DIR) \
	  all $(patsubst $(B)/%,$(SAN_DIR)/%,$(TEST_BIN)) $(SAN_DIR)/mfp-sim
	@ASAN_OPTIONS=detect_leaks=1 tests/run-tests.sh $(patsubst $(B)/%,$(SAN_DIR)/%,$(TEST_BIN)) > $(SAN_DIR)/tests.log 2>&1 \
	  || { cat $(SAN_DIR)/tests.log; exit 1; }
	@$(SAN_DIR)/mfp-sim --quiet --check > /dev/null
	@echo "test-sanitize: every test program and mfp-sim clean under ASan + UBSan ($$(tail -n 1 $(SAN_DIR)/tests.log))"

# The built-in course, its summary, and a picture of it.
demo: deps
	+@$(MAKE) --no-print-directory $(SIM)
	@$(RUN) $(SIM) --svg $(B)/demo.svg

install: $(STATIC) $(SHARED)
	install -d $(DESTDIR)$(PREFIX)/include $(DESTDIR)$(PREFIX)/lib/pkgconfig
	install -m 644 capi/include/mfp.h $(DESTDIR)$(PREFIX)/include/mfp.h
	install -d $(DESTDIR)$(PREFIX)/include/mfp
	install -m 644 bindings/cpp/mfp.hpp $(DESTDIR)$(PREFIX)/include/mfp.hpp
	install -m 644 bindings/cpp/mfp/*.hpp $(DESTDIR)$(PREFIX)/include/mfp/
	install -m 644 $(STATIC) $(DESTDIR)$(PREFIX)/lib/libmfp.a
	install -m 755 $(SHARED) $(DESTDIR)$(PREFIX)/lib/libmfp.so.$(VERSION)
	ln -sf libmfp.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/libmfp.so.$(SOMAJOR)
	ln -sf libmfp.so.$(SOMAJOR) $(DESTDIR)$(PREFIX)/lib/libmfp.so
	sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@VERSION@|$(VERSION)|g' capi/mfp.pc.in \
	  > $(DESTDIR)$(PREFIX)/lib/pkgconfig/mfp.pc

clean:
	rm -rf $(B)

-include $(LIB_OBJ:.o=.d) $(DLL_OBJ:.o=.d) $(SIM_OBJ:.o=.d) $(TEST_SUPPORT_OBJ:.o=.d) $(RECORD_OBJ:.o=.d) $(REPLAY_OBJ:.o=.d) $(UPGRADE_OBJ:.o=.d) $(TEST_BIN:=.d)
