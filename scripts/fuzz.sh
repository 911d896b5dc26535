#!/usr/bin/env bash
# Fuzzes, with cargo fuzz (libFuzzer, AddressSanitizer and LeakSanitizer), the FMI 2.0 C API of each
# FMU (calls_*), the FMI 3.0 C API of two (calls3_battery, calls3_vehicle), the FMU-state decoder
# (fmu_state) and the table readers (table_files); see
# fuzz/fuzz_targets/. The committed seeds are in fuzz/seeds/<target>; what the fuzzer adds goes
# to fuzz/corpus/<target> (git-ignored), a crash to fuzz/artifacts/<target>.
#
#   scripts/fuzz.sh [seconds] [target...]   seconds in all, split among the targets (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
total=${1:-60}
shift || true
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=(calls_battery calls_motor calls_engine calls_vehicle calls3_battery calls3_vehicle fmu_state table_files)

CARGO_FUZZ_VERSION=0.13.2
if ! rustup toolchain list | grep -q '^nightly'; then
    echo "fuzz: libFuzzer needs the nightly toolchain, which this project's machines carry" >&2
    exit 1
fi
if ! cargo fuzz --version 2>/dev/null | grep -q "$CARGO_FUZZ_VERSION"; then
    echo "fuzz: installing cargo-fuzz $CARGO_FUZZ_VERSION"
    cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION" --locked --quiet
fi

cd fuzz
cargo +nightly fuzz build -O
each=$(( total / ${#targets[@]} ))
(( each < 1 )) && each=1
log=$(mktemp)
sum=0
for t in "${targets[@]}"; do
    mkdir -p "corpus/$t" "seeds/$t"
    if ! cargo +nightly fuzz run -O "$t" "corpus/$t" "seeds/$t" -- \
        -max_total_time="$each" -print_final_stats=1 -rss_limit_mb=4096 > "$log" 2>&1; then
        tail -n 60 "$log"
        echo "fuzz: $t FAILED (input in fuzz/artifacts/$t)" >&2
        exit 1
    fi
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    sum=$(( sum + runs ))
    printf 'fuzz: %-14s %10d executions in %d s, no defect\n' "$t" "$runs" "$each"
done
rm -f "$log"
echo "fuzz: $sum executions in all"
echo "fuzz: ${#targets[@]} passed, 0 failed"
