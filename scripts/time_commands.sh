#!/usr/bin/env bash
# Times the README's two commands as a newcomer meets them: a fresh clone of this checkout's
# HEAD in a temporary folder, scripts/run.sh, then scripts/test.sh, and writes the two times into
# the README between its "times" markers (the only place they are written by hand is here).
#   scripts/time_commands.sh [--keep]   --keep leaves the clone for a look afterwards
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
clone=$(mktemp -d /tmp/powertrain-fresh.XXXXXX)
git clone --quiet "$repo" "$clone/repo"
cd "$clone/repo"
minutes() { awk -v s="$1" 'BEGIN { printf "%d min %02d s", s / 60, s % 60 }'; }
start=$SECONDS
scripts/run.sh > "$clone/run.log" 2>&1 || { tail -n 30 "$clone/run.log"; echo "time_commands: run.sh failed" >&2; exit 1; }
run=$(( SECONDS - start ))
start=$SECONDS
scripts/test.sh > "$clone/test.log" 2>&1 || { tail -n 30 "$clone/test.log"; echo "time_commands: test.sh failed" >&2; exit 1; }
test=$(( SECONDS - start ))
cd "$repo"
line="On this project's machine ($(nproc) cores, $(free -g | awk '/^Mem:/ { print $2 }') GiB) from a fresh clone, \`scripts/run.sh\` took $(minutes $run) (most of it the first build and the Python set-up) and \`scripts/test.sh\` then $(minutes $test)."
python3 - "$line" <<'PY'
import re, sys
p = "README.md"
t = open(p).read()
new = re.sub(r"(<!-- times: written by scripts/time_commands.sh -->\n).*?(\n<!-- end of times -->)",
             lambda m: m.group(1) + sys.argv[1] + m.group(2), t, flags=re.S)
assert new != t or sys.argv[1] in t, "README.md has no times markers"
open(p, "w").write(new)
PY
echo "time_commands: run.sh $(minutes $run), test.sh $(minutes $test); README.md updated"
[[ "${1:-}" == --keep ]] && echo "time_commands: the clone is in $clone" || rm -rf "$clone"
