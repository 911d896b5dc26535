#!/usr/bin/env bash
# Mutation testing with cargo-mutants (installed here, pinned, on first use): each mutant of the
# FMI layer, the physics and the numerics is built and judged by the tests; survivors are what the
# suite does not catch. Not in CI: hours on 2 cores.
#
#   scripts/mutants.sh [GLOB...] [-- cargo-mutants options]    e.g.
#   scripts/mutants.sh 'src/fmi2/**'                           the FMI layer only
#   scripts/mutants.sh 'src/physics/**' -- --shard 0/4         a quarter of the physics
#
# Two stages, because a mutant's build takes seconds and the whole-cycle tests half a minute:
#   1. every mutant, judged by the library's unit tests less the whole-cycle simulations
#      (FAST_SKIP, each over 0.5 s on this machine; together 30 of the tier's 35 s), and for the
#      FMI layer by its probe-model tests too (tests/layer.rs, 0.2 s);
#   2. the survivors of stage 1 (missed), named one by one, judged by the full in-process
#      tier of .cargo/mutants.toml (unit tests, layer, reference results, ...). A timeout is
#      already detected (the mutant hangs a test) and stage 2 could only time it out again.
# A mutant stage 1 catches would be caught by stage 2 too (its judges are a subset), so the
# figures are those of the full tier. Results in out/mutants/<name>/{fast,full}/mutants.out/
# (caught.txt, missed.txt, timeout.txt, unviable.txt); the merged per-file table is printed at
# the end and written to out/mutants/<name>/table.md.
set -euo pipefail
cd "$(dirname "$0")/.."
CARGO_MUTANTS_VERSION=27.1.0
if ! cargo mutants --version 2>/dev/null | grep -q "$CARGO_MUTANTS_VERSION"; then
    echo "mutants: installing cargo-mutants $CARGO_MUTANTS_VERSION"
    cargo install cargo-mutants --version "$CARGO_MUTANTS_VERSION" --locked --quiet
fi
FAST_SKIP=(
    the_composite_gives_the_monolithic_hybrids_fuel
    on_tyres_the_books_close
    with_the_clutch_compliance
    fuel_converges_with_the_internal_step
    the_fuzzy_limits_hold_on_four_cycles
    at_the_automatic_step_a_cycles_consumption
    points_a_b_c_through_the_dynamic_model
    the_trace_stays_within_2_kmh
    start_stop_stops_the_engine_at_every_stop
    the_books_of_3_6_10_close
)
globs=()
while [[ $# -gt 0 && "$1" != "--" ]]; do globs+=("$1"); shift; done
[[ "${1:-}" == "--" ]] && shift
[[ ${#globs[@]} -eq 0 ]] && globs=('src/fmi2/**' 'src/physics/**' 'src/numerics/**' 'src/vehicle/torque_split.rs' 'src/vehicle/clutch_mode.rs')
files=()
targets=(--cargo-arg=--lib)
for g in "${globs[@]}"; do
    files+=(-f "$g")
    [[ "$g" == src/fmi2* ]] && targets=(--cargo-arg=--lib --cargo-arg=--test=layer)
done
name=$(printf '%s' "${globs[*]} $*" | tr -c 'A-Za-z0-9' '_' | sed 's/_\+/_/g; s/^_//; s/_$//')
out="out/mutants/$name"
mkdir -p "$out"
jobs=(--jobs "${MUTANTS_JOBS:-1}")

skip=()
for t in "${FAST_SKIP[@]}"; do skip+=(--skip "$t"); done
# --no-shuffle: a run is repeatable and shards split the same list
# --cargo-arg: the build makes the tested targets only, not every test target
cargo mutants --no-config --profile mutants --no-shuffle "${jobs[@]}" --timeout 20 "${files[@]}" \
    "${targets[@]}" --output "$out/fast" "$@" -- -- "${skip[@]}" || true

# Stage 2 names its mutants (anchored, escaped) rather than repeating a shard: a shard of a
# filtered list is not the same shard.
survivors=()
[[ -f "$out/fast/mutants.out/missed.txt" ]] && while IFS= read -r m; do survivors+=("$m"); done < "$out/fast/mutants.out/missed.txt"
rm -rf "$out/full"
if [[ ${#survivors[@]} -gt 0 ]]; then
    re=()
    for m in "${survivors[@]}"; do
        re+=(--re "^$(printf '%s' "$m" | sed 's/[][\\.+*?(){}|^$]/\\&/g')\$")
    done
    cargo mutants --no-shuffle "${jobs[@]}" --timeout 120 "${files[@]}" "${re[@]}" \
        --output "$out/full" || true
fi
.venv/bin/powertrain mutants-table "$out/fast/mutants.out" "$out/full/mutants.out" | tee "$out/table.md"
