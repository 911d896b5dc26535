#!/usr/bin/env bash
# Runs every test: the set-up first (a no-op when done), the formatting and lint checks, then the
# Rust unit and C-API integration tests, fmpy's validation of every packaged FMU, the cross-check
# replays, the fmpy/libcosim tests and the command-line tool's, a minute of fuzzing, and last a
# check that none of it changed the source tree (docs/testing.md says what each stage covers).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/tree.sh
tree_before=$(tree_state)
scripts/setup.sh
scripts/package.sh
echo "== cargo fmt --check, cargo clippy -D warnings"
cargo fmt --all --check
cargo clippy --workspace --all-targets --release --quiet -- -D warnings
echo "== cargo test"
cargo test --workspace --release
echo "== the library's unit tests without the build tools (the physics needs none of them)"
cargo test --release --lib --no-default-features --quiet
echo "== fmpy validation"
.venv/bin/powertrain validate
echo "== cross-check: every reference case replayed in fmpy and libcosim, then fmpy's validators"
PYTHONWARNINGS=ignore::DeprecationWarning .venv/bin/powertrain cross-check
echo "== pytest (fmpy, libcosim, the command-line tool, the docs)"
.venv/bin/python -m pytest -q tests/python
echo "== fuzz targets, a minute in all (scripts/fuzz.sh runs them longer)"
scripts/fuzz.sh 60
echo "== the source tree"
tree_unchanged "$tree_before" test.sh
