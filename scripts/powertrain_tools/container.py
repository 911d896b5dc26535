"""The composite cars as single FMUs, for importers with no SSP support (a Simulink FMU block,
most FMI 2.0 hosts): each system file of build/ssp/ becomes build/containers/<System>.fmu, an FMI
2.0 co-simulation FMU that holds the component FMUs, routes their connectors and steps them at
the system's communication step, built with Renault's FMU Manipulation Toolbox (fmucontainer).

fmucontainer reads an SSP itself, but then applies none of the parameter sets and exposes no
output; its JSON description takes both. So this writes that description from the system file:
each component's FMU under its component's name (two Motor places are two files), the SSD's
connections as links, every SSV value as a start value, and the components' parameters exposed
(fmucontainer names them <component, lower case>.<parameter>, with the SSV values as their start
values). fmucontainer itself shows every linked port as a local variable <component>.<connector>;
every other output of every component (the car's speed, distance, consumption and books, the
fuel, the pack's energy) becomes an output of the same name.

    powertrain containers [--build build] [--step 0.01]
"""
import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path
from xml.etree import ElementTree

from . import ssp
from .errors import UserError
from .paths import ROOT

SSD = ssp.SSD


def description(path, workdir, step):
    """fmucontainer's JSON description of system file `path`, its FMUs extracted to `workdir`."""
    name = Path(path).stem
    folder = Path(workdir) / f"{name}.dir"
    folder.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path) as z:
        root = ElementTree.fromstring(z.read("SystemStructure.ssd"))
        files, outputs = {}, []
        for comp in root.iter(f"{SSD}Component"):
            cname = comp.get("name")
            target = folder / f"{cname}.fmu"
            target.write_bytes(z.read(comp.get("source")))
            files[cname] = f"{name}.dir/{cname}.fmu"
            from fmpy import read_model_description
            for v in read_model_description(str(target), validate=False).modelVariables:
                if v.causality == "output":
                    outputs.append([files[cname], v.name, f"{cname}.{v.name}"])
    links = [[files[c.get("startElement")], c.get("startConnector"), files[c.get("endElement")], c.get("endConnector")]
             for c in root.iter(f"{SSD}Connection")]
    linked = {(link[0], link[1]) for link in links}
    outputs = [o for o in outputs if (o[0], o[1]) not in linked]
    convert = {"Real": float, "Integer": int, "Boolean": lambda t: t == "true"}
    starts = []
    for comp, ps in ssp.parameter_sets(path).items():
        for pname, kind, text in ps:
            if kind not in convert:
                raise UserError(f"{path}: {comp}.{pname} is an {kind}; a container takes Real, Integer and Boolean values")
            starts.append([files[comp], pname, convert[kind](text)])
    return {
        "name": f"{name}.fmu", "mt": False, "profiling": False, "sequential": False,
        "auto_link": False, "auto_input": False, "auto_output": False, "auto_parameter": True, "auto_local": False,
        "step_size": step, "fmu": sorted(files.values()), "link": links, "start": starts, "output": outputs,
    }


def fmucontainer():
    exe = Path(sys.executable).parent / "fmucontainer"
    if not exe.exists():
        raise UserError("fmucontainer is not installed: scripts/setup.sh installs fmu-manipulation-toolbox into .venv")
    return exe


def build(path, out_dir, step):
    """build/containers/<System>.fmu from system file `path`."""
    with tempfile.TemporaryDirectory() as tmp:
        d = description(path, tmp, step)
        spec = Path(tmp) / f"{Path(path).stem}.json"
        spec.write_text(json.dumps(d, indent=1))
        r = subprocess.run([str(fmucontainer()), "-container", str(spec), "-fmu-directory", tmp],
                           capture_output=True, text=True)
        built = Path(tmp) / d["name"]
        if r.returncode != 0 or not built.exists():
            raise UserError(f"fmucontainer could not build {d['name']}: {(r.stdout + r.stderr).strip()[-500:]}")
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        return Path(shutil.copy(built, Path(out_dir) / d["name"]))


def step_of(path):
    """The system's communication step: the composite figures' 10 ms for the electric cars, the
    chassis' own 5 ms for the hybrids."""
    return 0.005 if Path(path).stem.startswith("Hybrid") else 0.01


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", type=Path, default=ROOT / "build")
    ap.add_argument("--step", type=float, help="communication step inside the container, s (default: 10 ms, 5 ms for a hybrid)")
    a = ap.parse_args(argv)
    systems = sorted((a.build / "ssp").glob("*.ssp"))
    if not systems:
        raise UserError(f"no system file in {a.build / 'ssp'}: run scripts/package.sh first")
    for path in systems:
        fmu = build(path, a.build / "containers", a.step or step_of(path))
        print(f"containers: {fmu}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
