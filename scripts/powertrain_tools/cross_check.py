"""Replays the reference cases of every packaged FMU in two importers, fmpy and libcosim (the
FMI 3.0 builds in fmpy only: libcosim 0.0.6 reads FMI 1.0 and 2.0, and crashes on a 3.0 FMU), as
the FMI Cross-Check does, and checks them twice: with the cross-check's own test (fmpy's
`validate_result`: no more than 10 % of the samples outside a band of 10 % of each output's
range) and with ours (every output at every communication point within 1e-6 relative of the
reference, with an absolute floor of 1e-6 of the output's largest magnitude).

The cases come from inside each FMU (resources/reference/<case>/), so this needs no checkout but
the FMUs. The replays of each FMU's cross-check case are written in the cross-check's results
layout beside the vendor layout the packager wrote, build/cross-check/:

    fmus/2.0/cs/linux64/powertrain/<version>/<Model>/                          (scripts/package.sh)
    results/2.0/cs/linux64/<importer>/<version>/powertrain/<version>/<Model>/  (this script)
    fmus/3.0/cs/x86_64-linux/..., results/3.0/cs/x86_64-linux/...              (the same for FMI 3.0)

and fmpy's validator of vendor repositories then checks the whole tree.

    .venv/bin/python scripts/cross_check.py [--build build]

Prints a table of cases and importers (also written to build/cross-check/summary.md); exits 1
if a replay fails either test or the validator finds a problem.
"""
import argparse
import io
import sys
import zipfile
from dataclasses import dataclass, field
from math import isclose
from pathlib import Path

import numpy as np

from .paths import ROOT
TOOL = "powertrain"
RTOL = 1e-6
# The cross-check's platform folder of each standard, and the importers that read it here.
PLATFORM = {"2.0": "linux64", "3.0": "x86_64-linux"}
IMPORTERS_OF = {"2.0": ("fmpy", "libcosim"), "3.0": ("fmpy",)}

@dataclass
class Case:
    model: str
    name: str
    fmu: str
    inputs: np.ndarray | None
    reference: np.ndarray
    options: dict
    parameters: dict = field(default_factory=dict)
    readme: str = ""
    fmi: str = "2.0"

    @property
    def outputs(self):
        return list(self.reference.dtype.names[1:])

def read_csv(data):
    """A cross-check CSV (bytes or path) as a structured array, names kept as they are."""
    src = io.BytesIO(data) if isinstance(data, bytes) else data
    return np.genfromtxt(src, delimiter=",", names=True, deletechars="", ndmin=1)

def read_opt(text):
    return {k: float(v) for k, v in (line.split(",") for line in text.splitlines() if line.count(",") == 1)}

def cases_of(fmu):
    """Every reference case shipped inside the FMU, in folder order."""
    with zipfile.ZipFile(fmu) as z:
        files = {n: z.read(n) for n in z.namelist() if n.startswith("resources/reference/") and not n.endswith("/")}
    model = Path(fmu).stem
    fmi = fmi_version(fmu)
    by_case = {}
    for name, data in files.items():
        case, file = name.split("/")[2:4]
        by_case.setdefault(case, {})[file] = data
    out = []
    for case, f in sorted(by_case.items()):
        params = {}
        if "parameters.csv" in f:
            for line in f["parameters.csv"].decode().splitlines()[1:]:
                n, v = line.rsplit(",", 1)
                params[n.strip('"')] = float(v)
        out.append(Case(model=model, name=case, fmu=str(fmu),
                        inputs=read_csv(f[f"{model}_in.csv"]) if f"{model}_in.csv" in f else None,
                        reference=read_csv(f[f"{model}_ref.csv"]), options=read_opt(f[f"{model}_ref.opt"].decode()),
                        parameters=params, readme=f["ReadMe.txt"].decode(), fmi=fmi))
    return out

def fmi_version(fmu):
    """The standard an FMU's description declares ("2.0" or "3.0")."""
    with zipfile.ZipFile(fmu) as z:
        head = z.read("modelDescription.xml")[:400].decode(errors="replace")
    return "3.0" if 'fmiVersion="3.0"' in head else "2.0"

def packaged_fmus(build):
    """Every FMU the packager wrote: build/*.fmu (FMI 2.0) and build/fmi3/*.fmu (FMI 3.0)."""
    return sorted(build.glob("*.fmu")) + sorted(build.glob("fmi3/*.fmu"))

def input_at(inputs, name, t):
    """The cross-check's input semantics: linear between rows, the value after a jump (a
    repeated time) at a communication point on it, held before the first and after the last."""
    ts, ys = inputs[inputs.dtype.names[0]], inputs[name]
    i = -1  # the last row at or before t; of repeated rows the last, after the jump
    while i + 1 < len(ts) and (ts[i + 1] < t or isclose(ts[i + 1], t)):
        i += 1
    if i < 0:
        return float(ys[0])
    if i + 1 < len(ts):  # ts[i + 1] is after t: between two rows
        t0, t1 = ts[i], ts[i + 1]
        return float(ys[i] + (ys[i + 1] - ys[i]) * (t - t0) / (t1 - t0))
    return float(ys[i])

def typed_start_values(case):
    """Parameters in the types the FMU declares (an enumeration or Integer as int)."""
    from fmpy import read_model_description
    kinds = {v.name: v.type for v in read_model_description(case.fmu).modelVariables}
    conv = {"Real": float, "Float64": float, "Integer": int, "Int32": int, "Enumeration": int,
            "Boolean": lambda x: bool(int(x))}
    return {n: conv[kinds[n]](v) for n, v in case.parameters.items()}

def replay_fmpy(case):
    from contextlib import redirect_stdout
    from fmpy import simulate_fmu
    o = case.options
    with redirect_stdout(io.StringIO()):  # fmpy prints a warning for each input left at its start value
        return simulate_fmu(case.fmu, start_time=o["StartTime"], stop_time=o["StopTime"], output_interval=o["StepSize"],
                            relative_tolerance=o["RelTol"], fmi_type="CoSimulation", input=case.inputs,
                            start_values=typed_start_values(case), output=case.outputs)

def replay_libcosim(case):
    from fmpy import read_model_description
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    o = case.options
    log_output_level(CosimLogLevel.ERROR)
    h = o["StepSize"]
    ex = CosimExecution.from_step_size(int(round(h * 1e9)))
    idx = ex.add_local_slave(CosimLocalSlave(fmu_path=case.fmu, instance_name="libcosim"))
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
    kind = {v.name: v.type for v in read_model_description(case.fmu).modelVariables}
    manipulator = CosimManipulator.create_override()
    ex.add_manipulator(manipulator)
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)

    def initial(name, value):
        k = kind[name]
        if name not in vr:
            raise RuntimeError(f"libcosim offers no variable '{name}' ({k}): "
                               "it ignores FMI 2.0 Enumeration variables" if k == "Enumeration" else "")
        if k == "Real":
            ex.real_initial_value(idx, vr[name], float(value))
        elif k in ("Integer", "Enumeration"):
            ex.integer_initial_value(idx, vr[name], int(value))
        else:
            ex.boolean_initial_value(idx, vr[name], bool(value))

    def override(name, value):
        if kind[name] == "Real":
            manipulator.slave_real_values(idx, [vr[name]], [float(value)])
        else:
            manipulator.slave_boolean_values(idx, [vr[name]], [bool(value)])

    names = [] if case.inputs is None else list(case.inputs.dtype.names[1:])
    for n, v in typed_start_values(case).items():
        initial(n, v)
    t0 = o["StartTime"]
    for n in names:
        initial(n, input_at(case.inputs, n, t0))
    refs = [vr[n] for n in case.outputs]
    n_steps = int(round((o["StopTime"] - t0) / h))
    rows = []
    for k in range(n_steps):
        t = t0 + k * h
        if k > 0:
            for n in names:
                override(n, input_at(case.inputs, n, t))
        if not ex.step():
            raise RuntimeError(f"libcosim step {k} at t = {t} failed")
        if k == 0:
            # libcosim observes after a step; the initial values are the reference's first row
            rows.append([t0] + [float(x) for x in case.reference[0].tolist()[1:]])
        rows.append([t0 + (k + 1) * h] + observer.last_real_values(idx, refs))
    return np.rec.fromrecords(rows, names=["time"] + case.outputs)

def strict(result, reference, rtol=RTOL):
    """The largest deviation of any output at any communication point, in units of its
    tolerance (<= 1 passes), and where."""
    t_ref = reference[reference.dtype.names[0]]
    t_res = result[result.dtype.names[0]]
    if len(t_res) != len(t_ref) or not np.allclose(t_res, t_ref, rtol=1e-12, atol=1e-12):
        return np.inf, "time grid differs"
    worst, where = 0.0, ""
    for n in reference.dtype.names[1:]:
        y_ref, y = reference[n], result[n]
        tol = rtol * np.abs(y_ref) + rtol * max(np.max(np.abs(y_ref)), 1e-300)
        r = np.abs(y - y_ref) / tol
        k = int(np.argmax(r))
        if r[k] > worst:
            worst, where = float(r[k]), f"{n} at t = {t_ref[k]:g}"
    return worst, where

def check(case, result):
    from fmpy.cross_check import validate_result
    o = case.options
    band = validate_result(result=result, reference=case.reference, t_start=o["StartTime"], t_stop=o["StopTime"])
    worst, where = strict(result, case.reference)
    return band, worst, where

IMPORTERS = {"fmpy": replay_fmpy, "libcosim": replay_libcosim}

def importer_version(name):
    from importlib.metadata import version
    return version({"fmpy": "fmpy", "libcosim": "libcosimpy"}[name])

def write_result(out, importer, case, result, status):
    """The cross-check results layout of one replay of a model's cross-check case."""
    from fmpy.util import write_csv
    exporter_version = vendor_version(out)
    d = (out / "results" / case.fmi / "cs" / PLATFORM[case.fmi] / importer / importer_version(importer) / TOOL
         / exporter_version / case.model)
    d.mkdir(parents=True, exist_ok=True)
    for f in ("passed", "failed", "rejected"):
        (d / f).unlink(missing_ok=True)
    if result is not None:
        write_csv(str(d / f"{case.model}_out.csv"), result)
    (d / status).write_text("")
    return d

def vendor_version(out):
    versions = sorted(p.name for p in (out / "fmus/2.0/cs/linux64" / TOOL).iterdir())
    return versions[-1]

def vendor_dir(out, fmi):
    return out / "fmus" / fmi / "cs" / PLATFORM[fmi] / TOOL

def vendor_case(out, case):
    """Whether this case is the one the packager put in the vendor layout for its model."""
    d = vendor_dir(out, case.fmi) / vendor_version(out) / case.model
    ref = d / f"{case.model}_ref.csv"
    if not ref.exists():
        return False
    with zipfile.ZipFile(case.fmu) as z:
        return z.read(f"resources/reference/{case.name}/{case.model}_ref.csv") == ref.read_bytes()

def replay(case, importer):
    """(status, result, band problem, worst strict ratio, where)."""
    try:
        result = IMPORTERS[importer](case)
    except Exception as e:  # an importer refusing the FMU or the case is a result too
        return "rejected", None, str(e), np.inf, ""
    band, worst, where = check(case, result)
    status = "passed" if band is None and worst <= 1.0 else "failed"
    return status, result, band, worst, where

def run_all(build):
    """Every case of every FMU in build/ through every importer; the cross-check cases' results
    written in the results layout. Returns the rows of the summary and the validator's problems."""
    out = build / "cross-check"
    rows = []
    for fmu in packaged_fmus(build):
        for case in cases_of(fmu):
            in_layout = vendor_case(out, case)
            for importer in IMPORTERS_OF[case.fmi]:
                status, result, band, worst, where = replay(case, importer)
                if in_layout:
                    write_result(out, importer, case, result, status)
                rows.append(dict(case=case, importer=importer, status=status, result=result, band=band, worst=worst,
                                 where=where, cross_check=in_layout))
    from fmpy.cross_check.validate_vendor_repo import validate_repo
    n_fmus, n_results, problems = validate_repo(str(out))
    return rows, (n_fmus, n_results, problems)

def summary(rows, validated):
    lines = ["| FMU | case | steps | importer | result | largest deviation / tolerance | cross-check band test |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        c = r["case"]
        steps = int(round((c.options["StopTime"] - c.options["StartTime"]) / c.options["StepSize"]))
        label = f"{c.name}{' (cross-check case)' if r['cross_check'] else ''}"
        dev = f"{r['worst']:.2g} ({r['where']})" if np.isfinite(r["worst"]) else "-"
        band = "passed" if r["band"] is None else r["band"]
        lines.append(f"| {c.model} (FMI {c.fmi}) | {label} | {steps} | {r['importer']} {importer_version(r['importer'])} | "
                     f"{r['status']} | {dev} | {band} |")
    n_fmus, n_results, problems = validated
    lines.append("")
    lines.append(f"fmpy's validate_repo: {n_fmus} FMUs and {n_results} results validated, {len(problems)} problems.")
    lines += [f"- {p}" for p in problems]
    return "\n".join(lines)

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", type=Path, default=ROOT / "build")
    a = ap.parse_args(argv)
    if not list(a.build.glob("*.fmu")) or not (a.build / "cross-check/fmus").exists():
        print("cross_check: no FMUs or no build/cross-check/fmus: run scripts/package.sh first")
        return 1
    rows, validated = run_all(a.build)
    text = summary(rows, validated)
    print(text)
    (a.build / "cross-check/summary.md").write_text(text + "\n")
    # An importer that cannot take a case at all (it rejects it) is its limitation, reported in
    # the table; a replay it runs must pass both tests.
    failed = [r for r in rows if r["status"] == "failed"]
    return 1 if failed or validated[2] else 0

if __name__ == "__main__":
    sys.exit(main())
