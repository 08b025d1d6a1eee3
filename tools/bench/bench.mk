# make bench: the benchmarks (Google Benchmark, libbenchmark-dev) in one program, $(B)/mfp-bench,
# built with this build's CXX and OPT against libmfp.a, and run. Figures only: no pass or fail
# (these machines are noisy; compare ratios within one run). BENCH_ARGS go to the program, e.g.
# BENCH_ARGS=--benchmark_filter=step_many.
BENCH_SRC  := $(sort $(wildcard tools/bench/bench_*.cpp))
BENCH_ARGS ?=

$(B)/mfp-bench: $(BENCH_SRC) $(wildcard tools/bench/*.h tests/oracle/*.h) $(STATIC) | deps
	@mkdir -p $(dir $@)
	$(CXX) -std=c++17 $(WARN) $(OPT) -Icapi/include -Itests -o $@ $(BENCH_SRC) $(STATIC) $(FIXMATH_LIB) \
	  -lbenchmark -pthread -lm

.PHONY: bench
bench: $(B)/mfp-bench
	@$(RUN) $(B)/mfp-bench $(BENCH_ARGS)
