"""Validates packaged FMUs with fmpy (schema, structure, variables); exits 1 on any problem.

    powertrain validate                 every FMU in build/ (FMI 2.0) and build/fmi3/ (FMI 3.0)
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
    ap.add_argument("fmus", nargs="*", help="the FMUs (default: build/*.fmu and build/fmi3/*.fmu)")
    a = ap.parse_args(argv)
    build = ROOT.joinpath("build")
    fmus = [Path(p) for p in a.fmus] or sorted(build.glob("*.fmu")) + sorted(build.glob("fmi3/*.fmu"))
    if not fmus:
        raise UserError("no FMU found in build/; run scripts/package.sh first")
    failed = 0
    for fmu in fmus:
        read_description(fmu)  # a missing file or a non-FMU is a mistake, said in one line
        problems = validate_fmu(str(fmu))
        print(f"validate: {fmu.parent.name + '/' if fmu.parent.name == 'fmi3' else ''}{fmu.name}: {'OK' if not problems else f'{len(problems)} problem(s)'}")
        for p in problems:
            print(f"  - {p}")
        failed += bool(problems)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
