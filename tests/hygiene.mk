# The tree's own checks, run natively only (they read files, or build for this machine):
# - check-build-hygiene: a build installs nothing, install-deps.sh copes without dpkg, a missing
#   libfixmath is named, and FIXMATH_SRC builds it in (tests/check-build-hygiene.sh); libfixmath's
#   source comes from make deps-windows;
# - check-source-list: capi/library-sources.txt names exactly the library's sources;
# - check-doc-citations: every citation of docs/ names a section that exists.
.PHONY: check-build-hygiene check-source-list check-doc-citations
check-build-hygiene: deps-windows
	@tests/check-build-hygiene.sh "$(MAKE)" $(abspath $(DEPS_DIR))/src/libfixmath

check-source-list:
	@tests/check-source-list.sh

check-doc-citations:
	@tests/check-doc-citations.sh

ifeq ($(CROSS)$(PLATFORM),elf)
TEST_EXTRA += check-build-hygiene check-source-list check-doc-citations
endif
