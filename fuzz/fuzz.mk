# Fuzzing (docs/DESIGN.md, "Bad input"): libFuzzer targets in fuzz/fuzz_<name>.cpp, built by clang with ASan + UBSan
# against a library built the same way, and the same targets built by $(CXX) with a replay main
# (fuzz/replay_main.cpp) that runs the checked-in corpora in any build.
#
#   make fuzz FUZZ_SECONDS=N   every target for N seconds (default 60); new inputs go to
#                              $(B)/fuzz/corpus/<name>, crashes to $(B)/fuzz/crash-<name>-*
#   make test-fuzz             (in make test) the corpora and regressions replayed by the $(CXX)
#                              build, then each target fuzzed for FUZZ_TEST_SECONDS (default 60)
#                              from a fixed seed (make fuzz picks a random one)
#
# fuzz/corpus/<name>/ holds the seeds, fuzz/<name>.dict the dictionaries, and
# fuzz/regressions/<name>/ every input that once failed (each with its fix).

FUZZ_NAMES        := api state scenario math two_bone ground
FUZZ_SECONDS      ?= 60
FUZZ_TEST_SECONDS ?= 60
# make fuzz-run-<name> on its own; fuzz and test-fuzz set their own.
FUZZ_RUN_SEED     ?= 0
FUZZ_DIR          := $(B)/fuzz
FUZZ_LIB_DIR      := $(FUZZ_DIR)/lib
FUZZ_SANITIZE     := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_INCLUDES     := -Ifuzz -Icore -Icapi/include -Itools/trace -Itools/mfp-sim
FUZZ_SIM_OBJ      := obj/tools/mfp-sim/scenario_json.o
# The scenario target links the simulator's loader.
fuzz_extra_obj = $(if $(filter scenario,$(1)),$(2)/$(FUZZ_SIM_OBJ))

.PHONY: fuzz test-fuzz fuzz-replay fuzz-lib
.PHONY: $(FUZZ_NAMES:%=fuzz-run-%)

# The library, instrumented for coverage and the sanitizers, in its own build folder.
fuzz-lib:
	@$(MAKE) --no-print-directory -s CC=clang CXX=clang++ BUILD_DIR=$(FUZZ_LIB_DIR) \
	  OPT="-O1 -g $(FUZZ_SANITIZE) -fsanitize=fuzzer-no-link" $(FUZZ_LIB_DIR)/libmfp.a $(FUZZ_LIB_DIR)/$(FUZZ_SIM_OBJ)

# Relinked when the library's sources change (fuzz-lib itself rebuilds what changed).
FUZZ_LIB_SOURCES := $(CORE_SRC) $(CAPI_SRC) $(wildcard core/*.h core/*/*.h capi/src/*.h tools/mfp-sim/scenario*)
$(FUZZ_DIR)/fuzz_%: fuzz/fuzz_%.cpp $(wildcard fuzz/*.h) $(FUZZ_LIB_SOURCES) | fuzz-lib
	@mkdir -p $(dir $@)
	clang++ -std=c++17 $(WARN) -O1 -g $(FUZZ_SANITIZE) -fsanitize=fuzzer $(FUZZ_INCLUDES) -o $@ $< \
	  $(call fuzz_extra_obj,$*,$(FUZZ_LIB_DIR)) $(FUZZ_LIB_DIR)/libmfp.a $(FIXMATH_LIB) -lm

# FuzzedDataProvider.h comes with clang; the $(CXX) build sees only that folder of clang's headers.
FUZZ_PROVIDER := $(FUZZ_DIR)/include/fuzzer
$(FUZZ_PROVIDER):
	@mkdir -p $(dir $@)
	@ln -sfn "$$(clang -print-resource-dir)/include/fuzzer" $@

$(FUZZ_DIR)/replay_%: fuzz/fuzz_%.cpp fuzz/replay_main.cpp $(wildcard fuzz/*.h) $(STATIC) $(B)/$(FUZZ_SIM_OBJ) | $(FUZZ_PROVIDER)
	@mkdir -p $(dir $@)
	$(CXX) -std=c++17 $(WARN) $(OPT) -isystem $(FUZZ_DIR)/include $(FUZZ_INCLUDES) -o $@ $< fuzz/replay_main.cpp \
	  $(call fuzz_extra_obj,$*,$(B)) $(STATIC) $(FIXMATH_LIB) -lm

# Seeds of a target: its corpus, and for the scenario loader every example scenario as well.
fuzz_seeds = fuzz/corpus/$(1) $(wildcard fuzz/regressions/$(1)) $(if $(filter scenario,$(1)),examples)
fuzz_dict = $(if $(wildcard fuzz/$(1).dict),-dict=fuzz/$(1).dict)

$(FUZZ_NAMES:%=fuzz-run-%): fuzz-run-%: $(FUZZ_DIR)/fuzz_%
	@mkdir -p $(FUZZ_DIR)/corpus/$*
	@$(FUZZ_DIR)/fuzz_$* -seed=$(FUZZ_RUN_SEED) -max_total_time=$(FUZZ_RUN_SECONDS) -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
	  $(call fuzz_dict,$*) -artifact_prefix=$(FUZZ_DIR)/crash-$*- $(FUZZ_DIR)/corpus/$* $(call fuzz_seeds,$*) \
	  > $(FUZZ_DIR)/fuzz_$*.log 2>&1 || { tail -n 60 $(FUZZ_DIR)/fuzz_$*.log; echo "fuzz_$*: FAILED (log $(FUZZ_DIR)/fuzz_$*.log)"; exit 1; }
	@echo "fuzz_$*: $$(grep -o 'stat::number_of_executed_units: *[0-9]*' $(FUZZ_DIR)/fuzz_$*.log | grep -o '[0-9]*$$') runs in $(FUZZ_RUN_SECONDS) s, no failure, $$(ls $(FUZZ_DIR)/corpus/$* | wc -l) new corpus inputs"

fuzz: FUZZ_RUN_SECONDS = $(FUZZ_SECONDS)
fuzz: FUZZ_RUN_SEED = 0
fuzz: $(FUZZ_NAMES:%=fuzz-run-%)

define fuzz_replay_one
	@$(RUN) $(FUZZ_DIR)/replay_$(1) $(call fuzz_seeds,$(1)) > $(FUZZ_DIR)/replay_$(1).log 2>&1 \
	  || { cat $(FUZZ_DIR)/replay_$(1).log; echo "fuzz-replay: $(1) FAILED"; exit 1; }

endef
fuzz-replay: $(FUZZ_NAMES:%=$(FUZZ_DIR)/replay_%)
	$(foreach n,$(FUZZ_NAMES),$(call fuzz_replay_one,$(n)))
	@echo "fuzz-replay: $$(cat $(FUZZ_NAMES:%=$(FUZZ_DIR)/replay_%.log) | awk '{ n += $$1 } END { print n }') corpus and regression inputs ran clean under $(CXX) $(OPT)"

test-fuzz: FUZZ_RUN_SECONDS = $(FUZZ_TEST_SECONDS)
test-fuzz: FUZZ_RUN_SEED = 1
test-fuzz: fuzz-replay $(FUZZ_NAMES:%=fuzz-run-%)

ifeq ($(CROSS),)
TEST_EXTRA += test-fuzz
endif
