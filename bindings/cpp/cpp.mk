# test-cpp: the header-only C++ binding (bindings/cpp/mfp.hpp): its cmocka suite, and every golden
# trace replayed through it, by the raycast callback and again in two phases (plus corrupted
# copies, which must be caught either way). Built with exceptions
# and RTTI on, as user code is, against the static library; natively, the suite runs once more
# built by clang with ASan + UBSan (the binding's own code instrumented).

CPP_BINDING_DIR := $(B)/bindings/cpp
CPP_BINDING_HDR := $(wildcard bindings/cpp/*.hpp bindings/cpp/mfp/*.hpp bindings/cpp/tests/*.hpp)
CPP_BINDING_CXX := $(CXX) -std=c++17 $(WARN) $(OPT) -Ibindings/cpp -Icapi/include -Itools/trace

$(CPP_BINDING_DIR)/%: bindings/cpp/tests/%.cpp $(CPP_BINDING_HDR) tools/trace/trace_io.h $(STATIC)
	@mkdir -p $(dir $@)
	$(CPP_BINDING_CXX) -o $@ $< $(STATIC) -lcmocka $(FIXMATH_LIB) -lm

# The result-returning API's suite (tests/test_results.cpp), built both ways: with exceptions and
# RTTI, and with -fno-exceptions -fno-rtti (as many engines build), where the try_ forms are all
# there is; the latter runs under ASan + UBSan as well.
CPP_NO_EXCEPTIONS := -fno-exceptions -fno-rtti -DMFP_TEST_EXCEPTIONS=0
$(CPP_BINDING_DIR)/test_results: bindings/cpp/tests/test_results.cpp $(CPP_BINDING_HDR) $(STATIC)
	@mkdir -p $(dir $@)
	$(CPP_BINDING_CXX) -DMFP_TEST_EXCEPTIONS=1 -o $@ $< $(STATIC) -lcmocka $(FIXMATH_LIB) -lm
$(CPP_BINDING_DIR)/no-exceptions/test_results: bindings/cpp/tests/test_results.cpp $(CPP_BINDING_HDR) $(STATIC)
	@mkdir -p $(dir $@)
	$(CPP_BINDING_CXX) $(CPP_NO_EXCEPTIONS) -o $@ $< $(STATIC) -lcmocka $(FIXMATH_LIB) -lm
$(CPP_BINDING_DIR)/sanitize/no-exceptions/test_results: bindings/cpp/tests/test_results.cpp $(CPP_BINDING_HDR) $(STATIC)
	@mkdir -p $(dir $@)
	clang++ -std=c++17 $(WARN) $(SAN_OPT) $(CPP_NO_EXCEPTIONS) -Ibindings/cpp -Icapi/include -o $@ $< $(STATIC) -lcmocka $(FIXMATH_LIB) -lm
CPP_RESULTS_SUITES := $(addprefix $(CPP_BINDING_DIR)/,test_results no-exceptions/test_results sanitize/no-exceptions/test_results)

.PHONY: test-cpp
$(CPP_BINDING_DIR)/sanitize/%: bindings/cpp/tests/%.cpp $(CPP_BINDING_HDR) tools/trace/trace_io.h $(STATIC)
	@mkdir -p $(dir $@)
	clang++ -std=c++17 $(WARN) $(SAN_OPT) -Ibindings/cpp -Icapi/include -Itools/trace -o $@ $< $(STATIC) -lcmocka $(FIXMATH_LIB) -lm

# test_abi2: ABI 2.0's limb settings and moving ground through the binding; test_pelvis_body: its
# pelvis settings and body rotation (each also under ASan + UBSan).
CPP_ABI2_SUITES := $(addprefix $(CPP_BINDING_DIR)/,test_abi2 test_pelvis_body sanitize/test_abi2 sanitize/test_pelvis_body)
test-cpp: $(CPP_BINDING_DIR)/test_binding $(CPP_BINDING_DIR)/replay $(CPP_BINDING_DIR)/sanitize/test_binding $(CPP_RESULTS_SUITES) $(CPP_ABI2_SUITES)
	@$(CPP_BINDING_DIR)/test_binding > $(CPP_BINDING_DIR)/test.log 2>&1 || { cat $(CPP_BINDING_DIR)/test.log; exit 1; }
	@$(CPP_BINDING_DIR)/sanitize/test_binding > $(CPP_BINDING_DIR)/sanitize.log 2>&1 || { cat $(CPP_BINDING_DIR)/sanitize.log; exit 1; }
	@rm -f $(CPP_BINDING_DIR)/abi2.log
	@for suite in $(CPP_ABI2_SUITES); do $$suite >> $(CPP_BINDING_DIR)/abi2.log 2>&1 || { cat $(CPP_BINDING_DIR)/abi2.log; exit 1; }; done
	@rm -f $(CPP_BINDING_DIR)/results.log
	@for suite in $(CPP_RESULTS_SUITES); do $$suite >> $(CPP_BINDING_DIR)/results.log 2>&1 || { cat $(CPP_BINDING_DIR)/results.log; exit 1; }; done
	@$(CPP_BINDING_DIR)/replay $(TRACES) > $(CPP_BINDING_DIR)/replay.log 2>&1 || { cat $(CPP_BINDING_DIR)/replay.log; exit 1; }
	@$(CPP_BINDING_DIR)/replay --corrupt $(TRACES) >> $(CPP_BINDING_DIR)/replay.log 2>&1 || { cat $(CPP_BINDING_DIR)/replay.log; exit 1; }
	@$(CPP_BINDING_DIR)/replay --two-phase $(TRACES) >> $(CPP_BINDING_DIR)/replay.log 2>&1 || { cat $(CPP_BINDING_DIR)/replay.log; exit 1; }
	@$(CPP_BINDING_DIR)/replay --two-phase --corrupt $(TRACES) >> $(CPP_BINDING_DIR)/replay.log 2>&1 || { cat $(CPP_BINDING_DIR)/replay.log; exit 1; }
	@echo "test-cpp: $$(grep 'traces match' $(CPP_BINDING_DIR)/replay.log | paste -sd ';' | sed 's/;/; /'), $$(grep 'corrupted' $(CPP_BINDING_DIR)/replay.log | paste -sd ';' | sed 's/;/; /'); $$(grep -o '[0-9]* test(s)' $(CPP_BINDING_DIR)/test.log | tail -n 1) passed (also under ASan + UBSan); ABI 2.0 additions: $$(grep PASSED $(CPP_BINDING_DIR)/abi2.log | head -n 2 | grep -o '[0-9]*' | paste -sd '+' | sed 's/+/ + /g') test(s) passed (also under ASan + UBSan); results API: $$(grep PASSED $(CPP_BINDING_DIR)/results.log | grep -o '[0-9]*' | paste -sd '+' | sed 's/+/ + /g') test(s) passed (with exceptions; without exceptions and RTTI, also under ASan + UBSan)"

BINDING_TESTS += test-cpp

# docs/INTEGRATION.md's C++ example (examples/engine_frame.cpp, an engine frame on the reference
# ground with GLM maths): built as user code is, run, and its output held to its scene's geometry
# (tests/check-engine-frame.sh). Part of test-cpp.
$(CPP_BINDING_DIR)/examples/engine_frame: bindings/cpp/examples/engine_frame.cpp $(CPP_BINDING_HDR) $(STATIC)
	@mkdir -p $(dir $@)
	$(CPP_BINDING_CXX) -o $@ $< $(STATIC) $(FIXMATH_LIB) -lm

.PHONY: test-cpp-example
test-cpp-example: $(CPP_BINDING_DIR)/examples/engine_frame
	@tests/check-engine-frame.sh "C++" $(CPP_BINDING_DIR)/examples/engine_frame

test-cpp: test-cpp-example
