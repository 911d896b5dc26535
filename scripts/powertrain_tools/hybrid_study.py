"""The studies of thesis section 3.7 with the HybridVehicle FMU, driven by fmpy on this machine's cores or on Dask, cached.

On the NEDC unless stated: (1) the five torque-split strategies with the engine's over-running
resistant torque at 0, 10 and 22 % of its wide-open-throttle torque (3.7.1 to 3.7.3); (2) the
highest speed of full-electric mode from 0 to 120 km/h (3.7.4); (3) the ambient temperature, with
the motor starting at it, and the motor's thermal resistance R_th and time constant tau_th from
half to double, on three NEDCs (3.7.5; the belt motor as EM = custom, whose data start as the
installed TMK0175-050's); (4) the five
strategies on ECE-15, NYCC, FTP-75 and JPN 15 (3.7.6). Writes tables (Markdown, CSV) and plots to
out/hybrid_study/: fuel and its change against pure ICE, the energy dissipated in each component,
the engine's and the powertrain's efficiency, SOC and temperature traces, and the share of fuel
burnt in each region of the engine map. These are this model's answers: nothing is tuned.

    .venv/bin/python scripts/hybrid_study.py [--scheduler tcp://host:8786] [--workers 2]
"""
import argparse
import csv
import os
from pathlib import Path

import numpy as np

from . import runs as runs_on_dask

from .paths import ROOT
FMU = ROOT / "build" / "HybridVehicle.fmu"
STRATEGIES = ["pureIce", "startStop", "fullHybrid", "simpleHybrid", "fullHybridNoRegeneration"]
LABELS = {"pureIce": "1 pure ICE", "startStop": "2 start&stop", "fullHybrid": "3 full hybrid",
          "simpleHybrid": "4 simple hybrid", "fullHybridNoRegeneration": "5 full hybrid, no regen."}
OVERRUN = [0.0, 0.10, 0.22]
CYCLES = {"NEDC": 1180.0, "ECE15": 195.0, "NYCC": 598.0, "FTP75": 1874.0, "JPN15": 231.0}
ELECTRIC_SPEEDS = list(range(0, 130, 10))
AMBIENTS = [-10.0, 0.0, 20.0, 40.0]
THERMAL_SCALES = [0.5, 1.0, 2.0]
# (output, label) of the energies dissipated, section 3.6.3
DISSIPATED = [("energyEngineDriving", "engine"), ("energyEngineOverrunning", "engine over-running"),
              ("energyMotorDriving", "motor driving"), ("energyMotorBraking", "motor braking"),
              ("energyBeltDriving", "belt driving"), ("energyBeltBraking", "belt braking"),
              ("energyBattery", "battery"), ("energyClutchSlip", "clutch slip"), ("energyGearbox", "gearbox"),
              ("energyFrictionBrakes", "friction brakes")]
OUTPUTS = ["engine.fuelMass", "fuelCorrected", "fuelConsumption", "fuelConsumptionCorrected", "socChange",
           "energyFuel", "energyClutchPositive", "energyClutchNegative", "engineMeanEfficiency",
           "powertrainEfficiency", "balanceResidual", "traceErrorMax", "distance", "EM.maxTemperature",
           "battery.temperature"] + [d[0] for d in DISSIPATED]

def run(strategy, cycle="NEDC", overrun=0.10, electric_kmh=50.0, ambient=20.0):
    s = {"strategy": strategy, "cycle": cycle, "engine.overrun.fraction": overrun,
         "electricMode.maxSpeed": electric_kmh / 3.6, "electricMode.fullSpeed": max(electric_kmh - 5.0, 0.0) / 3.6,
         "ambientTemperature": ambient + 273.15, "theta0": ambient + 273.15}
    return {"set": s, "duration": CYCLES[cycle], "outputs": OUTPUTS}

def custom_thermal():
    """The installed motor's R_th and tau_th: the start values of EM.custom.Rth and EM.custom.tauTh."""
    from fmpy import read_model_description
    md = read_model_description(str(FMU))
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in ("EM.custom.Rth", "EM.custom.tauTh")}
    return start["EM.custom.Rth"], start["EM.custom.tauTh"]

BATTERY_FMU = ROOT / "build" / "Battery.fmu"
# the Battery FMU's own cell and ratings (the NCR18650B) make the first pack
CELL = ["cell.E0", "cell.K", "cell.Q", "cell.A", "cell.B", "cell.R", "cell.Ecutoff", "cell.iMaxDischarge",
        "cell.iMaxCharge", "cell.Vmax", "cell.Vmin"]

def first_pack():
    """The hybrid's first pack: the Battery FMU's default NCR18650B energy cells, 96 in series and 4
    in parallel (4.6 kWh), at 70 % SOC, its 345.6 V nominal standing for the motor's 850 V."""
    from fmpy import read_model_description
    md = read_model_description(str(BATTERY_FMU))
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in CELL}
    pack = {f"battery.{n}": start[n] for n in CELL}
    pack.update({"battery.pack.nSeries": 96, "battery.pack.nParallel": 4, "battery.SOC0": 0.7,
                 "battery.voltageScale": 850.0 / 345.6})
    return pack

def tasks():
    first = first_pack()
    for st in STRATEGIES:
        for f in OVERRUN:
            yield ("overrun", st, f), run(st, overrun=f)
            r = run(st, overrun=f)
            r["set"].update(first)
            yield ("first pack", st, f), r
            r = run(st, overrun=f)
            r["set"]["engine.map.engine"] = "FC_INSIGHT"
            yield ("insight", st, f), r
            r = run(st, overrun=f)
            r["set"].update(first)
            r["set"]["engine.map.engine"] = "FC_INSIGHT"
            yield ("insight, first pack", st, f), r
        for c in CYCLES:
            yield ("cycle", st, c), run(st, cycle=c)
    for st in ["fullHybrid", "simpleHybrid"]:
        for v in ELECTRIC_SPEEDS:
            yield ("electric", st, v), run(st, electric_kmh=float(v))
        for a in AMBIENTS:
            yield ("ambient", st, a), run(st, ambient=a)
        rth, tau = custom_thermal()
        for what in ("Rth", "tauTh"):
            for k in THERMAL_SCALES:
                r = run(st)
                r["set"].update({"EM": "custom", "repetitions": 3,
                                 f"EM.custom.{what}": k * (rth if what == "Rth" else tau)})
                r["duration"] = 3 * 1180.0
                yield ("thermal", st, what, k), r

def table(path, header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(x) for x in r) + " |" for r in rows]
    (path.with_suffix(".md")).write_text("\n".join(lines) + "\n")
    with open(path.with_suffix(".csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return "\n".join(lines)

def traces(out):
    """Time series of strategies 1, 3 and 4 on the NEDC (one local fmpy run each) for the SOC and
    temperature traces and the share of fuel in each region of the engine map."""
    from fmpy import simulate_fmu
    from .fmu import start_values
    series = {}
    for st in ["pureIce", "fullHybrid", "simpleHybrid"]:
        series[st] = simulate_fmu(str(FMU), stop_time=1180.0, output_interval=0.1,
                                  start_values=start_values(FMU, {"strategy": st}),
                                  output=["speed", "battery.SOC", "EM.temperature", "battery.temperature", "engine.speed",
                                          "engine.torque", "engine.maxTorque", "engine.fuelMassFlow"])
    return series

def plots(out, results, series):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    x = np.arange(len(STRATEGIES))
    fig, ax = plt.subplots(1, 2, figsize=(14, 4.8))
    base = {f: results[("overrun", "pureIce", f)]["fuelCorrected"] for f in OVERRUN}
    for k, f in enumerate(OVERRUN):
        fuel = [results[("overrun", st, f)]["fuelCorrected"] * 1e3 for st in STRATEGIES]
        ax[0].bar(x + (k - 1) * 0.27, fuel, 0.27, label=f"over-running {f:.0%} of WOT")
        change = [100 * (results[("overrun", st, f)]["fuelCorrected"] / base[f] - 1) for st in STRATEGIES]
        ax[1].bar(x + (k - 1) * 0.27, change, 0.27, label=f"over-running {f:.0%}")
    for a, title in zip(ax, ["charge-corrected fuel on the NEDC [g]", "change against pure ICE [%]"]):
        a.set_xticks(x, [LABELS[s] for s in STRATEGIES], rotation=15, fontsize=8)
        a.set_title(title)
        a.grid(axis="y", alpha=0.3)
    # the legends where no bar reaches: above the fuel's bars, below the (negative) changes
    ax[0].set_ylim(0, 1.3 * ax[0].get_ylim()[1])
    ax[0].legend(fontsize=8, ncol=3, loc="upper center")
    ax[1].set_ylim(1.35 * ax[1].get_ylim()[0], 0)
    ax[1].legend(fontsize=8, ncol=3, loc="lower center")
    fig.tight_layout()
    fig.savefig(out / "fuel_by_strategy.png", dpi=100)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(11, 5))
    bottom = np.zeros(len(STRATEGIES))
    for name, label in DISSIPATED:
        e = np.array([results[("overrun", st, 0.10)][name] / 3600.0 for st in STRATEGIES])
        ax.bar(x, e, 0.6, bottom=bottom, label=label)
        bottom += e
    ax.set_xticks(x, [LABELS[s] for s in STRATEGIES], fontsize=8)
    ax.set_ylabel("energy dissipated on the NEDC [Wh]")
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(out / "dissipated_by_component.png", dpi=100)
    plt.close(fig)
    fig, ax = plt.subplots(1, 2, figsize=(14, 4.5))
    for k, f in enumerate(OVERRUN):
        ax[0].bar(x + (k - 1) * 0.27, [100 * results[("overrun", s, f)]["engineMeanEfficiency"] for s in STRATEGIES],
                  0.27, label=f"{f:.0%}")
        ax[1].bar(x + (k - 1) * 0.27, [100 * results[("overrun", s, f)]["powertrainEfficiency"] for s in STRATEGIES],
                  0.27, label=f"{f:.0%}")
    for a, title in zip(ax, ["mean engine efficiency [%]", "powertrain efficiency, 3.6.11 [%]"]):
        a.set_xticks(x, [LABELS[s] for s in STRATEGIES], rotation=15, fontsize=8)
        a.set_title(title)
        a.legend(title="over-running", fontsize=8)
        a.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "efficiencies.png", dpi=100)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for st in ["fullHybrid", "simpleHybrid"]:
        ax.plot(ELECTRIC_SPEEDS, [results[("electric", st, v)]["fuelCorrected"] * 1e3 for v in ELECTRIC_SPEEDS], "o-",
                label=LABELS[st])
    ax.set_xlabel("highest speed of full-electric mode [km/h]")
    ax.set_ylabel("charge-corrected fuel on the NEDC [g]")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "electric_speed_limit.png", dpi=100)
    plt.close(fig)
    if not series:
        return
    fig, ax = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for st, r in series.items():
        ax[0].plot(r["time"], r["battery.SOC"] * 100, label=LABELS[st])
        ax[1].plot(r["time"], r["EM.temperature"] - 273.15, label=LABELS[st])
        ax[2].plot(r["time"], r["battery.temperature"] - 273.15, label=LABELS[st])
    for a, y in zip(ax, ["SOC [%]", "motor temperature [degC]", "battery temperature [degC]"]):
        a.set_ylabel(y)
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    ax[2].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(out / "soc_and_temperatures.png", dpi=100)
    plt.close(fig)
    fig, ax = plt.subplots(1, len(series), figsize=(15, 4.5), sharey=True)
    for a, (st, r) in zip(ax, series.items()):
        rpm = r["engine.speed"] * 30 / np.pi
        fuel = r["engine.fuelMassFlow"] * 0.1
        h, xe, ye = np.histogram2d(rpm, r["engine.torque"], bins=[np.arange(0, 6001, 250), np.arange(-20, 91, 5)],
                                   weights=fuel)
        share = 100 * h / max(fuel.sum(), 1e-12)
        m = a.pcolormesh(xe, ye, np.ma.masked_equal(share.T, 0.0), cmap="viridis")
        on = r["engine.maxTorque"] > 0
        a.plot(rpm[on], r["engine.maxTorque"][on], "r.", ms=1)
        a.set_title(f"{LABELS[st]}: % of the fuel")
        a.set_xlabel("engine speed [rpm]")
        fig.colorbar(m, ax=a)
    ax[0].set_ylabel("engine torque [N m]")
    fig.tight_layout()
    fig.savefig(out / "fuel_on_the_engine_map.png", dpi=100)
    plt.close(fig)

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scheduler", help="address of a Dask scheduler (default: worker processes on this machine)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", default=str(ROOT / "out" / "hybrid_study"))
    ap.add_argument("--cache", default=str(ROOT / ".cache" / "hybrid_study"))
    ap.add_argument("--no-traces", action="store_true", help="skip the time-series runs and their plots")
    a = ap.parse_args(argv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    results = runs_on_dask.compute(list(tasks()), FMU, a.cache, a.scheduler, a.workers, label="hybrid study")
    g = lambda *k: results[k]
    rows = []
    for st in STRATEGIES:
        for f in OVERRUN:
            r, pure = g("overrun", st, f), g("overrun", "pureIce", f)
            rows.append([LABELS[st], f"{f:.0%}", f"{r['engine.fuelMass'] * 1e3:.1f}", f"{r['fuelConsumption'] * 1e8:.2f}",
                         f"{r['fuelConsumptionCorrected'] * 1e8:.2f}",
                         f"{100 * (r['fuelCorrected'] / pure['fuelCorrected'] - 1):+.1f} %", f"{100 * r['socChange']:+.1f} %",
                         f"{100 * r['engineMeanEfficiency']:.1f} %", f"{100 * r['powertrainEfficiency']:.1f} %",
                         f"{r['EM.maxTemperature'] - 273.15:.0f}", f"{r['balanceResidual'] / r['energyFuel']:.1e}"])
    print(table(out / "strategies", ["strategy", "over-running", "fuel [g]", "l/100 km", "corrected l/100 km",
                                     "corrected vs pure ICE", "SOC change", "engine efficiency", "powertrain efficiency",
                                     "max motor temperature [degC]", "3.6.10 residual / fuel"], rows))
    rows = []
    for st in STRATEGIES:
        for f in OVERRUN:
            cells = []
            for pack in ("overrun", "first pack"):
                r = g(pack, st, f)
                cells += [f"{r['engine.fuelMass'] * 1e3:.1f}", f"{100 * r['socChange']:+.1f} %",
                          f"{r['fuelCorrected'] * 1e3:.1f}", f"{r['energyBattery'] / 3600:.1f}"]
            rows.append([LABELS[st], f"{f:.0%}"] + cells)
    print(table(out / "packs", ["strategy", "over-running", "fuel [g]", "SOC change", "corrected fuel [g]",
                                "battery loss [Wh]", "first pack: fuel [g]", "SOC change", "corrected fuel [g]",
                                "battery loss [Wh]"], rows))
    rows = []
    for st in STRATEGIES:
        for f in OVERRUN:
            cells = []
            for run_set in ("overrun", "insight", "first pack", "insight, first pack"):
                r, pure = g(run_set, st, f), g(run_set, "pureIce", f)
                cells += [f"{r['fuelCorrected'] * 1e3:.1f} ({100 * (r['fuelCorrected'] / pure['fuelCorrected'] - 1):+.1f} %)",
                          f"{100 * r['engineMeanEfficiency']:.1f} %"]
            rows.append([LABELS[st], f"{f:.0%}"] + cells)
    print(table(out / "engines", ["strategy", "over-running", "FC_SI41: corrected fuel [g] (vs pure ICE)",
                                  "engine efficiency", "FC_INSIGHT", "engine efficiency", "FC_SI41, first pack",
                                  "engine efficiency", "FC_INSIGHT, first pack", "engine efficiency"], rows))
    # every engine and pack: the thesis' quantities and where the energy went (3.6.3 to 3.6.8), Wh
    wh = lambda r, *names: f"{sum(r[n] for n in names) / 3600:.0f}"
    for run_set, name in (("overrun", "FC_SI41, 60-cell pack"), ("insight", "FC_INSIGHT, 60-cell pack"),
                          ("first pack", "FC_SI41, first pack"), ("insight, first pack", "FC_INSIGHT, first pack")):
        rows = []
        for st in STRATEGIES:
            for f in OVERRUN:
                r = g(run_set, st, f)
                rows.append([LABELS[st], f"{f:.0%}", f"{r['engine.fuelMass'] * 1e3:.1f}", f"{100 * r['socChange']:+.1f} %",
                             f"{r['fuelCorrected'] * 1e3:.1f}", f"{100 * r['engineMeanEfficiency']:.1f} %",
                             f"{100 * r['powertrainEfficiency']:.1f} %", wh(r, "energyEngineDriving"),
                             wh(r, "energyEngineOverrunning"), wh(r, "energyMotorDriving", "energyMotorBraking"),
                             wh(r, "energyBeltDriving", "energyBeltBraking"), wh(r, "energyBattery"),
                             wh(r, "energyClutchSlip", "energyGearbox"), wh(r, "energyFrictionBrakes")])
        stem = name.replace(", ", "_").replace(" ", "_").replace("-", "_").lower()
        print(f"{name}:")
        print(table(out / f"detail_{stem}", ["strategy", "over-running", "fuel [g]", "SOC change", "corrected [g]",
                                            "engine eff.", "powertrain eff.", "engine [Wh]", "over-running [Wh]",
                                            "motor [Wh]", "belt [Wh]", "battery [Wh]", "clutch, gearbox [Wh]",
                                            "brakes [Wh]"], rows))
    rows = [[LABELS[st]] + [f"{g('cycle', st, c)['fuelConsumptionCorrected'] * 1e8:.2f}" for c in CYCLES]
            for st in STRATEGIES]
    print(table(out / "cycles", ["strategy (corrected l/100 km)"] + list(CYCLES), rows))
    rows = [[f"{v}"] + [f"{g('electric', st, v)['fuelCorrected'] * 1e3:.1f}" for st in ["fullHybrid", "simpleHybrid"]]
            for v in ELECTRIC_SPEEDS]
    print(table(out / "electric_speed_limit", ["full-electric up to [km/h]", "3 full hybrid: corrected fuel [g]",
                                               "4 simple hybrid: corrected fuel [g]"], rows))
    rows = [[f"{t:.0f}"] + [f"{g('ambient', st, t)['fuelCorrected'] * 1e3:.1f} g, motor up to {g('ambient', st, t)['EM.maxTemperature'] - 273.15:.0f} degC"
                           for st in ["fullHybrid", "simpleHybrid"]] for t in AMBIENTS]
    print(table(out / "ambient", ["ambient [degC]", "3 full hybrid", "4 simple hybrid"], rows))
    rows = []
    for what in ("Rth", "tauTh"):
        for k in THERMAL_SCALES:
            rows.append([f"{what} x {k:g}"] + [
                f"{g('thermal', st, what, k)['fuelCorrected'] * 1e3:.1f} g, motor up to "
                f"{g('thermal', st, what, k)['EM.maxTemperature'] - 273.15:.0f} degC" for st in ["fullHybrid", "simpleHybrid"]])
    print(table(out / "motor_thermal", ["motor (three NEDCs)", "3 full hybrid", "4 simple hybrid"], rows))
    plots(out, results, {} if a.no_traces else traces(out))
    print(f"hybrid study: wrote {out}")

if __name__ == "__main__":
    main()
