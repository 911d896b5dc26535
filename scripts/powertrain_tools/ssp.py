"""Runs an SSP system file (a composite car of build/ssp/) in libcosim, Ecos or fmpy, samples what
it is asked for, and plots it.

    python scripts/ssp.py build/ssp/ElectricCar1.ssp --step 0.01 --plot out/composite/car1.png
    python scripts/ssp.py build/ssp/ElectricCar2.ssp --engine fmpy --csv out/composite/car2.csv

Variables are named <component>.<variable> (chassis.speed, EM1.temperature, battery.SOC). Both
engines run the system as it is written: the connections, and each component's parameter set
(its SSV file). libcosim 0.0.6 ignores FMI Enumeration variables and stops its host process on
an ssv:Enumeration, so this script refuses such a system there (ours choose a strategy or a motor
by its Integer twin, strategyNumber or motorTypeNumber, and set none); Ecos 0.7.2 applies the
parameter sets of the name it is given, and ours all carry the name "default"; fmpy's
simulate_ssp does not apply the SSD's parameter bindings itself, so this script reads the SSV
files and hands them to it.
Both use a fixed communication step with every FMU stepped from the values of the step before
(Jacobi).
"""
import argparse
import csv
import os
import shutil
import sys
import tempfile
import zipfile
from pathlib import Path
from xml.etree import ElementTree

from .errors import UserError

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"

DEFAULT_OUTPUTS = ["chassis.speed", "chassis.referenceSpeed", "EM1.torque", "EM1.temperature",
                   "battery.SOC", "battery.voltage", "battery.current", "chassis.energyBus"]


def parameter_sets(ssp):
    """{component: [(name, type, value text)]} from the SSV files the SSD binds."""
    with zipfile.ZipFile(ssp) as z:
        root = ElementTree.fromstring(z.read("SystemStructure.ssd"))
        sets = {}
        for comp in root.iter(f"{SSD}Component"):
            params = []
            for binding in comp.iter(f"{SSD}ParameterBinding"):
                ssv = ElementTree.fromstring(z.read(binding.get("source")))
                for p in ssv.iter(f"{SSV}Parameter"):
                    value = next(iter(p))
                    params.append((p.get("name"), value.tag.replace(SSV, ""), value.get("value")))
            sets[comp.get("name")] = params
        return sets


def component_descriptions(ssp):
    """{component: model description} of the FMUs inside an SSP archive."""
    from fmpy import read_model_description
    with zipfile.ZipFile(ssp) as z, tempfile.TemporaryDirectory() as tmp:
        root = ElementTree.fromstring(z.read("SystemStructure.ssd"))
        out = {}
        for comp in root.iter(f"{SSD}Component"):
            path = Path(tmp) / f"{comp.get('name')}.fmu"
            path.write_bytes(z.read(comp.get("source")))
            out[comp.get("name")] = read_model_description(str(path))
        return out


def check_names(ssp, names):
    """Each name is <component>.<variable> of the system, or a UserError naming the closest."""
    from .fmu import closest
    mds = component_descriptions(ssp)
    known = [f"{c}.{v.name}" for c, md in mds.items() for v in md.modelVariables]
    for n in names:
        comp, _, var = n.partition(".")
        if comp not in mds or n not in known:
            raise UserError(f"{ssp} has no variable '{n}' (names are <component>.<variable>, components: "
                            f"{', '.join(mds)}){closest(n, known)}")
    return mds


def uses_enumerations(ssp):
    return any(t == "Enumeration" for ps in parameter_sets(ssp).values() for _, t, _ in ps)


def run_libcosim(ssp, step, stop, names, every=1.0, parameters=None):
    """Samples `names` every `every` seconds; returns (time list, {name: list}). With `parameters`
    a dict, each parameter of the SSV files is read back into it after the first step, as
    {component.name: value}."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    if uses_enumerations(ssp):
        raise UserError(f"{ssp} sets an Enumeration parameter, which libcosim 0.0.6 cannot take: "
                        "run it with --engine fmpy")
    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=round(step * 1e9))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    refs = {}
    for name in names:
        comp, _, var = name.partition(".")
        reals = {v.name.decode(): v.reference for v in ex.slave_variables(index[comp]) if v.type == 0}
        refs[name] = (index[comp], reals[var])
    times, series = [], {n: [] for n in names}

    def sample(t):
        times.append(t)
        for n, (i, r) in refs.items():
            series[n].append(obs.last_real_values(i, [r])[0])

    n = round(stop / every)
    for k in range(1, n + 1):
        if not ex.simulate_until(round(k * every * 1e9)):
            raise UserError(f"libcosim stopped at {(k - 1) * every} s")
        sample(k * every)
        if k == 1 and parameters is not None:
            _read_back(ex, obs, index, ssp, parameters)
    return times, series


def _read_back(ex, obs, index, ssp, out):
    """Each parameter of the SSV files as libcosim's observer sees it (types: 0 Real, 1 Integer,
    3 Boolean)."""
    read = {0: obs.last_real_values, 1: obs.last_integer_values, 3: obs.last_boolean_values}
    for comp, ps in parameter_sets(ssp).items():
        variables = {v.name.decode(): v for v in ex.slave_variables(index[comp])}
        for name, _, _ in ps:
            v = variables[name]
            out[f"{comp}.{name}"] = read[v.type](index[comp], [v.reference])[0]


def run_ecos(ssp, step, stop, names, every=1.0, parameters=None):
    """The same in NTNU's Ecos (ecospy), the parameter sets named "default" applied. With
    `parameters` a dict, each parameter of the SSV files is read back into it after
    initialization, as {component.name: value}."""
    from ecospy import EcosSimulation
    sim = EcosSimulation(ssp_path=str(ssp), step_size=step)
    try:
        sim.init(parameter_set="default")
        if parameters is not None:
            get = {"Real": sim.get_real, "Integer": sim.get_integer, "Boolean": sim.get_bool}
            for comp, ps in parameter_sets(ssp).items():
                for name, kind, _ in ps:
                    parameters[f"{comp}.{name}"] = get[kind](f"{comp}::{name}")
        times, series = [], {n: [] for n in names}
        per_sample = max(1, round(every / step))
        for k in range(1, round(stop / every) + 1):
            sim.step(per_sample)
            times.append(k * every)
            for n in names:
                comp, _, var = n.partition(".")
                series[n].append(sim.get_real(f"{comp}::{var}"))
        return times, series
    finally:
        sim.terminate()
        sim.free()


class _Parameter:
    def __init__(self, name, value):
        self.name, self.value = name, value


class _ParameterSet:
    def __init__(self, parameters):
        self.parameters = parameters


def run_fmpy(ssp, step, stop, names, every=1.0):
    """The same with fmpy's simulate_ssp, the SSV files given as its parameter set (enumeration
    items as their numbers, as fmpy sets them with fmi2SetInteger)."""
    from fmpy import read_model_description
    from fmpy.ssp.simulation import simulate_ssp
    params = []
    with tempfile.TemporaryDirectory() as tmp:
        zipfile.ZipFile(ssp).extractall(tmp)
        root = ElementTree.parse(os.path.join(tmp, "SystemStructure.ssd")).getroot()
        sources = {c.get("name"): c.get("source") for c in root.iter(f"{SSD}Component")}
        for comp, ps in parameter_sets(ssp).items():
            md = read_model_description(os.path.join(tmp, sources[comp]), validate=False)
            items = {v.name: {i.name: int(i.value) for i in v.declaredType.items}
                     for v in md.modelVariables if v.type == "Enumeration"}
            for name, kind, text in ps:
                value = {"Real": float, "Integer": int, "Boolean": lambda s: 1.0 if s == "true" else 0.0,
                         "Enumeration": lambda s: items[name][s]}[kind](text)
                params.append(_Parameter(f"{comp}.{name}", value))
    result = simulate_ssp(str(ssp), stop_time=stop, step_size=step, parameter_set=_ParameterSet(params))
    # fmpy records the connectors only, each row after the step that starts at its time
    missing = [n for n in names if n not in result.dtype.names]
    if missing:
        raise UserError(f"fmpy records the connectors only, and these are not: {missing}")
    stride = max(1, round(every / step))
    rows = result[stride - 1::stride]
    return list(rows["time"] + step), {n: list(rows[n]) for n in names}


def rewrite(src, dst, fmus=None, parameters=None, drop=()):
    """A copy of system file `src` as `dst` with some components' FMUs replaced ({component: path
    of an .fmu}, packed as resources/<its file name>) and some parameters set ({component:
    {name: value}}: float, int, bool or an enumeration item's name as str; each component's SSV
    file is rewritten, and bound if it was not). The components in `drop` lose the parameters
    the file set (another team's FMU has none of ours) before `parameters` are set."""
    fmus, parameters = fmus or {}, parameters or {}
    ElementTree.register_namespace("ssd", SSD[1:-1])
    ElementTree.register_namespace("ssc", "http://ssp-standard.org/SSP1/SystemStructureCommon")
    ElementTree.register_namespace("ssv", SSV[1:-1])
    with zipfile.ZipFile(src) as z:
        files = {n: z.read(n) for n in z.namelist()}
    root = ElementTree.fromstring(files["SystemStructure.ssd"])
    sets = parameter_sets(src)
    for comp in root.iter(f"{SSD}Component"):
        name = comp.get("name")
        if name in drop:
            sets[name] = []
            bindings = comp.find(f"{SSD}ParameterBindings")
            if bindings is not None and name not in parameters:
                comp.remove(bindings)
        if name in fmus:
            target = f"resources/{Path(fmus[name]).name}"
            files[target] = Path(fmus[name]).read_bytes()
            comp.set("source", target)
        if name in parameters:
            kinds = {bool: "Boolean", int: "Integer", float: "Real", str: "Enumeration"}
            merged = {n: (t, v) for n, t, v in sets.get(name, [])}
            for n, v in parameters[name].items():
                merged[n] = (kinds[type(v)], str(v).lower() if isinstance(v, bool) else str(v))
            # one name for every set: Ecos applies the sets of the name it is given ("default")
            ssv = ElementTree.Element(f"{SSV}ParameterSet", {"version": "1.0", "name": "default"})
            params = ElementTree.SubElement(ssv, f"{SSV}Parameters")
            for n, (t, v) in merged.items():
                p = ElementTree.SubElement(params, f"{SSV}Parameter", {"name": n})
                ElementTree.SubElement(p, f"{SSV}{t}", {"value": v})
            files[f"resources/{name}.ssv"] = b'<?xml version="1.0" encoding="UTF-8"?>\n' + ElementTree.tostring(ssv)
            if comp.find(f"{SSD}ParameterBindings") is None:
                bindings = ElementTree.SubElement(comp, f"{SSD}ParameterBindings")
                ElementTree.SubElement(bindings, f"{SSD}ParameterBinding",
                                       {"type": "application/x-ssp-parameter-set", "source": f"resources/{name}.ssv"})
    files["SystemStructure.ssd"] = b'<?xml version="1.0" encoding="UTF-8"?>\n' + ElementTree.tostring(root)
    Path(dst).parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as z:
        for n, data in files.items():
            z.writestr(n, data)
    return dst


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ssp")
    ap.add_argument("--engine", choices=["libcosim", "ecos", "fmpy"], default="libcosim")
    ap.add_argument("--step", type=float, default=0.01, help="communication step, s")
    ap.add_argument("--stop", type=float, default=1180.0)
    ap.add_argument("--every", type=float, default=1.0, help="sampling interval of the output, s")
    ap.add_argument("--outputs", nargs="*", default=DEFAULT_OUTPUTS)
    ap.add_argument("--csv")
    ap.add_argument("--plot")
    a = ap.parse_args(argv)
    path = Path(a.ssp)
    if not path.is_file():
        raise UserError(f"no such file: {a.ssp}")
    if not zipfile.is_zipfile(path):
        raise UserError(f"{a.ssp} is not an SSP archive (not a zip)")
    mds = check_names(path, a.outputs)
    run = {"libcosim": run_libcosim, "ecos": run_ecos, "fmpy": run_fmpy}[a.engine]
    t, series = run(path, a.step, a.stop, a.outputs, a.every)
    if a.csv:
        Path(a.csv).parent.mkdir(parents=True, exist_ok=True)
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["time"] + a.outputs)
            w.writerows(zip(t, *(series[n] for n in a.outputs)))
    if a.plot:
        from . import plotting
        specs = []
        for n in a.outputs:
            comp, _, var = n.partition(".")
            specs.append(plotting.Series.of(mds[comp], var, label=n))
        plotting.plot_series(specs, {"time": t, **series}, a.plot,
                             f"{path.name} in {a.engine}, communication step {a.step * 1e3:g} ms")
        print(f"wrote {a.plot}")
    if not a.csv and not a.plot:
        from .plotting import display_unit
        width = max(map(len, a.outputs))
        for n in a.outputs:
            comp, _, var = n.partition(".")
            label, scale, offset = display_unit(mds[comp], var)
            print(f"  {n:<{width}}  {series[n][-1] * scale + offset:.6g} {label}".rstrip())
    return 0


if __name__ == "__main__":
    main()
