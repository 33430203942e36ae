# expcoords — the two commands: `make demo` and `make test`.
VENV   := .venv
PY     := $(abspath $(VENV))/bin/python
export PATH := $(abspath $(VENV))/bin:$(PATH)
# Dev-mode numerics are the release numerics: build the extension optimised.
MATURIN_FLAGS ?= --release

.PHONY: demo test build venv frameworks rust-test py-test lint bench bench-dask bench-rust docs clean

$(VENV)/.stamp: requirements-dev.txt
	python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements-dev.txt
	touch $@

venv: $(VENV)/.stamp

# The JAX and PyTorch backends' test dependencies: `make test` only, never `make demo`.
$(VENV)/.frameworks: $(VENV)/.stamp requirements-frameworks.txt
	$(PY) -m pip install --quiet -r requirements-frameworks.txt
	touch $@

frameworks: $(VENV)/.frameworks

build: venv
	$(PY) -m maturin develop --quiet $(MATURIN_FLAGS)

demo: build
	$(VENV)/bin/expcoords tour

rust-test:
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets --locked -- -D warnings
	cargo test --workspace --locked
	# The core without std (`#![no_std]`, float functions from libm): built and tested.
	cargo build -p expcoords --no-default-features --features libm --locked
	cargo test -p expcoords --no-default-features --features libm --locked
	RUSTDOCFLAGS="-D warnings" cargo doc -p expcoords --no-deps --locked --quiet

py-test: build frameworks
	# Two processes on CI's two cores (pytest-xdist): measured 19 % faster on the backend tests,
	# whose XLA and torch already use both cores in part.
	$(PY) -m pytest -q -n logical
	$(PY) -m ruff check python tests benchmarks tools
	$(PY) -m ruff format --check python tests benchmarks tools
	$(PY) -m mypy python/expcoords
	$(PY) -m mypy.stubtest expcoords --allowlist stubtest-allowlist.txt

test: rust-test py-test docs

# The documentation site (Sphinx, numpydoc, pydata-sphinx-theme); warnings are errors.
docs: build
	$(PY) -m sphinx -b html -W --keep-going -q docs docs/_build/html

bench: build frameworks
	-$(PY) -m pip install --quiet -r benchmarks/requirements-bench.txt
	$(PY) benchmarks/bench.py --markdown docs/performance_table.md
	$(PY) benchmarks/bench_scipy_parity.py --markdown docs/scipy_parity_table.md
	$(PY) benchmarks/bench_trajectory.py --markdown docs/performance_trajectory.md
	$(PY) benchmarks/bench_frameworks.py --markdown docs/framework_performance_table.md

# exp + log of 1e8 float32 rotation vectors: expcoords.dask on a 2-process LocalCluster vs
# in-process numpy over the same chunks of 1e6 (minutes; never run by `make test`).
bench-dask: build
	$(PY) benchmarks/bench_dask.py

# Rust-only single-thread numbers (criterion; its own workspace, never built by `make test`).
bench-rust:
	cd benchmarks/rust && cargo bench --bench so3 -- --warm-up-time 1 --measurement-time 3
	cd benchmarks/rust && cargo bench --bench trajectory -- --warm-up-time 1 --measurement-time 3

clean:
	rm -rf $(VENV) target docs/_build docs/_generated

# --- Hardening (optional, need the nightly toolchain; not part of `make test`) ---
NIGHTLY     ?= nightly
HOST_TARGET ?= x86_64-unknown-linux-gnu
FUZZ_TIME   ?= 120
FUZZ_TARGETS := core branch jacobian toolkit motion

.PHONY: sanitize asan tsan fuzz

# AddressSanitizer over the core's whole test suite; ThreadSanitizer over the core's concurrency
# test and the bindings' rayon loops (the unit tests of crates/expcoords-py: parallel.rs and
# broadcast.rs, with EXPCOORDS_TSAN=1, see `on_each_pool` in parallel.rs). Separate target dirs
# so the instrumented builds never mix with the normal one. std is not rebuilt with TSan (no
# rust-src): what that leaves invisible, and why each suppression is outside our code, is in
# tsan-suppressions.txt.
sanitize: asan tsan

asan:
	RUSTFLAGS="-Zsanitizer=address" \
	CARGO_TARGET_DIR=target/asan \
	cargo +$(NIGHTLY) test -p expcoords --target $(HOST_TARGET) --lib --tests

TSAN_ENV := RUSTFLAGS="-Zsanitizer=thread -Cunsafe-allow-abi-mismatch=sanitizer" \
	TSAN_OPTIONS="halt_on_error=1 suppressions=$(abspath tsan-suppressions.txt)" \
	CARGO_TARGET_DIR=target/tsan

tsan:
	$(TSAN_ENV) cargo +$(NIGHTLY) test -p expcoords --target $(HOST_TARGET) --test threads
	$(TSAN_ENV) EXPCOORDS_TSAN=1 \
	cargo +$(NIGHTLY) test -p expcoords-py --target $(HOST_TARGET) --lib

# libFuzzer (cargo install cargo-fuzz): FUZZ_TIME seconds per target; new inputs go to
# target/fuzz-corpus/<target>, the seeds in fuzz/corpus/<target> are only read.
fuzz:
	cd fuzz && for t in $(FUZZ_TARGETS); do \
	  mkdir -p ../target/fuzz-corpus/$$t && \
	  cargo +$(NIGHTLY) fuzz run $$t ../target/fuzz-corpus/$$t corpus/$$t -- \
	    -max_total_time=$(FUZZ_TIME) -timeout=5 -max_len=2048 -print_final_stats=1 || exit 1; \
	done
