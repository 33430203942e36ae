# expcoords — the two commands: `make demo` and `make test`.
VENV   := .venv
PY     := $(abspath $(VENV))/bin/python
export PATH := $(abspath $(VENV))/bin:$(PATH)
# Dev-mode numerics are the release numerics: build the extension optimised.
MATURIN_FLAGS ?= --release

.PHONY: demo test build venv rust-test py-test lint bench bench-rust docs clean

$(VENV)/.stamp: requirements-dev.txt
	python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements-dev.txt
	touch $@

venv: $(VENV)/.stamp

build: venv
	$(PY) -m maturin develop --quiet $(MATURIN_FLAGS)

demo: build
	$(VENV)/bin/expcoords tour

rust-test:
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets --locked -- -D warnings
	cargo test --workspace --locked

py-test: build
	$(PY) -m pytest -q
	$(PY) -m ruff check python tests benchmarks tools
	$(PY) -m ruff format --check python tests benchmarks tools
	$(PY) -m mypy python/expcoords
	$(PY) -m mypy.stubtest expcoords --allowlist stubtest-allowlist.txt

test: rust-test py-test docs

# The documentation site (Sphinx, numpydoc, pydata-sphinx-theme); warnings are errors.
docs: build
	$(PY) -m sphinx -b html -W --keep-going -q docs docs/_build/html

bench: build
	$(PY) benchmarks/bench.py

# Rust-only single-thread numbers (criterion; its own workspace, never built by `make test`).
bench-rust:
	cd benchmarks/rust && cargo bench --bench so3 -- --warm-up-time 1 --measurement-time 3

clean:
	rm -rf $(VENV) target docs/_build docs/_generated
