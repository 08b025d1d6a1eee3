# make bench: the benchmarks (Google Benchmark, libbenchmark-dev) in one program, $(B)/mfp-bench,
# built with this build's CXX and OPT against libmfp.a, and run. Figures only: no pass or fail
# (these machines are noisy; compare ratios within one run). Five repetitions of each, in random
# order, so that a slow spell of the shared machine falls on fixed and float alike; the ratios
# take each benchmark's fastest. BENCH_ARGS go to the program after those, e.g.
# BENCH_ARGS=--benchmark_filter=step_many (or --benchmark_repetitions=1 for a quick look).
BENCH_SRC  := $(sort $(wildcard tools/bench/bench_*.cpp))
BENCH_REPEAT := --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
BENCH_ARGS ?=

$(B)/mfp-bench: $(BENCH_SRC) $(wildcard tools/bench/*.h tests/oracle/*.h) $(STATIC)
	@mkdir -p $(dir $@)
	$(CXX) -std=c++17 $(WARN) $(OPT) -Icapi/include -Itests -o $@ $(BENCH_SRC) $(STATIC) $(FIXMATH_LIB) \
	  -lbenchmark -pthread -lm

.PHONY: bench
bench: $(B)/mfp-bench
	@$(RUN) $(B)/mfp-bench $(BENCH_REPEAT) $(BENCH_ARGS)

# make bench-compilers: the ratio benchmarks built with gcc and clang at -O2 and -O3, each in its
# own build directory, pinned to one core where taskset exists, and each build's fixed/float
# ratios printed. The float twin gains far more from clang or -O3 than the fixed-point library
# does, so a ratio is only meaningful with the compiler it was measured with.
BENCH_BUILDS  := gcc-O2:gcc:g++:-O2 gcc-O3:gcc:g++:-O3 clang-O2:clang:clang++:-O2 clang-O3:clang:clang++:-O3
BENCH_RATIOS  := --benchmark_filter='step_(trivial_callback|reference_ground|leg_solve)|solve_two_bone'

.PHONY: bench-compilers
bench-compilers:
	@pin=$$(command -v taskset >/dev/null && echo "taskset -c 0"); \
	for spec in $(BENCH_BUILDS); do \
	  set -- $$(echo $$spec | tr : ' '); \
	  $(MAKE) --no-print-directory -s CC=$$2 CXX=$$3 OPT="$$4" BUILD_DIR=$(B)/bench-$$1 \
	    $(B)/bench-$$1/mfp-bench >/dev/null || exit 1; \
	  echo "== $$1"; \
	  $$pin $(B)/bench-$$1/mfp-bench $(BENCH_RATIOS) $(BENCH_REPEAT) 2>&1 | grep ' = '; \
	done

# make test builds the benchmarks and runs each once, briefly, so that they cannot rot unseen
# (figures from such a run mean nothing). Host only: no cross libbenchmark.
.PHONY: test-bench
test-bench: $(B)/mfp-bench
	@$(B)/mfp-bench --benchmark_min_time=0.001 --benchmark_repetitions=1 >$(B)/bench-smoke.log 2>&1 || \
	  { cat $(B)/bench-smoke.log; exit 1; }
	@! grep -q "ERROR OCCURRED" $(B)/bench-smoke.log || { grep "ERROR OCCURRED" $(B)/bench-smoke.log; exit 1; }
	@echo "test-bench: $$(grep -c '^BM_' $(B)/bench-smoke.log) benchmarks built and ran once"

ifeq ($(CROSS),)
TEST_EXTRA += test-bench
endif
