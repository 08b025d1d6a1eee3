# test-trace-upgrade: the version-2 golden traces are 1.x's version-1 traces upgraded, and the
# recorder agrees (tools/trace/TRACE_FORMAT.md, "Re-recordings").
# - Every trace in tests/golden/traces-v1/ is converted by mfp-trace-upgrade, which replays it
#   through this build and refuses any ray, status or output that differs from 1.x's (but the
#   outputs of characters that solve their legs, which 2.0's reformulated two-bone solve rounds
#   differently: crowd and leg_solve); each result must be byte-identical to the golden of the
#   same name in tests/golden/traces/.
# - The same scenarios are recorded afresh by mfp-trace-record; each must be byte-identical to the
#   golden too. So are 2.0's own scenarios, which have no 1.x trace: feet (its sphere casts and
#   moving platform come from the reference ground, so a change there shows here) and body (body
#   alignment, the pelvis's offset cap and damping time).
# - A copy of each version-1 trace with one expected output hash wrong must be refused (the last
#   character's that does not solve its legs; leg_solve has none).

TRACES_V1 := $(sort $(wildcard tests/golden/traces-v1/*.mfpt))
TRACES_2_0 := feet body
TRACE_UPGRADE_DIR := $(B)/trace-upgrade

.PHONY: test-trace-upgrade
test-trace-upgrade: $(B)/mfp-trace-upgrade$(EXE) $(B)/mfp-trace-record$(EXE)
	@rm -rf $(TRACE_UPGRADE_DIR) && mkdir -p $(TRACE_UPGRADE_DIR)/upgraded $(TRACE_UPGRADE_DIR)/recorded
	@for t in $(TRACES_V1); do \
	  $(RUN) $(B)/mfp-trace-upgrade$(EXE) $$t $(TRACE_UPGRADE_DIR)/upgraded/$$(basename $$t) || exit 1; \
	done > $(TRACE_UPGRADE_DIR)/log 2>&1 || { cat $(TRACE_UPGRADE_DIR)/log; exit 1; }
	@$(RUN) $(B)/mfp-trace-upgrade$(EXE) --corrupt $(TRACES_V1) >> $(TRACE_UPGRADE_DIR)/log 2>&1 \
	  || { cat $(TRACE_UPGRADE_DIR)/log; exit 1; }
	@$(RUN) $(B)/mfp-trace-record$(EXE) $(TRACE_UPGRADE_DIR)/recorded $(basename $(notdir $(TRACES_V1))) $(TRACES_2_0) \
	  >> $(TRACE_UPGRADE_DIR)/log 2>&1 || { cat $(TRACE_UPGRADE_DIR)/log; exit 1; }
	@for t in $(notdir $(TRACES_V1)); do \
	  cmp tests/golden/traces/$$t $(TRACE_UPGRADE_DIR)/upgraded/$$t || { echo "test-trace-upgrade: $$t upgraded differs from the golden"; exit 1; }; \
	  cmp tests/golden/traces/$$t $(TRACE_UPGRADE_DIR)/recorded/$$t || { echo "test-trace-upgrade: $$t recorded differs from the golden"; exit 1; }; \
	done
	@for t in $(TRACES_2_0); do \
	  cmp tests/golden/traces/$$t.mfpt $(TRACE_UPGRADE_DIR)/recorded/$$t.mfpt || { echo "test-trace-upgrade: $$t recorded differs from the golden"; exit 1; }; \
	done
	@echo "test-trace-upgrade: $(words $(TRACES_V1)) version-1 traces replayed with every 1.x ray, status and output matched (but the solved legs' outputs); upgraded and re-recorded, each byte-identical to its version-2 golden; corrupted copies refused; $(TRACES_2_0) re-recorded identically"

TEST_EXTRA += test-trace-upgrade
