# test-growth (mfp.h, "Conventions"): structs with struct_size grow, and a caller built against an
# older header keeps working. tests/growth/make-future-header.sh writes a "future" mfp.h, every
# such struct with one field appended, from capi/include/mfp.h; the library's sources are built
# against it (its folder first on the include path) into $(B)/growth, and so is
# tests/growth/test_growth.c, linked with tests/growth/caller_2_0.c, built against the real
# header: a 2.0 caller and a full one step the same characters side by side, and every
# struct_size is tried (tests/growth/test_growth.c says what must hold). The native build adds
# AddressSanitizer to all of it, so a read or write past a 2.0 struct fails; under CROSS the
# program runs through $(RUN), with its guard and poison bytes alone.

GROWTH_DIR := $(B)/growth
GROWTH_INC := $(GROWTH_DIR)/include
GROWTH_HEADER := $(GROWTH_INC)/mfp.h
GROWTH_LIB := $(GROWTH_DIR)/libmfp.a
GROWTH_LIB_OBJ := $(patsubst %.cpp,$(GROWTH_DIR)/obj/%.o,$(CORE_SRC) $(CAPI_SRC))
GROWTH_TEST := $(GROWTH_DIR)/test_growth$(EXE)
GROWTH_SOURCES := $(wildcard tests/growth/*.h tests/growth/*.c)
ifeq ($(CROSS)$(PLATFORM),elf)
GROWTH_ASAN := -fsanitize=address -fno-omit-frame-pointer
endif

$(GROWTH_HEADER): capi/include/mfp.h tests/growth/make-future-header.sh
	@mkdir -p $(dir $@)
	tests/growth/make-future-header.sh $< > $@.tmp && mv $@.tmp $@

# The library's objects as the Makefile builds them, but seeing the future mfp.h.
$(GROWTH_DIR)/obj/%.o: %.cpp $(GROWTH_HEADER) | check-prerequisites
	@mkdir -p $(dir $@)
	$(CXX) -I$(GROWTH_INC) $(CPPFLAGS_ALL) -DMFP_EXPORTS $(CXXFLAGS_ALL) $(GROWTH_ASAN) -c $< -o $@

$(GROWTH_LIB): $(GROWTH_LIB_OBJ) $(FIXMATH_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

# The 2.0 caller sees capi/include/mfp.h only; the test, the future header first.
$(GROWTH_DIR)/caller_2_0.o: tests/growth/caller_2_0.c $(GROWTH_SOURCES) capi/include/mfp.h | check-prerequisites
	@mkdir -p $(dir $@)
	$(CC) -Icapi/include $(PLATFORM_DEFINES) $(CFLAGS_ALL) $(GROWTH_ASAN) -c $< -o $@

$(GROWTH_DIR)/test_growth.o: tests/growth/test_growth.c $(GROWTH_SOURCES) $(GROWTH_HEADER) | check-prerequisites
	@mkdir -p $(dir $@)
	$(CC) -I$(GROWTH_INC) $(CMOCKA_INC) $(HOST_HEADER_INC) $(PLATFORM_DEFINES) $(CFLAGS_ALL) $(TEST_WARN) $(GROWTH_ASAN) \
	  -c $< -o $@

$(GROWTH_TEST): $(GROWTH_DIR)/test_growth.o $(GROWTH_DIR)/caller_2_0.o $(GROWTH_LIB) $(filter %.o,$(CMOCKA_LIB))
	$(CXX) $(OPT) $(GROWTH_ASAN) -o $@ $(GROWTH_DIR)/test_growth.o $(GROWTH_DIR)/caller_2_0.o $(GROWTH_LIB) \
	  $(CMOCKA_LIB) $(FIXMATH_LIB) -lm $(LINK_EXTRA)

.PHONY: test-growth
test-growth: $(GROWTH_TEST)
	@$(RUN) $(GROWTH_TEST) > $(GROWTH_DIR)/test_growth.log 2>&1 || { cat $(GROWTH_DIR)/test_growth.log; echo "test-growth: FAILED"; exit 1; }
	@echo "test-growth: a 2.0 caller and every struct_size from the 2.0 size to the library's served alike by a library with longer structs, other sizes refused ($$(grep -c '^\[       OK \]' $(GROWTH_DIR)/test_growth.log) tests passed$(if $(GROWTH_ASAN),, without AddressSanitizer))"

TEST_EXTRA += test-growth

-include $(GROWTH_LIB_OBJ:.o=.d)
