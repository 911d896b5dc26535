"""Validates every packaged FMU with fmpy (schema, structure, variables); exits 1 on any problem."""
import sys
from pathlib import Path

from fmpy.validation import validate_fmu

def main(paths):
    fmus = [Path(p) for p in paths] or sorted(Path(__file__).resolve().parent.parent.joinpath("build").glob("*.fmu"))
    if not fmus:
        print("validate: no FMU found in build/; run scripts/package.sh first")
        return 1
    failed = 0
    for fmu in fmus:
        problems = validate_fmu(str(fmu))
        print(f"validate: {fmu.name}: {'OK' if not problems else f'{len(problems)} problem(s)'}")
        for p in problems:
            print(f"  - {p}")
        failed += bool(problems)
    return 1 if failed else 0

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
