# check-build-hygiene: a build installs nothing, install-deps.sh copes without dpkg, a missing
# libfixmath is named, and FIXMATH_SRC builds it in (tests/check-build-hygiene.sh). libfixmath's
# source comes from make deps-windows.
.PHONY: check-build-hygiene
check-build-hygiene: deps-windows
	@tests/check-build-hygiene.sh "$(MAKE)" $(abspath $(DEPS_DIR))/src/libfixmath

ifeq ($(CROSS)$(PLATFORM),elf)
TEST_EXTRA += check-build-hygiene
endif

.PHONY: check-source-list
check-source-list:
	@tests/check-source-list.sh

ifeq ($(CROSS)$(PLATFORM),elf)
TEST_EXTRA += check-source-list
endif

.PHONY: check-doc-citations
check-doc-citations:
	@tests/check-doc-citations.sh

ifeq ($(CROSS)$(PLATFORM),elf)
TEST_EXTRA += check-doc-citations
endif
