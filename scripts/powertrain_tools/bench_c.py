"""The native C benchmark (benches/c/bench.c) on every packaged FMU: per-call cost of
fmi2GetReal and fmi2SetReal, and doStep's median, 99.9th percentile and worst case at the
given step, as a real-time C host sees them.

    .venv/bin/python scripts/bench_c.py [--steps 100000] [--libraries DIR]

--libraries takes the shared libraries from DIR (lib<Name>.so, as cargo builds them, for instance
another commit's target/release) instead of the packaged FMUs, to compare two builds in one run.
"""
import argparse
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import fmpy
from fmpy import read_model_description

from .paths import ROOT
# FMU: (step, inputs set each time, outputs read; the first ten Real outputs when None)
CASES = {
    "Battery": (1e-3, ["current", "ambientTemperature"], None),
    "Motor": (1e-3, ["torqueReference", "speed", "dcVoltage", "ambientTemperature", "currentReference"], None),
    "Engine": (1e-2, ["throttle", "speed"], None),
    "ElectricVehicle": (1e-3, ["grade", "speedReference", "ambientTemperature"], None),
}
RESOURCES = {"Motor": "data/motors", "Engine": "data/engines", "ElectricVehicle": "data/cycles"}

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=100000)
    ap.add_argument("--libraries", help="folder of lib<Name>.so to measure instead of the FMUs' binaries")
    a = ap.parse_args(argv)
    tmp = Path(tempfile.mkdtemp())
    exe = tmp / "bench"
    subprocess.run(["gcc", "-O2", "-std=c99", "-D_POSIX_C_SOURCE=199309L", "-Wall", "-Werror", "-I",
                    str(Path(fmpy.__file__).parent / "c-code"), "-o", str(exe), str(ROOT / "benches" / "c" / "bench.c"),
                    "-ldl"], check=True)
    for name, (h, inputs, outputs) in CASES.items():
        fmu = ROOT / "build" / f"{name}.fmu"
        md = read_model_description(str(fmu))
        var = {v.name: v for v in md.modelVariables}
        outputs = outputs or [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"][:10]
        with zipfile.ZipFile(fmu) as z:
            z.extract(f"binaries/linux64/{name}.so", tmp)
        so = Path(a.libraries) / f"lib{name}.so" if a.libraries else tmp / "binaries" / "linux64" / f"{name}.so"
        res = (ROOT / RESOURCES[name]).as_uri() if name in RESOURCES else "file:///tmp"
        vrs = lambda names: ",".join(str(var[n].valueReference) for n in names)
        r = subprocess.run([str(exe), str(so), md.guid, res, str(h), str(a.steps), vrs(inputs), vrs(outputs)],
                           capture_output=True, text=True)
        if r.returncode:
            sys.exit(f"{name}: {r.stderr}")
        for line in r.stdout.splitlines():
            print(f"{name}: {line}")

if __name__ == "__main__":
    main()
