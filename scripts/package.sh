#!/usr/bin/env bash
# Builds every FMU's shared library and packs build/<Name>.fmu.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --release --quiet --bin package -- "$@"
