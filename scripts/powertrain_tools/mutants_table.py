"""Per-file figures of a cargo-mutants run: generated, caught, missed, timed out, unviable, and the
share missed among the viable ones; then the survivors, one per line. Given several result
directories (the stages of scripts/mutants.sh), a mutant's outcome is its last stage's.

    .venv/bin/python scripts/mutants_table.py out/mutants/<run>/fast/mutants.out [.../full/mutants.out]
"""
import sys
from collections import Counter
from pathlib import Path

KINDS = ("caught", "missed", "timeout", "unviable")


def outcomes(dirs):
    """Mutant name -> outcome, later directories overriding earlier ones."""
    result = {}
    for d in map(Path, dirs):
        for k in KINDS:
            f = d / f"{k}.txt"
            if f.exists():
                for line in f.read_text().splitlines():
                    result[line] = k
    return result


def main(dirs):
    result = outcomes(dirs)
    counts = {k: Counter() for k in KINDS}
    for name, k in result.items():
        counts[k][name.split(":")[0]] += 1
    files = sorted(set().union(*counts.values()))
    print("| file | mutants | caught | missed | timed out | unviable | missed of viable |")
    print("|---|---|---|---|---|---|---|")
    total = Counter()
    for f in files + ["all"]:
        c = {k: counts[k][f] for k in KINDS} if f != "all" else total
        n = sum(c[k] for k in KINDS)
        viable = c["caught"] + c["missed"] + c["timeout"]
        share = f"{100.0 * c['missed'] / viable:.1f} %" if viable else "-"
        print(f"| {f} | {n} | {c['caught']} | {c['missed']} | {c['timeout']} | {c['unviable']} | {share} |")
        if f != "all":
            for k in KINDS:
                total[k] += c[k]
    for k in ("missed", "timeout"):
        names = sorted(n for n, o in result.items() if o == k)
        if names:
            print(f"\n{k}:")
            for n in names:
                print(f"  {n}")


if __name__ == "__main__":
    main(sys.argv[1:])
