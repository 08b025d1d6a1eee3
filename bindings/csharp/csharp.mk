# The C# binding: Mfp.dll from Runtime/*.cs; its NUnit tests, run under Mono by nunit-console (NUnit 2.6,
# Debian's libnunit-cil-dev and nunit-console) against $(B)/libmfp.so:
# - Mfp.Tests.dll from Tests~/Runtime/*.cs: the binding and the native library only (Unity's Test Runner
#   could run it too, see Tests~/README.md);
# - Mfp.Tests.Mono.dll from Tests~/Mono/*.cs: the Unity adapter (Runtime/Unity) driven through stubs of
#   UnityEngine (Tests~/Mono/UnityStubs.cs), so Mono-only; it uses Mfp.Tests.dll's helpers.
# libfixref.so is the real libfixmath, for the tests to compare Fixed's operators with. The tests find the
# golden traces through MFP_GOLDEN_TRACES.
CS_DIR     := $(B)/csharp
CS_RUNTIME := $(sort $(wildcard bindings/csharp/Runtime/*.cs))
CS_UNITY   := $(sort $(wildcard bindings/csharp/Runtime/Unity/*.cs))
CS_TESTS   := $(sort $(wildcard bindings/csharp/Tests~/Runtime/*.cs))
CS_MONO    := $(sort $(wildcard bindings/csharp/Tests~/Mono/*.cs))
CS_FLAGS   := -langversion:7.2 -unsafe -warnaserror+ -nologo
# The NUnit framework the tests compile against (the one nunit-console loads from the GAC).
CS_NUNIT   := $(firstword $(wildcard /usr/lib/cli/nunit.framework-*/nunit.framework.dll))

$(CS_DIR)/Mfp.dll: $(CS_RUNTIME)
	@mkdir -p $(CS_DIR)
	@mcs $(CS_FLAGS) -target:library -doc:$(CS_DIR)/Mfp.xml -out:$@ $(CS_RUNTIME) > $(CS_DIR)/build.log 2>&1 \
	  || { cat $(CS_DIR)/build.log; exit 1; }

.PHONY: csharp-nunit
csharp-nunit:
	@[ -n "$(CS_NUNIT)" ] && command -v nunit-console > /dev/null \
	  || { echo "test-csharp: NUnit 2.6 is missing (libnunit-cil-dev, nunit-console): run make deps"; exit 1; }

# The folders too: a test file removed must rebuild the dll without it.
$(CS_DIR)/Mfp.Tests.dll: $(CS_DIR)/Mfp.dll $(CS_TESTS) bindings/csharp/Tests~/Runtime | csharp-nunit
	@mcs $(CS_FLAGS) -target:library -r:$(CS_DIR)/Mfp.dll -r:$(CS_NUNIT) -out:$@ $(abspath $(CS_TESTS)) \
	  > $(CS_DIR)/build-tests.log 2>&1 || { cat $(CS_DIR)/build-tests.log; exit 1; }

$(CS_DIR)/Mfp.Tests.Mono.dll: $(CS_DIR)/Mfp.dll $(CS_DIR)/Mfp.Tests.dll $(CS_MONO) $(CS_UNITY) bindings/csharp/Tests~/Mono | csharp-nunit
	@mcs $(CS_FLAGS) -target:library -define:UNITY_5_3_OR_NEWER -r:$(CS_DIR)/Mfp.dll -r:$(CS_DIR)/Mfp.Tests.dll -r:$(CS_NUNIT) \
	  -out:$@ $(CS_MONO) $(CS_UNITY) > $(CS_DIR)/build-tests-mono.log 2>&1 || { cat $(CS_DIR)/build-tests-mono.log; exit 1; }

$(CS_DIR)/libfixref.so:
	@mkdir -p $(CS_DIR)
	@$(CC) -shared -o $@ -Wl,--whole-archive $$($(CC) -print-file-name=liblibfixmath.a) -Wl,--no-whole-archive

# nunit-console exits non-zero on a failed test; a test it could not run (not-run, invalid: a wrong
# signature, say) fails too. The summary line: the trace counts the trace tests print (tests.out),
# the test count from NUnit's result (TestResult.xml).
CS_RESULT_ATTR = sed -n 's/.*<test-results [^>]* $(1)="\([0-9]*\)".*/\1/p' $(CS_DIR)/TestResult.xml
.PHONY: test-csharp
test-csharp: $(SHARED) $(CS_DIR)/Mfp.Tests.dll $(CS_DIR)/Mfp.Tests.Mono.dll $(CS_DIR)/libfixref.so $(TRACES)
	@rm -f $(CS_DIR)/TestResult.xml $(CS_DIR)/tests.out
	@cd $(CS_DIR) && MFP_GOLDEN_TRACES=$(abspath tests/golden/traces) LD_LIBRARY_PATH=$(abspath $(CS_DIR)):$(abspath $(B)) \
	  nunit-console -nologo -noshadow -labels -result=TestResult.xml -out=tests.out Mfp.Tests.dll Mfp.Tests.Mono.dll \
	  > tests.log 2>&1 || { cat tests.log; echo "test-csharp: NUnit reported failures (above)"; exit 1; }
	@total=$$($(call CS_RESULT_ATTR,total)); notrun=$$($(call CS_RESULT_ATTR,not-run)); invalid=$$($(call CS_RESULT_ATTR,invalid)); \
	  [ -n "$$total" ] && [ "$$total" -gt 0 ] && [ "$$notrun" = 0 ] && [ "$$invalid" = 0 ] \
	  || { cat $(CS_DIR)/tests.log; echo "test-csharp: $$total tests, $$notrun not run, $$invalid invalid"; exit 1; }; \
	  traces=$$(sed -n 's/^golden traces: \(.*\) match (\(.*\))$$/\1 golden traces match (\2)/p' $(CS_DIR)/tests.out); \
	  two=$$(sed -n 's/^golden traces in two phases: \(.*\) match$$/\1/p' $(CS_DIR)/tests.out); \
	  [ -n "$$traces" ] && [ -n "$$two" ] || { echo "test-csharp: no golden trace counts in $(CS_DIR)/tests.out"; exit 1; }; \
	  echo "test-csharp: $$traces, $$two in two phases too, $$total tests passed"
	@$(MAKE) --no-print-directory -s test-csharp-example

# README's C# example (Samples~/Examples/Readme.cs, shown verbatim) must print what its C example prints.
$(CS_DIR)/Readme.exe: bindings/csharp/Samples~/Examples/Readme.cs $(CS_DIR)/Mfp.dll
	@mcs $(CS_FLAGS) -target:exe -r:$(CS_DIR)/Mfp.dll -out:$@ $< > $(CS_DIR)/build-example.log 2>&1 \
	  || { cat $(CS_DIR)/build-example.log; exit 1; }

# docs/INTEGRATION.md's C# example (Samples~/Examples/EngineFrame.cs, an engine frame feeding its own IK),
# its output held to its scene's geometry (tests/check-engine-frame.sh).
$(CS_DIR)/EngineFrame.exe: bindings/csharp/Samples~/Examples/EngineFrame.cs $(CS_DIR)/Mfp.dll
	@mcs $(CS_FLAGS) -target:exe -r:$(CS_DIR)/Mfp.dll -out:$@ $< > $(CS_DIR)/build-engine-frame.log 2>&1 \
	  || { cat $(CS_DIR)/build-engine-frame.log; exit 1; }

.PHONY: test-csharp-example
test-csharp-example: $(SHARED) $(CS_DIR)/Readme.exe $(CS_DIR)/EngineFrame.exe
	@tests/check-readme-example.sh csharp bindings/csharp/Samples~/Examples/Readme.cs
	@out=$$(cd $(CS_DIR) && LD_LIBRARY_PATH=$(abspath $(B)) mono Readme.exe) && [ "$$out" = "placed ankle y = 0.1000, ik weight 1.00" ] \
	  || { echo "test-csharp: README's example printed '$$out'"; exit 1; }
	@LD_LIBRARY_PATH=$(abspath $(B)) tests/check-engine-frame.sh "C#" mono $(CS_DIR)/EngineFrame.exe

BINDING_TESTS += test-csharp
