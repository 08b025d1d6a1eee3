# check-no-globals: the built libmfp.a holds no writable data and calls none
# of libfixmath's cached functions; libmfp.so holds only the toolchain's
# writable symbols (an explicit allowlist in the script): no global mutable
# state (docs/DESIGN.md, "No global state").
.PHONY: check-no-globals
check-no-globals: $(STATIC) $(SHARED)
	@NM="$(NM)" CROSS="$(CROSS)" CC="$(CC)" tests/check-no-globals.sh $(STATIC) $(SHARED)

TEST_EXTRA += check-no-globals
