"""The HybridVehicle FMU on a cycle with fmpy (the README's main job ends with it): speed against
its reference, engine and motor torques, gear, engine on, SOC and temperatures over time
(traces.png), and where the energy went (the books of thesis sections 3.6.3 to 3.6.11) as
labelled bars: what came in, what the powertrain lost, and the work on the road (energy.png).

    powertrain plot-hybrid build/HybridVehicle.fmu --start strategy=simpleHybrid --out out/hybrid
"""
import argparse
import csv
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu

from . import plotting
from .fmu import read_description
from .simulate import typed_start

TRACES = plotting.DEFAULT_OUTPUTS["HybridVehicle"]
# (output, label): the three parts of the books of equation 3.6.10.
ENERGY_IN = [("energyFuel", "fuel (chemical energy)"), ("battery.energyChemical", "battery, net drawn (chemical)")]
LOSSES = [("energyEngineDriving", "engine loss, driving (fuel less brake work)"),
          ("energyEngineOverrunning", "engine loss, over-running"),
          ("energyMotorDriving", "motor loss, driving"), ("energyMotorBraking", "motor loss, braking"),
          ("energyBeltDriving", "belt loss, motor driving"), ("energyBeltBraking", "belt loss, motor braking"),
          ("energyBattery", "battery loss (R i^2)"), ("energyClutchSlip", "clutch slip loss"),
          ("energyGearbox", "gearbox and final drive loss"), ("energyTyreSlip", "tyre slip loss")]
ROAD = [("energyDrag", "aerodynamic drag"), ("energyRolling", "rolling resistance"), ("energyGrade", "grade"),
        ("energyFrictionBrakes", "friction brakes")]
PARTS = [("energy in", ENERGY_IN, "tab:green"), ("lost in the powertrain", LOSSES, "tab:red"),
         ("work on the road and the brakes", ROAD, "tab:blue")]


def energy_figure(end, path, title):
    """Horizontal bars, one a term, coloured by part, each labelled with its value."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = [(label, end[name], colour, part) for part, terms, colour in PARTS
            for name, label in terms if name in end and (abs(end[name]) > 0.05 or name in ("energyFuel",))]
    fig, ax = plt.subplots(figsize=(10, 0.34 * len(rows) + 1.6))
    y = np.arange(len(rows))[::-1]
    seen = set()
    for yi, (label, wh, colour, part) in zip(y, rows):
        ax.barh(yi, wh, color=colour, label=part if part not in seen else None)
        seen.add(part)
        ax.text(max(wh, 0) + 0.01 * max(r[1] for r in rows), yi, f"{wh:,.0f} Wh", va="center", fontsize=8)
    ax.set_yticks(y, [r[0] for r in rows], fontsize=8)
    ax.set_xlabel("energy over the run [Wh]")
    ax.set_xlim(min(0, min(r[1] for r in rows) * 1.1), max(r[1] for r in rows) * 1.15)
    ax.axvline(0, color="k", lw=0.6)
    ax.grid(axis="x", alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("fmu")
    p.add_argument("--start", nargs="*", default=[], help="name=value parameters (enumerations by item name)")
    p.add_argument("--stop", type=float, default=1180.0)
    p.add_argument("--out", default="out/hybrid")
    a = p.parse_args(argv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    md = read_description(a.fmu)
    names = TRACES + [n for _, terms, _ in PARTS for n, _ in terms] + [
        "distance", "fuelConsumption", "fuelConsumptionCorrected", "balanceResidual", "powertrainEfficiency",
        "engine.restarts", "referenceSpeed"]
    names = list(dict.fromkeys(n for n in names if any(v.name == n for v in md.modelVariables)))
    r = simulate_fmu(a.fmu, stop_time=a.stop, output_interval=1.0, output=names, start_values=typed_start(md, a.start))
    with open(out / "result.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(r.dtype.names)
        w.writerows(r.tolist())
    label = " ".join(a.start) or "default strategy"
    plotting.plot_series([plotting.Series.of(md, n) for n in TRACES], {n: r[n] for n in r.dtype.names},
                         out / "traces.png",
                         f"{md.modelName} ({label}): {r['fuelConsumption'][-1] * 1e8:.2f} l/100 km "
                         f"({r['fuelConsumptionCorrected'][-1] * 1e8:.2f} charge-corrected)")
    end = {n: float(r[n][-1]) / 3600.0 for n in r.dtype.names[1:]}
    energy_figure(end, out / "energy.png",
                  f"Where the energy went: {md.modelName} ({label}), {r['distance'][-1] / 1000:.1f} km\n"
                  f"powertrain efficiency {r['powertrainEfficiency'][-1] * 100:.1f} %, "
                  f"energy in less energy out (equation 3.6.10): {r['balanceResidual'][-1]:.1e} J")
    print(f"{a.fmu}: {r['fuelConsumption'][-1] * 1e8:.2f} l/100 km, charge-corrected "
          f"{r['fuelConsumptionCorrected'][-1] * 1e8:.2f}, {int(r['engine.restarts'][-1])} restarts, "
          f"balance residual {r['balanceResidual'][-1]:.2e} J; plots in {out}")
    return 0


if __name__ == "__main__":
    main()
