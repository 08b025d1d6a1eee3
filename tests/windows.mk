# Windows x86-64, built by mingw-w64 and proven under wine (headless, a private WINEPREFIX):
#
#   make deps-windows   mingw-w64 and wine64 (Debian packages), and the upstream sources of
#                       libfixmath and cmocka (neither has a mingw package) into $(DEPS_DIR)/src
#   make windows        mfp.dll, its import library libmfp.dll.a, and a self-contained libmfp.a
#                       (libfixmath's fix16.o inside) in $(B)/windows
#   make test-windows   every cmocka test program, golden trace and the simulator's golden under
#                       wine; mfp.dll's exports and imports; the traces replayed through mfp.dll;
#                       the library compiled for mfp.dll by clang for mingw-w64 too (no -Wno-);
#                       libfixmath from source against the system's; the CMake build with
#                       mingw's toolchain (tests/check-cmake.sh --toolchain windows)
#
# make CROSS=x86_64-w64-mingw32- builds the same into $(BUILD_DIR) directly (after make
# deps-windows, or with FIXMATH_SRC and CMOCKA_SRC pointing at those sources).

WIN_CROSS := x86_64-w64-mingw32-
WIN_DIR := $(B)/windows
win_make = $(MAKE) --no-print-directory -s CROSS=$(WIN_CROSS) CC=$(WIN_CROSS)gcc CXX=$(WIN_CROSS)g++ \
  BUILD_DIR=$(WIN_DIR) DEPS_DIR=$(abspath $(DEPS_DIR))

.PHONY: windows test-windows test-windows-dll
windows: deps-windows
	+@$(win_make) all
	@echo "windows: $(WIN_DIR)/mfp.dll, $(WIN_DIR)/libmfp.dll.a, $(WIN_DIR)/libmfp.a"

test-windows: deps-windows $(B)/fixmath-digest
	+@$(win_make) all test-platform test-windows-dll $(WIN_DIR)/fixmath-digest.exe
	@tests/check-fixmath.sh $(B)/fixmath-digest $(WIN_DIR)/fixmath-digest.exe tools/wine-run.sh $(abspath $(WIN_DIR))/wineprefix
	@MFP_LIBFIXMATH_SOURCE_DIR=$(abspath $(DEPS_DIR))/src/libfixmath tests/check-cmake.sh --toolchain windows
	@tools/wine-run.sh --stop $(abspath $(WIN_DIR))/wineprefix

# In the Windows build itself: the DLL's symbols, the library under clang for mingw-w64 (compiled
# only), and every golden trace replayed by a program that links mfp.dll (dllimport, through
# libmfp.dll.a) rather than the static library.
ifeq ($(PLATFORM),windows)
$(B)/mfp-replay-dll.exe: tools/trace/replay.c $(IMPLIB)
	$(CC) -std=c99 $(WARN) $(OPT) -DMFP_DLL -Icapi/include -Itools/trace $(HOST_HEADER_INC) $(PLATFORM_DEFINES) \
	  -o $@ $< $(IMPLIB) $(LINK_EXTRA)

test-windows-dll: $(SHARED) $(B)/mfp-replay-dll.exe | check-prerequisites
	@tests/check-dll.sh $(SHARED) $(CROSS)objdump
	@tests/check-mingw-clang.sh $(FIXMATH_SRC) $(HOST_HEADERS)
	@$(MAKE) --no-print-directory -s test-traces REPLAY=$(B)/mfp-replay-dll.exe
endif

ifeq ($(CROSS)$(PLATFORM),elf)
TEST_EXTRA += test-windows
endif
