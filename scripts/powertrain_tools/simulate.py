"""Runs one FMU through fmpy's FMI 2.0 co-simulation calls: its default experiment, or as the
options say, optionally with a CSV of inputs, and writes the result as CSV, as a plot, or (with
neither) prints the final values.

    powertrain simulate build/Battery.fmu --input profile.csv --csv out/r.csv --plot out/r.png
    powertrain simulate build/ElectricVehicle.fmu --start cycle=FTP75 EM2=TMK0175_050 --plot out/ftp.png

Start values are NAME=VALUE: parameters and inputs, an enumeration by its item's name (cycle=FTP75)
or number, a Boolean as true or false. The input CSV has a 'time' column [s], increasing (a
repeated time is a jump), then one column per input of the FMU, named exactly as the FMU names it
(dots included: battery.voltage), in SI units; Real inputs are linear between rows, the others
hold their row's value. The stop time defaults to the chosen cycle's length times its repetitions
for the cars, to the input file's last time with --input, and to the FMU's default experiment
otherwise; the communication step to the default experiment's step size.
"""
import argparse
import csv
import math
import sys
from pathlib import Path

import numpy as np

from . import plotting
from .errors import UserError
from .fmu import Slave, closest, parse_value, read_description, variable

SETTABLE = ("parameter", "input")
NUMERIC = ("Real", "Integer", "Boolean", "Enumeration")


def parse_start(items):
    """{name: text} of NAME=VALUE items, in order."""
    values = {}
    for item in items:
        name, eq, text = item.partition("=")
        if not eq or not name.strip():
            raise UserError(f"'{item}': a start value is NAME=VALUE (for example SOC0=0.8)")
        values[name.strip()] = text.strip()
    return values


def typed_start(md, items):
    """The start values of NAME=VALUE items, each checked against the model description: a
    variable a user may set, and a value of its type."""
    values = {}
    for name, text in parse_start(items).items():
        v = variable(md, name)
        if v.causality not in SETTABLE or v.variability == "constant":
            kind = {"calculatedParameter": "a calculated parameter", "output": "an output",
                    "independent": "the independent variable"}.get(v.causality, f"a {v.causality} variable")
            raise UserError(f"{name} is {kind} of {md.modelName}; --start sets parameters and inputs")
        values[name] = parse_value(md, name, text)
    return values


def read_input(path, md):
    """(names, times, values[rows, names]) of an input CSV, checked against the FMU's inputs."""
    p = Path(path)
    if not p.is_file():
        raise UserError(f"input file {path}: no such file")
    with open(p, newline="") as f:
        rows = [(n, r) for n, r in enumerate(csv.reader(f), start=1) if any(c.strip() for c in r)]
    if not rows:
        raise UserError(f"input file {path} is empty")
    header = [c.strip() for c in rows[0][1]]
    if "time" not in header:
        raise UserError(f"input file {path}: no 'time' column (its columns: {', '.join(header)})")
    if header[0] != "time":
        raise UserError(f"input file {path}: 'time' must be the first column")
    if len(set(header)) != len(header):
        raise UserError(f"input file {path}: a column is named twice ({', '.join(header)})")
    inputs = {v.name: v for v in md.modelVariables if v.causality == "input"}
    names = header[1:]
    for name in names:
        if name not in inputs:
            known = {v.name: v for v in md.modelVariables}
            why = f"is {known[name].causality}, not an input" if name in known else "is not a variable"
            raise UserError(f"input file {path}: column '{name}' {why} of {md.modelName}"
                            f"{closest(name, inputs) or f' (its inputs: {chr(44).join(inputs) or chr(45)})'}")
    if len(rows) < 2:
        raise UserError(f"input file {path} has a header and no rows")
    data = []
    for line, row in rows[1:]:
        if len(row) != len(header):
            raise UserError(f"input file {path}, line {line}: {len(row)} values for {len(header)} columns")
        values = []
        for name, text in zip(header, row):
            text = text.strip()
            if name != "time" and inputs[name].type == "Boolean" and text.lower() in ("true", "false"):
                values.append(1.0 if text.lower() == "true" else 0.0)
                continue
            try:
                x = float(text)
            except ValueError:
                raise UserError(f"input file {path}, line {line}, column '{name}': '{text}' is not a number") from None
            if not math.isfinite(x):
                raise UserError(f"input file {path}, line {line}, column '{name}': {text} is not finite")
            values.append(x)
        if data and values[0] < data[-1][0]:
            raise UserError(f"input file {path}, line {line}: time {row[0].strip()} is before the row above's "
                            f"{data[-1][0]:g} (times must not decrease; a repeated time is a jump)")
        data.append(values)
    a = np.array(data)
    return names, a[:, 0], a[:, 1:]


def inputs_at(t, times, values, continuous):
    """The inputs at time t: after a jump at t, linear between rows for Reals, held otherwise."""
    k = int(np.searchsorted(times, t, side="right")) - 1
    if k < 0:
        return values[0]
    if k >= len(times) - 1:
        return values[-1]
    w = (t - times[k]) / (times[k + 1] - times[k])
    return np.where(continuous, values[k] + w * (values[k + 1] - values[k]), values[k])


def _resource_csv_end(fmu, name):
    """The last time of resources/<name> in the FMU, or None."""
    import zipfile
    with zipfile.ZipFile(fmu) as z:
        member = next((m for m in z.namelist() if m.startswith("resources/") and m.endswith("/" + name)
                       or m == f"resources/{name}"), None)
        if member is None:
            return None
        rows = [r for r in csv.reader(z.read(member).decode().splitlines()) if r]
    try:
        return float(rows[-1][0])
    except (ValueError, IndexError):
        return None


def default_stop(md, fmu, start, input_end):
    """The stop time a person means when they give none, and where it comes from."""
    names = {v.name: v for v in md.modelVariables}

    def value(name):
        if name in start:
            return start[name]
        v = names[name]
        return v.start if v.type != "Enumeration" else int(v.start)

    if "cycle" in names and "speedSource" in names:
        items = {int(i.value): i.name for i in names["speedSource"].declaredType.items}
        source = items.get(int(value("speedSource")))
        if "mission" in names:
            missions = {int(i.value): i.name for i in names["mission"].declaredType.items}
            if missions.get(int(value("mission"))) not in (None, "none"):
                source = None  # a mission sets its own course: the stop time is the experiment's
        if source == "cycle":
            cycles = {int(i.value): i.name for i in names["cycle"].declaredType.items}
            cycle = cycles[int(value("cycle"))]
            end = _resource_csv_end(fmu, f"{cycle.lower()}.csv")
            reps = int(value("repetitions")) if "repetitions" in names else 1
            if end:
                return end * reps, cycle if reps == 1 else f"{cycle} x {reps}"
        if source == "file" and "cycleFile" in names and str(value("cycleFile")):
            f = Path(str(value("cycleFile")))
            if f.is_file():
                rows = [r for r in csv.reader(f.read_text().splitlines()) if r]
                try:
                    return float(rows[-1][0]), f"the end of {f.name}"
                except (ValueError, IndexError):
                    pass
    if input_end is not None:
        return input_end, "the input file's last time"
    if md.defaultExperiment is not None and md.defaultExperiment.stopTime is not None:
        return float(md.defaultExperiment.stopTime), "the default experiment"
    return 1.0, "no default experiment: 1 s"


def simulate(fmu, md, start, stop, step, outputs, inputs=None):
    """{name: array} of `outputs` at every communication point from 0 to `stop`, with "time";
    a step the FMU discards ends the run there, with a warning on stderr."""
    s = Slave(fmu, instance_name="simulate")
    if inputs:
        in_names, times, values = inputs
        in_refs = [s.var[n] for n in in_names]
        continuous = np.array([v.type == "Real" for v in in_refs])
    first = {}
    if inputs:
        first = dict(zip(in_names, inputs_at(0.0, times, values, continuous)))
    s.enter(0.0, stop)
    for name, value in {**start, **{n: v for n, v in first.items() if n not in start}}.items():
        _set(s, name, value)
    _call(s, s.exit, "ExitInitializationMode")
    n = max(1, math.ceil(stop / step - 1e-9))
    rows = [[0.0] + s.get_any(outputs)]
    for k in range(n):
        t = k * step
        h = min(step, stop - t)
        if h <= 0:
            break
        if inputs:
            for name, v in zip(in_names, inputs_at(t, times, values, continuous)):
                _set(s, name, v)
        try:
            s.do_step(t, h)
        except Exception as e:
            if getattr(e, "status", None) == 2:  # Discard: the FMU stopped early, as it may
                t_end = s.last_successful_time()
                rows.append([t_end] + s.get_any(outputs))
                print(f"powertrain simulate: warning: the FMU stopped at t = {t_end:g} s: {s.last_error()}",
                      file=sys.stderr)
                break
            raise UserError(f"the step from t = {t:g} s to {t + h:g} s failed: "
                            f"{s.last_error() or e}") from None
        rows.append([t + h] + s.get_any(outputs))
    warnings = list(dict.fromkeys(m for status, m in s.messages if status == "Warning"))
    for m in warnings[:5]:
        print(f"powertrain simulate: the FMU warned: {m}", file=sys.stderr)
    if len(warnings) > 5:
        print(f"powertrain simulate: ... and {len(warnings) - 5} other warnings", file=sys.stderr)
    s.terminate()
    s.free()
    a = np.array(rows)
    return {name: a[:, j] for j, name in enumerate(["time"] + outputs)}


def _call(s, f, what):
    try:
        f()
    except Exception as e:
        raise UserError(f"{what} failed: {s.last_error() or e}") from None


def _set(s, name, value):
    v = s.var[name]
    shown = value if not isinstance(value, float) else f"{value:g}"
    try:
        s.set({name: bool(value) if v.type == "Boolean" else value})
    except UserError:
        raise
    except Exception as e:
        raise UserError(f"{name} = {shown} refused: {s.last_error() or e}") from None


def summary(md, result, outputs):
    lines = [f"{md.modelName}: 0 to {result['time'][-1]:g} s, {len(result['time']) - 1} steps; at the end:"]
    width = max(map(len, outputs)) if outputs else 0
    for name in outputs:
        label, scale, offset = plotting.display_unit(md, name)
        x = result[name][-1] * scale + offset
        lines.append(f"  {name:<{width}}  {x:.6g} {label}".rstrip())
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("fmu", help="the .fmu file")
    ap.add_argument("--input", help="CSV of inputs: time [s], then columns named as the FMU's inputs")
    ap.add_argument("--start", nargs="*", default=[], metavar="NAME=VALUE", help="start values of parameters and inputs")
    ap.add_argument("--stop", type=float, help="stop time [s] (default: the cycle's length times its repetitions, "
                                               "the input file's last time, or the default experiment's)")
    ap.add_argument("--step", type=float, help="communication step [s] (default: the default experiment's step size)")
    ap.add_argument("--outputs", nargs="*", help="variables to record (default: every output) and plot "
                                                 "(default: the model's usual set)")
    ap.add_argument("--csv", help="write the result as CSV (SI units)")
    ap.add_argument("--plot", help="write a plot (PNG), panels grouped by unit")
    a = ap.parse_args(argv)
    md = read_description(a.fmu)
    if md.coSimulation is None:
        raise UserError(f"{a.fmu} offers no co-simulation")
    start = typed_start(md, a.start)
    inputs = read_input(a.input, md) if a.input else None
    for name in a.outputs or []:
        v = variable(md, name)
        if v.type not in NUMERIC:
            raise UserError(f"{name} is a {v.type}; only numeric variables can be recorded")
    recorded = a.outputs or [v.name for v in md.modelVariables if v.causality == "output" and v.type in NUMERIC]
    shown = a.outputs or plotting.default_outputs(md)
    if a.stop is not None and not (math.isfinite(a.stop) and a.stop > 0):
        raise UserError(f"--stop {a.stop:g}: the stop time must be a positive number of seconds")
    if a.step is not None and not (math.isfinite(a.step) and a.step > 0):
        raise UserError(f"--step {a.step:g}: the step must be a positive number of seconds")
    stop, why = (a.stop, "--stop") if a.stop else default_stop(md, a.fmu, start, inputs[1][-1] if inputs else None)
    step = a.step or float(md.defaultExperiment.stepSize if md.defaultExperiment and md.defaultExperiment.stepSize
                           else stop / 1000)
    if inputs and stop > inputs[1][-1] + 1e-9:
        print(f"powertrain simulate: note: the inputs hold their last row's values after t = {inputs[1][-1]:g} s",
              file=sys.stderr)
    result = simulate(a.fmu, md, start, stop, step, list(dict.fromkeys(recorded + shown)), inputs)
    if a.csv:
        Path(a.csv).parent.mkdir(parents=True, exist_ok=True)
        names = ["time"] + recorded
        np.savetxt(a.csv, np.column_stack([result[n] for n in names]), delimiter=",",
                   header=",".join(names), comments="", fmt="%.17g")
        print(f"simulate: wrote {a.csv} ({len(result['time'])} rows, 0 to {stop:g} s: {why}, step {step:g} s)")
    if a.plot:
        Path(a.plot).parent.mkdir(parents=True, exist_ok=True)
        title = f"{md.modelName}: {Path(a.input).name if a.input else why}" + (f" ({' '.join(a.start)})" if a.start else "")
        plotting.plot_result(md, result, shown, a.plot, title)
        print(f"simulate: wrote {a.plot}")
    if not a.csv and not a.plot:
        print(summary(md, result, shown))
    return 0


if __name__ == "__main__":
    sys.exit(main())
