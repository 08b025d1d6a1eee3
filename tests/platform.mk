# test-platform: the checks every platform without the native tools runs on itself (Windows under
# wine, WebAssembly under node; tests/windows.mk and tests/wasm.mk call it in a sub-make with
# their compilers): every cmocka test program, README's bad-input table, every golden trace (and
# its corruptions caught), and the simulator's golden course with its recorded trace replayed.
.PHONY: test-platform
test-platform: $(TEST_BIN) $(SIM) $(REPLAY)
	@RUN="$(RUN)" tests/run-tests.sh $(TEST_BIN) > $(B)/tests.log 2>&1 || { cat $(B)/tests.log; exit 1; }
	@echo "test-$(PLATFORM): $$(tail -n 1 $(B)/tests.log) ($$(grep -h '^\[  PASSED  \]' $(B)/tests.log | awk '{n += $$4} END {print n}') tests)"
	@RUN="$(RUN)" tests/check-contract-table.sh $(B)/tests/test_contract$(EXE)
	@$(MAKE) --no-print-directory -s check-golden

# tests/fixmath_digest.c against this build's libfixmath: the system's, or fix16.c from
# FIXMATH_SRC (tests/check-fixmath.sh compares the two).
$(B)/fixmath-digest$(EXE): tests/fixmath_digest.c $(FIXMATH_OBJ) | check-prerequisites
	@mkdir -p $(dir $@)
	$(CC) -std=c99 $(WARN) $(OPT) $(FIXMATH_INC) $(HOST_HEADER_INC) $(PLATFORM_DEFINES) -o $@ $< \
	  $(FIXMATH_OBJ) $(FIXMATH_LIB) $(LINK_EXTRA)

# deps-windows, deps-wasm: the platform's Debian packages (install-deps.sh, which also adds deb-src
# entries), then the upstream sources its libfixmath and cmocka are built from (neither has a
# package there). make deps under that platform's compilers does the same.
.PHONY: deps-windows deps-wasm
deps-windows deps-wasm: deps-%:
	@tools/install-deps.sh $*
	@tools/fetch-debian-source.sh libfixmath libfixmath-dev $(DEPS_DIR)/src
	@tools/fetch-debian-source.sh cmocka libcmocka-dev $(DEPS_DIR)/src

ifneq ($(PLATFORM),elf)
deps: deps-$(PLATFORM)
endif
