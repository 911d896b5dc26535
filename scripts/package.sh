#!/usr/bin/env bash
# Builds every FMU's shared library against glibc 2.17 (cargo zigbuild, zig from .venv) and packs
# build/<Name>.fmu, build/fmi3/<Name>.fmu and the system files build/ssp/, then each system as one
# container FMU in build/containers/ (fmucontainer, from .venv). Arguments go to the packager:
# --native packs the host build instead.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ " $* " != *" --native "* && " $* " != *" --descriptions "* && " $* " != *" --references "* && " $* " != *" --ssp "* ]]; then
    zig=$(.venv/bin/python -c 'import os, ziglang; print(os.path.join(os.path.dirname(ziglang.__file__), "zig"))')
    export CARGO_ZIGBUILD_ZIG_PATH="$zig"
fi
cargo run --release --quiet --bin package -- "$@"
# The composite cars as single FMUs, from the system files just written (not for --descriptions or
# --references, which write no FMU).
if [[ " $* " != *" --descriptions "* && " $* " != *" --references "* ]]; then
    .venv/bin/powertrain containers
fi
