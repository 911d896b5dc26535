#!/usr/bin/env bash
# Runs every test: the set-up first (a no-op when done), the formatting and lint checks, then the
# Rust unit and C-API integration tests, fmpy's validation of every packaged FMU, and the
# fmpy/libcosim tests.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/package.sh
echo "== cargo fmt --check, cargo clippy -D warnings"
cargo fmt --all --check
cargo clippy --workspace --all-targets --release --quiet -- -D warnings
echo "== cargo test"
cargo test --workspace --release
echo "== fmpy validation"
.venv/bin/python scripts/validate.py
echo "== cross-check: every reference case replayed in fmpy and libcosim, then fmpy's validators"
.venv/bin/python -W ignore::DeprecationWarning scripts/cross_check.py
echo "== pytest (fmpy and libcosim)"
.venv/bin/python -m pytest -q tests/python
echo "== fuzz targets, a minute in all (scripts/fuzz.sh runs them longer)"
scripts/fuzz.sh 60
