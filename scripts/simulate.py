"""Simulates an FMU with fmpy: its default experiment, or as the options say, optionally with a
CSV of inputs (a 'time' column, then one column per input, repeated times for steps), and writes
the result as CSV and as a PNG plot.

    python scripts/simulate.py build/Battery.fmu --input profile.csv --csv out/r.csv --plot out/r.png
    python scripts/simulate.py build/ElectricVehicle.fmu --start cycle=FTP75 EM2=TMK0175_050 --plot out/ftp.png

Enumerations take their item's name (cycle=FTP75) or number.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

def parse_start(items):
    values = {}
    for item in items:
        name, _, text = item.partition("=")
        try:
            values[name] = float(text)
        except ValueError:
            values[name] = {"true": True, "false": False}.get(text.lower(), text)
    return values

def read_input(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    if "time" not in data.dtype.names:
        raise SystemExit(f"simulate: {path} has no 'time' column")
    return data

def plot(result, outputs, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(outputs), 1, sharex=True, figsize=(9, 1.9 * len(outputs) + 0.8), squeeze=False)
    t = result["time"]
    for ax, (name, unit, scale, offset) in zip(axes[:, 0], outputs):
        ax.plot(t / 60.0, result[name] * scale + offset, lw=1.2)
        ax.set_ylabel(f"{name}\n[{unit}]" if unit else name)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [min]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)

def display_units(md, names):
    """(name, display unit, factor, offset) from the model description's declared display units."""
    units = {u.name: u for u in md.unitDefinitions}
    out = []
    for v in md.modelVariables:
        if v.name not in names:
            continue
        unit, scale, offset = v.unit or "", 1.0, 0.0
        if v.displayUnit and v.unit in units:
            for d in units[v.unit].displayUnits:
                if d.name == v.displayUnit:
                    unit, scale, offset = d.name, d.factor, d.offset
        out.append((v.name, unit, scale, offset))
    out.sort(key=lambda o: names.index(o[0]))
    return out

def main(argv=None):
    from fmpy import read_model_description, simulate_fmu
    from fmu import start_values
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("fmu")
    ap.add_argument("--input", help="CSV of inputs")
    ap.add_argument("--start", nargs="*", default=[], metavar="NAME=VALUE", help="start values")
    ap.add_argument("--stop", type=float, help="stop time [s] (default: the FMU's default experiment)")
    ap.add_argument("--step", type=float, help="output interval [s] (default: the FMU's default step)")
    ap.add_argument("--outputs", nargs="*", help="variables to record and plot (default: every output)")
    ap.add_argument("--csv", help="result CSV")
    ap.add_argument("--plot", help="result PNG")
    a = ap.parse_args(argv)
    md = read_model_description(a.fmu)
    outputs = a.outputs or [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    signals = read_input(a.input) if a.input else None
    result = simulate_fmu(
        a.fmu,
        start_values=start_values(a.fmu, parse_start(a.start)),
        stop_time=a.stop,
        output_interval=a.step,
        input=signals,
        output=outputs,
    )
    if a.csv:
        Path(a.csv).parent.mkdir(parents=True, exist_ok=True)
        np.savetxt(a.csv, np.column_stack([result[n] for n in result.dtype.names]), delimiter=",",
                   header=",".join(result.dtype.names), comments="", fmt="%.17g")
        print(f"simulate: wrote {a.csv} ({len(result)} rows)")
    if a.plot:
        Path(a.plot).parent.mkdir(parents=True, exist_ok=True)
        plot(result, display_units(md, outputs), a.plot, f"{md.modelName}: {Path(a.input).name if a.input else 'default experiment'}")
        print(f"simulate: wrote {a.plot}")
    return result

if __name__ == "__main__":
    main()
    sys.exit(0)
