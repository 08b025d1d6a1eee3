# The determinism matrix (docs/DESIGN.md, "Platforms and compilers"): every golden trace and the simulator's
# golden hash must come out the same on every compiler, flag set and CPU.
#
#   make test-determinism   gcc and clang, each at -O0, -O2, -O3 -march=native, -O2 -ffast-math
#   make test-cross         i686, aarch64, armhf, ppc64el, s390x (big-endian) under qemu-user
#   make deps-cross         installs their cross compilers, libfixmath and qemu-user
#
# make test runs the whole matrix (about 5 minutes on 2 cores, plus the
# cross toolchains' installation the first time). determinism-subset (gcc
# -O0, clang -O3 -ffast-math, s390x) is the quick version.

.PHONY: check-golden test-determinism test-cross deps-cross determinism-subset

DET_OPTS := O0:-O0 O2:-O2 O3native:-O3%-march=native fastmath:-O2%-ffast-math
DET_COMPILERS := gcc:g++ clang:clang++
CROSS_TRIPLETS := i686-linux-gnu aarch64-linux-gnu arm-linux-gnueabihf powerpc64le-linux-gnu s390x-linux-gnu

# This build's own check: the traces, then the simulator's hash.
check-golden: $(REPLAY) $(SIM)
	@$(MAKE) --no-print-directory -s test-traces
	@RUN="$(RUN)" tests/check-sim-golden.sh $(SIM) tests/golden/mfp-sim-course.hash $(REPLAY)

# One matrix cell: $(1) C compiler, $(2) C++ compiler, $(3) name, $(4) flags (% for spaces).
det_cell = $(MAKE) --no-print-directory -s CC=$(1) CXX=$(2) OPT="$(subst %, ,$(4))" \
  BUILD_DIR=$(B)/det/$(1)-$(3) check-golden

test-determinism:
	+@$(foreach c,$(DET_COMPILERS),$(foreach o,$(DET_OPTS),\
	  $(call det_cell,$(word 1,$(subst :, ,$(c))),$(word 2,$(subst :, ,$(c))),$(word 1,$(subst :, ,$(o))),$(word 2,$(subst :, ,$(o)))) &&)) true

deps-cross:
	@for t in $(CROSS_TRIPLETS); do tools/install-deps.sh $$t- || exit 1; done

test-cross: deps-cross
	+@$(foreach t,$(CROSS_TRIPLETS),$(MAKE) --no-print-directory -s CROSS=$(t)- BUILD_DIR=$(B)/cross/$(t) check-golden &&) true

determinism-subset:
	+@$(call det_cell,gcc,g++,O0,-O0)
	+@$(call det_cell,clang,clang++,O3fastmath,-O3%-ffast-math)
	@tools/install-deps.sh s390x-linux-gnu-
	@$(MAKE) --no-print-directory -s CROSS=s390x-linux-gnu- BUILD_DIR=$(B)/cross/s390x-linux-gnu check-golden

ifeq ($(CROSS),)
TEST_EXTRA += test-determinism test-cross
endif
