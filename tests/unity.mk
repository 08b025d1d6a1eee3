# check-unity-package: bindings/csharp as a Unity package (tests/check-unity-package.sh): the
# .meta files tools/unity-meta.sh writes, every script under an asmdef, the license, the samples.
# Reads files only.
.PHONY: check-unity-package
check-unity-package:
	@tests/check-unity-package.sh

ifeq ($(CROSS)$(PLATFORM),elf)
TEST_EXTRA += check-unity-package
endif
