"""Validates packaged FMUs with fmpy (schema, structure, variables); exits 1 on any problem.

    powertrain validate                 every FMU in build/
    powertrain validate build/Motor.fmu
"""
import argparse
import sys
from pathlib import Path

from fmpy.validation import validate_fmu

from .errors import UserError
from .fmu import read_description
from .paths import ROOT


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("fmus", nargs="*", help="the FMUs (default: build/*.fmu)")
    a = ap.parse_args(argv)
    fmus = [Path(p) for p in a.fmus] or sorted(ROOT.joinpath("build").glob("*.fmu"))
    if not fmus:
        raise UserError("no FMU found in build/; run scripts/package.sh first")
    failed = 0
    for fmu in fmus:
        read_description(fmu)  # a missing file or a non-FMU is a mistake, said in one line
        problems = validate_fmu(str(fmu))
        print(f"validate: {fmu.name}: {'OK' if not problems else f'{len(problems)} problem(s)'}")
        for p in problems:
            print(f"  - {p}")
        failed += bool(problems)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
