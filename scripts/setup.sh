#!/usr/bin/env bash
# Installs, on a fresh machine, everything the project needs, then builds it. Safe to re-run:
# each part is skipped when it is already in place.
#   - Debian packages: python3-venv where the interpreter lacks venv (apt-get).
#   - A Python virtual environment in .venv (git-ignored) with the pinned packages of
#     scripts/requirements.txt: fmpy, libcosimpy (DNV's libcosim, a second importer), numpy,
#     matplotlib, pytest, lxml, ecospy (NTNU's Ecos, with Debian's libtbb12), pythonfmu (to build
#     another team's FMU in the tests), fmu-manipulation-toolbox (fmucontainer, for the composite
#     cars as single FMUs); then this project's
#     tools (scripts/pyproject.toml) in editable mode: the `powertrain` command.
#   - cargo-zigbuild (crates.io, pinned) and zig (ziglang, PyPI, in .venv) for the glibc 2.17
#     release build; binutils for objdump.
#   - The Rust workspace in release mode (crates from crates.io, locked by Cargo.lock).
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v cargo >/dev/null; then
    echo "setup: cargo is not on PATH; this project needs the Rust toolchain of its machine image" >&2
    exit 1
fi

# The test command checks formatting and lints; both tools ship with the machine's toolchain.
if ! cargo fmt --version >/dev/null 2>&1 || ! cargo clippy --version >/dev/null 2>&1; then
    echo "setup: adding rustfmt and clippy to the toolchain"
    rustup component add rustfmt clippy
fi

PY=${PYTHON:-python3}
if ! "$PY" -c 'import venv, ensurepip' 2>/dev/null; then
    echo "setup: installing python3-venv"
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv >/dev/null
fi

want=$(sha256sum scripts/requirements.txt | cut -d' ' -f1)
stamp=.venv/.requirements.sha256
if [[ ! -x .venv/bin/python || ! -f $stamp || $(cat "$stamp") != "$want" ]]; then
    echo "setup: creating .venv with scripts/requirements.txt"
    rm -rf .venv
    "$PY" -m venv .venv
    .venv/bin/pip install --quiet --disable-pip-version-check -r scripts/requirements.txt
    echo "$want" > "$stamp"
fi
# The project's own tools, the `powertrain` command (scripts/powertrain_tools/), installed in
# editable mode so that a change of the code needs no reinstall; setuptools is pinned above.
tools_want=$(sha256sum scripts/pyproject.toml | cut -d' ' -f1)
tools_stamp=.venv/.tools.sha256
if [[ ! -x .venv/bin/powertrain || ! -f $tools_stamp || $(cat "$tools_stamp") != "$tools_want" ]]; then
    echo "setup: installing the powertrain command into .venv"
    .venv/bin/pip install --quiet --disable-pip-version-check --no-build-isolation --no-deps -e scripts
    echo "$tools_want" > "$tools_stamp"
fi

# The released FMU libraries are linked against glibc 2.17 by cargo-zigbuild (with zig from the
# ziglang package in .venv); objdump checks the result in the tests.
CARGO_ZIGBUILD_VERSION=0.24.1
if ! cargo-zigbuild --version 2>/dev/null | grep -q "$CARGO_ZIGBUILD_VERSION"; then
    echo "setup: installing cargo-zigbuild $CARGO_ZIGBUILD_VERSION"
    cargo install cargo-zigbuild --version "$CARGO_ZIGBUILD_VERSION" --locked --quiet
fi
if ! command -v objdump >/dev/null; then
    echo "setup: installing binutils (objdump)"
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq binutils >/dev/null
fi

# Ecos (ecospy, a second co-simulation engine in the tests, and an FMI 3.0 importer) links
# Debian's oneTBB runtime.
if ! ldconfig -p | grep -q 'libtbb\.so\.12'; then
    echo "setup: installing libtbb12 (for Ecos)"
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libtbb12 >/dev/null
fi

echo "setup: building the Rust workspace (release)"
cargo build --release --workspace --quiet
