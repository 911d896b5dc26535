"""The HybridVehicle FMU on a cycle with fmpy (the README's main job ends with it): speed against
its reference, engine and motor torques, gear, SOC and temperatures over time, and where the
energy went (the books of thesis sections 3.6.3 to 3.6.11) as bars.

    python scripts/plot_hybrid.py build/HybridVehicle.fmu --start strategy=simpleHybrid --out out/hybrid
"""
import argparse
import csv
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu

from fmu import start_values
from simulate import parse_start

TRACES = ["speed", "referenceSpeed", "engine.torque", "EM.torque", "gear", "battery.SOC", "EM.temperature",
          "battery.temperature", "engine.on", "engine.fuelMass"]
# (output, label, side): fuel and the battery's chemical energy come in, the rest goes out.
BOOKS = [("energyFuel", "fuel", "in"), ("battery.energyChemical", "battery (chemical)", "in"),
         ("energyClutchNegative", "clutch, braking", "in"),
         ("energyEngineDriving", "engine", "out"), ("energyEngineOverrunning", "engine over-running", "out"),
         ("energyMotorDriving", "motor driving", "out"), ("energyMotorBraking", "motor braking", "out"),
         ("energyBeltDriving", "belt", "out"), ("energyBeltBraking", "belt (braking)", "out"),
         ("energyBattery", "battery", "out"), ("energyClutchPositive", "clutch, driving", "out")]
CAR = [("energyClutchSlip", "clutch slip"), ("energyGearbox", "gearbox"), ("energyDrag", "drag"),
       ("energyRolling", "rolling"), ("energyGrade", "grade"), ("energyFrictionBrakes", "friction brakes")]

def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("fmu")
    p.add_argument("--start", nargs="*", default=[], help="name=value parameters (enumerations by item name)")
    p.add_argument("--stop", type=float, default=1180.0)
    p.add_argument("--out", default="out/hybrid")
    a = p.parse_args(argv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    names = TRACES + [b[0] for b in BOOKS] + [c[0] for c in CAR] + ["distance", "fuelConsumption",
                                                                    "fuelConsumptionCorrected", "balanceResidual",
                                                                    "powertrainEfficiency", "engine.restarts"]
    r = simulate_fmu(a.fmu, stop_time=a.stop, output_interval=1.0, output=names,
                     start_values=start_values(a.fmu, parse_start(a.start)))
    with open(out / "result.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(r.dtype.names)
        w.writerows(r.tolist())
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = r["time"] / 60.0
    fig, ax = plt.subplots(5, 1, sharex=True, figsize=(10, 11))
    ax[0].plot(t, r["referenceSpeed"] * 3.6, "k--", lw=1, label="reference")
    ax[0].plot(t, r["speed"] * 3.6, lw=1.2, label="car")
    ax[0].set_ylabel("speed [km/h]")
    ax[0].legend(loc="upper left")
    ax[1].plot(t, r["engine.torque"], lw=1, label="engine")
    ax[1].plot(t, r["EM.torque"], lw=1, label="motor (its shaft)")
    ax[1].set_ylabel("torque [N m]")
    ax[1].legend(loc="upper left")
    ax[2].step(t, r["gear"], where="post", lw=1)
    ax[2].plot(t, r["engine.on"] * 0.5, lw=0.8, label="engine on (0.5)")
    ax[2].set_ylabel("gear")
    ax[2].legend(loc="upper left")
    ax[3].plot(t, r["battery.SOC"] * 100, lw=1.2)
    ax[3].set_ylabel("SOC [%]")
    ax[4].plot(t, r["EM.temperature"] - 273.15, lw=1.2, label="motor")
    ax[4].plot(t, r["battery.temperature"] - 273.15, lw=1.2, label="battery")
    ax[4].set_ylabel("temperature [degC]")
    ax[4].legend(loc="upper left")
    ax[4].set_xlabel("time [min]")
    fig.suptitle(f"{Path(a.fmu).stem} {' '.join(a.start)}: {r['fuelConsumption'][-1] * 1e8:.2f} l/100 km "
                 f"({r['fuelConsumptionCorrected'][-1] * 1e8:.2f} charge-corrected)")
    fig.tight_layout()
    fig.savefig(out / "traces.png", dpi=110)
    end = {n: r[n][-1] / 3600.0 for n in r.dtype.names[1:]}
    fig, ax = plt.subplots(figsize=(10, 4.5))
    bottom = {"in": 0.0, "out": 0.0, "car": 0.0}
    for name, label, side in BOOKS:
        ax.bar(side, end[name], bottom=bottom[side], label=label)
        ax.text(side, bottom[side] + end[name] / 2, f"{label} {end[name]:.0f} Wh", ha="center", va="center",
                fontsize=7)
        bottom[side] += end[name]
    for name, label in CAR:
        ax.bar("car (from the clutch)", end[name], bottom=bottom["car"])
        ax.text("car (from the clutch)", bottom["car"] + end[name] / 2, f"{label} {end[name]:.0f} Wh", ha="center",
                va="center", fontsize=7)
        bottom["car"] += end[name]
    ax.set_ylabel("energy [Wh]")
    ax.set_title(f"Where the energy went (3.6.10 residual {r['balanceResidual'][-1]:.2e} J, "
                 f"powertrain efficiency {r['powertrainEfficiency'][-1] * 100:.1f} %)")
    fig.tight_layout()
    fig.savefig(out / "energy.png", dpi=110)
    print(f"{a.fmu}: {r['fuelConsumption'][-1] * 1e8:.2f} l/100 km, charge-corrected "
          f"{r['fuelConsumptionCorrected'][-1] * 1e8:.2f}, {int(r['engine.restarts'][-1])} restarts, "
          f"balance residual {r['balanceResidual'][-1]:.2e} J; plots in {out}")

if __name__ == "__main__":
    main()
