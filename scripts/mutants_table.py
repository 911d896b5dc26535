"""Per-file figures of a cargo-mutants run: generated, caught, missed, timed out, unviable, and the
share missed among the viable ones; then the survivors, one per line.

    .venv/bin/python scripts/mutants_table.py out/mutants/<run>/mutants.out
"""
import sys
from collections import Counter
from pathlib import Path

def main(d):
    d = Path(d)
    kinds = ("caught", "missed", "timeout", "unviable")
    counts = {k: Counter() for k in kinds}
    lines = {k: (d / f"{k}.txt").read_text().splitlines() if (d / f"{k}.txt").exists() else [] for k in kinds}
    for k in kinds:
        for line in lines[k]:
            counts[k][line.split(":")[0]] += 1
    files = sorted(set().union(*counts.values()))
    print("| file | mutants | caught | missed | timed out | unviable | missed of viable |")
    print("|---|---|---|---|---|---|---|")
    total = Counter()
    for f in files + ["all"]:
        c = {k: counts[k][f] for k in kinds} if f != "all" else total
        n = sum(c[k] for k in kinds)
        viable = c["caught"] + c["missed"] + c["timeout"]
        share = f"{100.0 * c['missed'] / viable:.1f} %" if viable else "-"
        print(f"| {f} | {n} | {c['caught']} | {c['missed']} | {c['timeout']} | {c['unviable']} | {share} |")
        if f != "all":
            for k in kinds:
                total[k] += c[k]
    if lines["missed"]:
        print("\nmissed:")
        for line in lines["missed"]:
            print(f"  {line}")

if __name__ == "__main__":
    main(sys.argv[1])
