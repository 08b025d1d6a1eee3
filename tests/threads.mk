# test-tsan: the test programs that run threads, built by clang with ThreadSanitizer in its own
# build folder, library included, and run; any ThreadSanitizer report fails (halt_on_error, exit
# code 66, and each log is searched as well):
# - tests/test_threads: contexts stepped on several threads at once, and callbacks of two
#   contexts interleaved;
# - tests/test_step_parallel: one context's crowd stepped by mfp_step_many_parallel and the
#   two-phase parallel forms, its passes run on several threads at once (an item handed to
#   three threads at once too).
# The other test programs are single-threaded, where ThreadSanitizer has nothing to find.
# Native builds only (no TSan runtime under qemu-user).

TSAN_DIR := $(B)/tsan
TSAN_OPT := -O1 -g -fsanitize=thread -fno-omit-frame-pointer
TSAN_ENV := TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1"
TSAN_TESTS := test_threads test_step_parallel

.PHONY: test-tsan
test-tsan:
	@$(MAKE) --no-print-directory -s CC=clang CXX=clang++ OPT="$(TSAN_OPT)" BUILD_DIR=$(TSAN_DIR) \
	  $(addprefix $(TSAN_DIR)/tests/,$(TSAN_TESTS))
	@for t in $(TSAN_TESTS); do \
	  $(TSAN_ENV) $(TSAN_DIR)/tests/$$t > $(TSAN_DIR)/$$t.log 2>&1 && ! grep -q 'ThreadSanitizer' $(TSAN_DIR)/$$t.log \
	    || { cat $(TSAN_DIR)/$$t.log; echo "test-tsan: FAILED (log in $(TSAN_DIR)/$$t.log)"; exit 1; }; \
	done
	@echo "test-tsan: $(TSAN_TESTS) clean under ThreadSanitizer ($$(cat $(addprefix $(TSAN_DIR)/,$(addsuffix .log,$(TSAN_TESTS))) | grep -c '^\[       OK \]') tests passed)"

ifeq ($(CROSS),)
TEST_EXTRA += test-tsan
endif
