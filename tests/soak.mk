# make test-soak: a million steps of a biped (planting, pelvis, leg solve) through a periodic gait;
# the system must become exactly periodic, so nothing drifts (tests/soak/soak.cpp). make test runs
# a short soak (SOAK_TEST_FRAMES).
SOAK_FRAMES      ?= 1000000
SOAK_TEST_FRAMES ?= 20000

$(B)/mfp-soak: tests/soak/soak.cpp tools/bench/bench_world.h tools/trace/trace_io.h $(STATIC)
	@mkdir -p $(dir $@)
	$(CXX) -std=c++17 $(WARN) $(OPT) -Icapi/include -o $@ $< $(STATIC) $(FIXMATH_LIB) -lm

.PHONY: test-soak test-soak-short
test-soak: $(B)/mfp-soak
	@$(RUN) $(B)/mfp-soak $(SOAK_FRAMES)

test-soak-short: $(B)/mfp-soak
	@$(RUN) $(B)/mfp-soak $(SOAK_TEST_FRAMES)

TEST_EXTRA += test-soak-short
