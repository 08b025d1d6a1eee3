# mfp: one Makefile for the library, tests, demo and install.
#
#   make            libmfp.a and libmfp.so.1.0.0 in $(BUILD_DIR)
#   make test       the whole suite (cmocka tests, ABI and install checks,
#                   the C#, Rust and C++ bindings)
#   make test-bindings  only the bindings' suites
#   make demo       runs mfp-sim on its built-in course
#   make bench      the benchmarks (figures, no pass/fail); make bench-compilers: their
#                   fixed/float ratios under gcc and clang, -O2 and -O3
#   make install    PREFIX=/usr/local DESTDIR=
#   make clean
#
# Honours CC, CXX, OPT (optimisation and extra flags), BUILD_DIR (out-of-tree
# builds; several may coexist) and CROSS (a cross prefix such as
# aarch64-linux-gnu-; tests then run under qemu-user).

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

VERSION := 1.0.0
SOMAJOR := 1

B := $(BUILD_DIR)
# -Wno-psabi: armhf's gcc otherwise notes, at -O3, that the std::map and std::vector code it
# inlines into the tools passes iterators as it has since GCC 7.1 (not a warning; nothing to fix).
WARN := -Wall -Wextra -Werror -Wno-psabi
CPPFLAGS_ALL := -Icore -Icapi/include -Itools/trace -MMD -MP -D_FILE_OFFSET_BITS=64
CXXFLAGS_ALL := -std=c++17 $(WARN) -fPIC -fno-exceptions -fno-rtti -fvisibility=hidden $(OPT)
CFLAGS_ALL   := -std=c99 $(WARN) -fPIC $(OPT)
FIXMATH_LIB  := -llibfixmath

# Under CROSS, test binaries run through qemu-user (tools/qemu-run.sh).
ifneq ($(CROSS),)
RUN := $(CURDIR)/tools/qemu-run.sh $(CROSS:%-=%)
else
RUN :=
endif

CORE_SRC := $(sort $(wildcard core/*.cpp core/*/*.cpp))
CAPI_SRC := $(sort $(wildcard capi/src/*.cpp))
LIB_OBJ  := $(patsubst %.cpp,$(B)/obj/%.o,$(CORE_SRC) $(CAPI_SRC))

TEST_C_SRC   := $(sort $(wildcard tests/test_*.c))
TEST_CXX_SRC := $(sort $(wildcard tests/test_*.cpp))
TEST_SUPPORT := $(sort $(wildcard tests/support/*.c))
TEST_SUPPORT_OBJ := $(patsubst %.c,$(B)/obj/%.o,$(TEST_SUPPORT))
TEST_BIN := $(patsubst tests/%.c,$(B)/tests/%,$(TEST_C_SRC)) $(patsubst tests/%.cpp,$(B)/tests/%,$(TEST_CXX_SRC))

SIM_SRC := $(sort $(wildcard tools/mfp-sim/*.cpp))
SIM_OBJ := $(patsubst %.cpp,$(B)/obj/%.o,$(SIM_SRC))

# Golden traces: the recorder (C++, runs the scenarios) and the replayer (C,
# the C ABI only: what every build and platform checks itself with).
RECORD_OBJ := $(B)/obj/tools/trace/record.o $(B)/obj/tools/trace/scenarios.o
REPLAY_OBJ := $(B)/obj/tools/trace/replay.o
TRACES := $(sort $(wildcard tests/golden/traces/*.mfpt))

STATIC := $(B)/libmfp.a
SHARED := $(B)/libmfp.so.$(VERSION)

.PHONY: all deps test test-sanitize test-traces golden-traces demo install clean
# Keep intermediate objects (test support) between runs.
.SECONDARY:
.DEFAULT_GOAL := all

all: $(STATIC) $(SHARED) | deps

deps:
	@tools/install-deps.sh $(CROSS)

$(B)/obj/%.o: %.cpp | deps
	@mkdir -p $(dir $@)
	$(CXX) $(CPPFLAGS_ALL) $(CXXFLAGS_ALL) -c $< -o $@

$(B)/obj/%.o: %.c | deps
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS_ALL) -Itests/support $(CFLAGS_ALL) -c $< -o $@

$(STATIC): $(LIB_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

# Only mfp_* is exported (version script); libfixmath and libstdc++ helpers
# stay inside.
$(SHARED): $(LIB_OBJ) capi/mfp.map
	$(CXX) -shared $(OPT) -o $@ $(LIB_OBJ) -Wl,-soname,libmfp.so.$(SOMAJOR) \
	  -Wl,--version-script=capi/mfp.map -Wl,--exclude-libs,ALL -Wl,--no-undefined \
	  $(FIXMATH_LIB)
	ln -sf libmfp.so.$(VERSION) $(B)/libmfp.so.$(SOMAJOR)
	ln -sf libmfp.so.$(SOMAJOR) $(B)/libmfp.so

# Tests link the static library: C++ tests also reach core/ internals.
$(B)/tests/%: tests/%.c $(STATIC) $(TEST_SUPPORT_OBJ) | deps
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS_ALL) -MT $@ -Itests/support $(CFLAGS_ALL) -c $< -o $@.o
	$(CXX) $(OPT) -o $@ $@.o $(TEST_SUPPORT_OBJ) $(STATIC) -lcmocka $(FIXMATH_LIB) -lm -pthread

$(B)/tests/%: tests/%.cpp $(STATIC) $(TEST_SUPPORT_OBJ) | deps
	@mkdir -p $(dir $@)
	$(CXX) $(CPPFLAGS_ALL) -Itests/support -std=c++17 $(WARN) $(OPT) -o $@ $< $(TEST_SUPPORT_OBJ) $(STATIC) -lcmocka $(FIXMATH_LIB) -lm -pthread

$(B)/mfp-sim: $(SIM_OBJ) $(STATIC)
	$(CXX) $(OPT) -o $@ $(SIM_OBJ) $(STATIC) $(FIXMATH_LIB) -lm

$(B)/mfp-trace-record: $(RECORD_OBJ) $(STATIC)
	$(CXX) $(OPT) -o $@ $(RECORD_OBJ) $(STATIC) $(FIXMATH_LIB) -lm

$(B)/mfp-replay: $(REPLAY_OBJ) $(STATIC)
	$(CXX) $(OPT) -o $@ $(REPLAY_OBJ) $(STATIC) $(FIXMATH_LIB) -lm

# Every golden trace replayed by this build (CC, CXX, OPT, CROSS as given).
test-traces: $(B)/mfp-replay | deps
	@$(RUN) $(B)/mfp-replay $(TRACES) > $(B)/traces.log 2>&1 || { cat $(B)/traces.log; exit 1; }
	@$(RUN) $(B)/mfp-replay --corrupt $(TRACES) >> $(B)/traces.log 2>&1 || { cat $(B)/traces.log; exit 1; }
	@echo "test-traces: $$(grep 'traces match' $(B)/traces.log), corruptions caught [$(CXX) $(OPT)$(if $(CROSS), $(CROSS))]"

# Re-records the golden traces: only for a deliberate, documented change.
golden-traces: $(B)/mfp-trace-record $(B)/mfp-sim | deps
	@mkdir -p tests/golden/traces
	$(B)/mfp-trace-record tests/golden/traces
	$(B)/mfp-sim | sed -n -e '/^final state hashes:/p' -e '/output hash/p' > tests/golden/mfp-sim-course.hash

test: $(TEST_BIN) $(STATIC) $(SHARED) $(B)/mfp-sim $(B)/mfp-replay | deps
	@RUN="$(RUN)" tests/run-tests.sh $(TEST_BIN)
	@RUN="$(RUN)" tests/check-contract-table.sh $(B)/tests/test_contract
	@$(MAKE) --no-print-directory -s test-traces
	@RUN="$(RUN)" tests/check-sim-golden.sh $(B)/mfp-sim tests/golden/mfp-sim-course.hash $(B)/mfp-replay
	@RUN="$(RUN)" tests/check-sim.sh $(B)/mfp-sim $(B)/sim-check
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
# UndefinedBehaviorSanitizer (any report fails), in their own build folder.
SAN_DIR := $(B)/sanitize
SAN_OPT := -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
test-sanitize: | deps
	@$(MAKE) --no-print-directory -s CC=clang CXX=clang++ OPT="$(SAN_OPT)" BUILD_DIR=$(SAN_DIR) \
	  $(patsubst $(B)/%,$(SAN_DIR)/%,$(TEST_BIN)) $(SAN_DIR)/mfp-sim
	@ASAN_OPTIONS=detect_leaks=1 tests/run-tests.sh $(patsubst $(B)/%,$(SAN_DIR)/%,$(TEST_BIN)) > $(SAN_DIR)/tests.log 2>&1 \
	  || { cat $(SAN_DIR)/tests.log; exit 1; }
	@$(SAN_DIR)/mfp-sim --quiet --check > /dev/null
	@echo "test-sanitize: every test program and mfp-sim clean under ASan + UBSan ($$(tail -n 1 $(SAN_DIR)/tests.log))"

# The built-in course, its summary, and a picture of it.
demo: $(B)/mfp-sim | deps
	@$(RUN) $(B)/mfp-sim --svg $(B)/demo.svg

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

-include $(LIB_OBJ:.o=.d) $(SIM_OBJ:.o=.d) $(TEST_SUPPORT_OBJ:.o=.d) $(RECORD_OBJ:.o=.d) $(REPLAY_OBJ:.o=.d) $(TEST_BIN:=.d)
