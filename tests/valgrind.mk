# test-valgrind: every cmocka test program and mfp-sim's built-in course under Valgrind's
# memcheck, with zero errors and zero leaks of any kind allowed (--error-exitcode), on the
# ordinary build. test_threads is told that threads work (MFP_THREADS_WORK): its probe, a forked
# child, cannot always create a thread under valgrind.
# Native builds only.

VALGRIND := valgrind --quiet --error-exitcode=99 --leak-check=full --show-leak-kinds=all \
  --errors-for-leak-kinds=all --child-silent-after-fork=yes

.PHONY: test-valgrind
test-valgrind: $(TEST_BIN) $(B)/mfp-sim
	@mkdir -p $(B)/valgrind
	@for t in $(TEST_BIN); do \
	  MFP_THREADS_WORK=1 $(VALGRIND) $$t > $(B)/valgrind/$$(basename $$t).log 2>&1 \
	    || { cat $(B)/valgrind/$$(basename $$t).log; echo "test-valgrind: $$t FAILED"; exit 1; }; \
	done
	@$(VALGRIND) $(B)/mfp-sim --quiet --check > $(B)/valgrind/mfp-sim.log 2>&1 \
	  || { cat $(B)/valgrind/mfp-sim.log; echo "test-valgrind: mfp-sim FAILED"; exit 1; }
	@echo "test-valgrind: $(words $(TEST_BIN)) test programs and mfp-sim clean under memcheck (no errors, no leaks)"

ifeq ($(CROSS),)
TEST_EXTRA += test-valgrind
endif
