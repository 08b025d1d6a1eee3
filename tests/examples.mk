# test-examples: docs/INTEGRATION.md's worked example in C (examples/integration/engine_frame.c),
# built against the static and again the shared library, run, and its output held to the geometry
# of its scene (tests/check-engine-frame.sh); then every code excerpt the document quotes from the
# four examples must be the example's text (tests/check-integration-examples.sh). The C++, C# and
# Rust examples are built and run by test-cpp, test-csharp and test-rust.

EXAMPLE_DIR := $(B)/examples
EXAMPLE_CFLAGS := -std=c99 $(WARN) $(OPT) -Icapi/include

$(EXAMPLE_DIR)/engine_frame.o: examples/integration/engine_frame.c capi/include/mfp.h
	@mkdir -p $(dir $@)
	$(CC) $(EXAMPLE_CFLAGS) -c $< -o $@

# The static library holds C++: link as the test programs do.
$(EXAMPLE_DIR)/engine_frame-static: $(EXAMPLE_DIR)/engine_frame.o $(STATIC)
	$(CXX) $(OPT) -o $@ $< $(STATIC) $(FIXMATH_LIB) -lm

$(EXAMPLE_DIR)/engine_frame-shared: $(EXAMPLE_DIR)/engine_frame.o $(SHARED)
	$(CC) $(OPT) -o $@ $< -L$(B) -lmfp

.PHONY: test-examples
test-examples: $(EXAMPLE_DIR)/engine_frame-static $(EXAMPLE_DIR)/engine_frame-shared
	@tests/check-engine-frame.sh "C (libmfp.a)" --rollback $(EXAMPLE_DIR)/engine_frame-static
	@LD_LIBRARY_PATH=$(abspath $(B)) tests/check-engine-frame.sh "C (libmfp.so)" --rollback $(EXAMPLE_DIR)/engine_frame-shared
	@tests/check-integration-examples.sh docs/INTEGRATION.md

ifeq ($(CROSS)$(PLATFORM),elf)
TEST_EXTRA += test-examples
endif
