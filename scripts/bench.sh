#!/usr/bin/env bash
# The benchmarks: criterion through the C API for each FMU, then the ElectricVehicle against
# NREL's FASTSim (installed here into .venv from scripts/requirements-bench.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/package.sh
.venv/bin/pip install --quiet --disable-pip-version-check -r scripts/requirements-bench.txt
cargo bench
.venv/bin/powertrain bench "$@"
