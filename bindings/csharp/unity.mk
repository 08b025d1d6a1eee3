# make unity-package: the Unity package with its native plugins (tools/unity-package.sh): the
# Linux x86-64 libmfp.so of this build, mfp.dll from make windows, and libmfp.a for WebGL from
# make wasm, each with the import settings of its platform, in $(B)/unity/com.mfp.footplacement/
# and as the tarball the Package Manager installs, $(B)/unity/com.mfp.footplacement-<version>.tgz.
UNITY_OUT := $(B)/unity
UNITY_PLUGINS := $(B)/libmfp.so.$(VERSION) $(B)/windows/mfp.dll $(B)/wasm/libmfp.a

.PHONY: unity-package test-unity-package
unity-package: windows wasm $(SHARED)
	@tools/unity-package.sh $(UNITY_OUT) $(UNITY_PLUGINS)

# In make test, once test-windows and test-wasm have built their libraries.
test-unity-package: test-windows test-wasm $(SHARED)
	@tools/unity-package.sh $(UNITY_OUT) $(UNITY_PLUGINS) > /dev/null
	@tests/check-unity-tarball.sh $(UNITY_OUT)/com.mfp.footplacement-$(VERSION).tgz $(UNITY_PLUGINS)

ifeq ($(CROSS)$(PLATFORM),elf)
TEST_EXTRA += test-unity-package
endif
