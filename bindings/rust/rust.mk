# The Rust binding, a workspace of two crates (mfp-sys, the raw ABI; mfp, the
# safe API): cargo test (offline, no dependencies) tests both, with its target
# folder in $(B)/rust; mfp-sys/build.rs builds its own libmfp.a there through
# this Makefile. Included by the top-level Makefile. cargo test also builds
# examples/readme.rs, README's Rust example, which must print what the C one does, and
# examples/engine_frame.rs, docs/INTEGRATION.md's, whose output must fit its scene's geometry
# (tests/check-engine-frame.sh).
RUST_OUT := $(abspath $(B))/rust
CARGO ?= $(or $(shell command -v cargo 2>/dev/null),$(wildcard $(HOME)/.cargo/bin/cargo),cargo)

.PHONY: test-rust
BINDING_TESTS += test-rust

# The parent make's jobserver is not passed on (cargo runs its own and hands
# it to build.rs); CC, CXX and OPT are.
test-rust:
	@mkdir -p $(RUST_OUT)
	@cd bindings/rust && env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL CC="$(CC)" CXX="$(CXX)" OPT="$(OPT)" \
	  CARGO_TARGET_DIR=$(RUST_OUT) $(CARGO) test --offline -- --nocapture > $(RUST_OUT)/test.log 2>&1 \
	  || { cat $(RUST_OUT)/test.log; exit 1; }
	@tests/check-readme-example.sh rust bindings/rust/examples/readme.rs
	@out=$$($(RUST_OUT)/debug/examples/readme) && [ "$$out" = "placed ankle y = 0.1000, ik weight 1.00" ] \
	  || { echo "test-rust: README's example printed '$$out'"; exit 1; }
	@tests/check-engine-frame.sh "Rust" $(RUST_OUT)/debug/examples/engine_frame
	@echo "test-rust: $$(sed -n 's/ golden traces match/ golden traces match/p' $(RUST_OUT)/test.log), \
	$$(awk '/^test result: ok/ { n += $$4 } END { print n }' $(RUST_OUT)/test.log) tests passed"
