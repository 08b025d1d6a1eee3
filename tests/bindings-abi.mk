# check-bindings-abi: the Rust binding's sys module and the C# binding's Runtime copy mfp.h's
# constants, struct fields, function signatures and typedefs by hand; tests/check-bindings-abi.pl
# holds them to the header (through the fixed mapping rules its comments give), and
# tests/check-bindings-abi-selftest.sh proves it fails, naming the item, for each kind of change.
# Reads text only: no build needed.
.PHONY: check-bindings-abi
check-bindings-abi:
	@perl tests/check-bindings-abi.pl capi/include/mfp.h bindings/rust/mfp-sys/src bindings/csharp/Runtime
	@tests/check-bindings-abi-selftest.sh

ifeq ($(CROSS)$(PLATFORM),elf)
TEST_EXTRA += check-bindings-abi
endif
