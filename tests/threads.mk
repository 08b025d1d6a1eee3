# test-tsan: tests/test_threads (contexts stepped on several threads at once,
# and callbacks of two contexts interleaved) built by clang with
# ThreadSanitizer in its own build folder, library included, and run; any
# ThreadSanitizer report fails (halt_on_error, exit code 66, and the log is
# searched as well). Only test_threads is built: the other test programs are
# single-threaded, where ThreadSanitizer has nothing to find.
# Native builds only (no TSan runtime under qemu-user).

TSAN_DIR := $(B)/tsan
TSAN_OPT := -O1 -g -fsanitize=thread -fno-omit-frame-pointer
TSAN_ENV := TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1"

.PHONY: test-tsan
test-tsan:
	@$(MAKE) --no-print-directory -s CC=clang CXX=clang++ OPT="$(TSAN_OPT)" BUILD_DIR=$(TSAN_DIR) \
	  $(TSAN_DIR)/tests/test_threads
	@$(TSAN_ENV) $(TSAN_DIR)/tests/test_threads > $(TSAN_DIR)/test_threads.log 2>&1 \
	  && ! grep -q 'ThreadSanitizer' $(TSAN_DIR)/test_threads.log \
	  || { cat $(TSAN_DIR)/test_threads.log; echo "test-tsan: FAILED (log in $(TSAN_DIR)/test_threads.log)"; exit 1; }
	@echo "test-tsan: test_threads clean under ThreadSanitizer ($$(grep -c '^\[       OK \]' $(TSAN_DIR)/test_threads.log) tests passed)"

ifeq ($(CROSS),)
TEST_EXTRA += test-tsan
endif
