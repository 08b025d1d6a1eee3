# The C# binding: Mfp.dll from Runtime/*.cs, MfpTests.exe from Tests~/Mono/*.cs (plus the Unity adapter,
# driven through Tests~/Mono/UnityStubs.cs), run under Mono against $(B)/libmfp.so.
# libfixref.so is the real libfixmath, for the tests to compare Fixed's operators with.
CS_DIR     := $(B)/csharp
CS_RUNTIME := $(sort $(wildcard bindings/csharp/Runtime/*.cs))
CS_UNITY   := $(sort $(wildcard bindings/csharp/Runtime/Unity/*.cs))
CS_TESTS   := $(sort $(wildcard bindings/csharp/Tests~/Mono/*.cs))
CS_FLAGS   := -langversion:7.2 -unsafe -warnaserror+ -nologo

$(CS_DIR)/Mfp.dll: $(CS_RUNTIME)
	@mkdir -p $(CS_DIR)
	@mcs $(CS_FLAGS) -target:library -doc:$(CS_DIR)/Mfp.xml -out:$@ $(CS_RUNTIME) > $(CS_DIR)/build.log 2>&1 \
	  || { cat $(CS_DIR)/build.log; exit 1; }

$(CS_DIR)/MfpTests.exe: $(CS_DIR)/Mfp.dll $(CS_TESTS) $(CS_UNITY)
	@mcs $(CS_FLAGS) -target:exe -define:UNITY_5_3_OR_NEWER -r:$(CS_DIR)/Mfp.dll -out:$@ $(CS_TESTS) $(CS_UNITY) \
	  > $(CS_DIR)/build-tests.log 2>&1 || { cat $(CS_DIR)/build-tests.log; exit 1; }

$(CS_DIR)/libfixref.so:
	@mkdir -p $(CS_DIR)
	@$(CC) -shared -o $@ -Wl,--whole-archive $$($(CC) -print-file-name=liblibfixmath.a) -Wl,--no-whole-archive

.PHONY: test-csharp
test-csharp: $(SHARED) $(CS_DIR)/MfpTests.exe $(CS_DIR)/libfixref.so $(TRACES)
	@cd $(CS_DIR) && LD_LIBRARY_PATH=$(abspath $(CS_DIR)):$(abspath $(B)) mono MfpTests.exe $(abspath $(TRACES)) \
	  > tests.log 2>&1 || { cat tests.log; exit 1; }
	@tail -n 1 $(CS_DIR)/tests.log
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
