#!/usr/bin/env bash
# Mutation testing with cargo-mutants (installed here, pinned, on first use): each mutant of the
# FMI layer, the physics and the numerics (.cargo/mutants.toml) is built and judged by the fast
# tier of the tests; survivors are what the suite does not catch. Not in CI: hours on 2 cores.
#
#   scripts/mutants.sh [GLOB...] [-- cargo-mutants options]    e.g.
#   scripts/mutants.sh 'src/fmi2/**'                           the FMI layer only
#   scripts/mutants.sh -- --shard 0/4                          a quarter of everything
#
# Results in out/mutants/<name>/mutants.out/ (caught.txt, missed.txt, timeout.txt, unviable.txt),
# and a per-file table printed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
CARGO_MUTANTS_VERSION=27.1.0
if ! cargo mutants --version 2>/dev/null | grep -q "$CARGO_MUTANTS_VERSION"; then
    echo "mutants: installing cargo-mutants $CARGO_MUTANTS_VERSION"
    cargo install cargo-mutants --version "$CARGO_MUTANTS_VERSION" --locked --quiet
fi
globs=()
while [[ $# -gt 0 && "$1" != "--" ]]; do globs+=("$1"); shift; done
[[ "${1:-}" == "--" ]] && shift
[[ ${#globs[@]} -eq 0 ]] && globs=('src/fmi2/**' 'src/physics/**' 'src/numerics/**')
args=()
for g in "${globs[@]}"; do args+=(-f "$g"); done
name=$(printf '%s' "${globs[*]} $*" | tr -c 'A-Za-z0-9' '_' | sed 's/_\+/_/g; s/^_//; s/_$//')
out="out/mutants/$name"
mkdir -p "$out"
# --no-shuffle: a run is repeatable and shards split the same list
cargo mutants --no-shuffle --jobs "${MUTANTS_JOBS:-1}" --timeout 120 "${args[@]}" --output "$out" "$@" || true
.venv/bin/python scripts/mutants_table.py "$out/mutants.out"
