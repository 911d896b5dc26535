"""Where every joule of the electric car goes on the thesis' four cycles, and where its motor runs
on its efficiency map: the tools to see the gap to thesis Table 2.6.2.

For configuration 1 of the thesis (one TMK0175-100, tau_T 5.1) on NEDC, NYCC, FTP-75 and JPN 15:
the road's work (drag, rolling, grade), the friction brakes, the motor's copper, iron and
mechanical losses, the kinetic energy left, the energy the motor returns, per km; the positive
shaft work; the cycles' own figures against thesis Table 2.5.1; and the motor's operating points
binned on its efficiency map (thesis Figure 2.3.4), weighted by time and by the electric energy
through them.

    .venv/bin/python scripts/fidelity.py [--ratio 5.1] [--out out/fidelity]

Writes breakdown.csv, breakdown.md (the table the README quotes), operating_points.png, and
sensitivity.md: the four figures of the thesis' row under each candidate reading of its text.
"""
import argparse
import csv
from pathlib import Path

import numpy as np

from .fmu import start_values

from .paths import ROOT
FMU = ROOT / "build" / "ElectricVehicle.fmu"
MAP = ROOT / "data" / "motors" / "TMK0175-100_efficiency.csv"
RPM = 30 / np.pi
# thesis Table 2.5.1: duration s, length km, max speed km/h, average speed km/h
CYCLES = {"NEDC": (1200, 10.7, 120, 32), "NYCC": (600, 1.9, 45, 11), "FTP75": (1874, 17.8, 91, 34),
          "JPN15": (231, 2.2, 70, 33.7)}
DURATION = {"NEDC": 1180.0, "NYCC": 598.0, "FTP75": 1874.0, "JPN15": 231.0}
ENERGIES = ["energyDrag", "energyRolling", "energyGrade", "energyFrictionBrakes", "EM1.energyCopper",
            "EM1.energyIron", "EM1.energyMechanicalLoss", "kineticEnergy", "EM1.energyMagnetic"]
TOTALS = ["energyDrawn", "energyNet", "energyShaft", "distance", "EM1.maxTemperature", "traceErrorRms"]
SERIES = ["speed", "referenceSpeed", "EM1.torque", "busPower"]
WHKM = 1 / 3.6  # J/m to Wh/km


def run(cycle, ratio):
    from fmpy import simulate_fmu
    values = {"EM1": "TMK0175_100", "EM2": "none", "transmissionRatio": ratio, "cycle": cycle,
              "regeneration": 1.0}
    r = simulate_fmu(str(FMU), stop_time=DURATION[cycle], output_interval=0.05,
                     start_values=start_values(FMU, values), output=SERIES + ENERGIES + TOTALS)
    return r


def breakdown(cycle, r, ratio, radius):
    end = {n: float(r[n][-1]) for n in ENERGIES + TOTALS}
    km = end["distance"]
    t, v, torque, p_bus = r["time"], r["speed"], r["EM1.torque"], r["busPower"]
    dt = np.diff(t, prepend=t[0])
    p_shaft = torque * v * ratio / radius
    row = {"cycle": cycle}
    for n in ENERGIES:
        row[n] = end[n] / km * WHKM
    row["returned"] = (end["energyDrawn"] - end["energyNet"]) / km * WHKM
    row["drawn (no regeneration)"] = end["energyDrawn"] / km * WHKM
    row["net (full regeneration)"] = end["energyNet"] / km * WHKM
    row["positive shaft work"] = float(np.sum(np.maximum(p_shaft, 0.0) * dt)) / km * WHKM
    row["negative shaft work"] = float(np.sum(np.minimum(p_shaft, 0.0) * dt)) / km * WHKM
    row["motor efficiency, driving"] = row["positive shaft work"] / row["drawn (no regeneration)"]
    row["max EM temperature degC"] = end["EM1.maxTemperature"] - 273.15
    row["trace error rms km/h"] = end["traceErrorRms"] * 3.6
    # the cycle as driven and as Table 2.5.1 has it
    ref = r["referenceSpeed"]
    thesis = CYCLES[cycle]
    row["length km (thesis)"] = f"{km / 1e3:.2f} ({thesis[1]})"
    row["mean speed km/h (thesis)"] = f"{3.6 * km / DURATION[cycle]:.1f} ({thesis[3]})"
    row["max speed km/h (thesis)"] = f"{3.6 * float(np.max(ref)):.0f} ({thesis[2]})"
    row["duration s (thesis)"] = f"{DURATION[cycle]:.0f} ({thesis[0]})"
    return row, (v * ratio / radius, torque, np.abs(p_bus) * dt, dt)


def read_map():
    with open(MAP) as f:
        rows = list(csv.reader(f))
    speeds = np.array([float(x) for x in rows[0][1:]])
    torques = np.array([float(r[0]) for r in rows[1:]])
    eta = np.array([[float(x) for x in r[1:]] for r in rows[1:]])
    return speeds, torques, eta


def plot(points, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    speeds, torques, eta = read_map()
    fig, axes = plt.subplots(2, len(points), figsize=(4.2 * len(points), 8), sharex=True, sharey=True)
    rpm_edges = np.linspace(0, 5000, 26)
    t_edges = np.linspace(-164, 164, 42)
    for col, (cycle, (w, torque, energy, dt)) in enumerate(points.items()):
        for row, (weights, what) in enumerate([(dt, "time"), (energy, "electric energy")]):
            ax = axes[row, col]
            ax.contour(speeds * RPM, torques, eta, levels=[0.5, 0.7, 0.8, 0.85, 0.9, 0.93], colors="0.6",
                       linewidths=0.7)
            h, xe, ye = np.histogram2d(w * RPM, torque, bins=[rpm_edges, t_edges], weights=weights)
            h = np.where(h > 0, h / h.sum(), np.nan)
            m = ax.pcolormesh(xe, ye, 100 * h.T, cmap="magma_r", shading="auto")
            fig.colorbar(m, ax=ax, label=f"% of {what}")
            ax.set_title(f"{cycle}: share of {what}", fontsize=9)
            ax.grid(alpha=0.2)
            if row == 1:
                ax.set_xlabel("motor speed [rpm]")
            if col == 0:
                ax.set_ylabel("motor torque [N m]")
    fig.suptitle("Configuration 1 (TMK0175-100): operating points on its efficiency map (grey: 50 to 93 %)")
    fig.tight_layout()
    fig.savefig(out / "operating_points.png", dpi=90)
    plt.close(fig)


# Readings of the thesis' text that could explain the gap, each as the
# parameters that express it on top of configuration 1; measured on the four figures of the row.
TMK100 = {"Km": 2.02, "Ra0": 0.483, "T2": 2910.0 / (4960 * np.pi / 30) ** 3, "iPeak": 164 / 2.02}
CANDIDATES = [
    ("this model (k_T / 2, R_s, P_w as windage at w_max)", {}),
    ("internal step 10 ms (the thesis' 100 Hz loop)", {"internalStep": 0.01}),
    ("driver's ampere as k_T's A_rms (force per ampere x2)", {"driver.Kp": 800.0, "driver.KI": 0.5}),
    ("P_w is the winding (copper) loss: no windage", {"EM1": "custom", "EM1.custom.T2": 0.0}),
    ("three-phase equivalent: K_m = k_T, R = 1.5 R_s, bus x2",
     {"EM1": "custom", "EM1.custom.Km": 4.04, "EM1.custom.Ra0": 1.5 * 0.483, "EM1.custom.iPeak": 164 / 4.04,
      "dcVoltage": 1700.0}),
    ("iron-loss resistance halved", {"EM1": "custom", "EM1.custom.Rf": 972.0 / 2}),
    ("DC bus at 600 V instead of 850 V", {"dcVoltage": 600.0}),
    ("K per (km/h)^2, not s^2/m^2 as Table 2.2.1 says", {"vehicle.K": 6e-6 * 3.6 ** 2}),
    ("dry friction T_0 = 1 N m (this model assumes 0.1)", {"EM1": "custom", "EM1.custom.T0": 1.0}),
    # not a reading (Table 2.2.1 gives 925 kg): the mass the thesis' returned energy alone would ask
    ("diagnostic, not a reading: mass 1073 kg (+16 %)", {"vehicle.massWithoutMotors": 1049.0}),
]
THESIS = dict(a=141.7, b=108.6, t60=6.7, vmax=96.0, temp=125.0)
R_TH = 0.0352  # K/W, TMK0175-100, thesis Table 2.6.1


def figures(values):
    """The row's four figures (and the temperature) for one reading: mean Wh/km over the four
    cycles without and with regeneration, 0-60 km/h, steady maximum speed, NEDC peak EM temperature."""
    from .fmu import Slave
    def once(extra, duration, *names):
        s = Slave(FMU, instance_name="fidelity")
        s.initialize(dict({"EM1": "TMK0175_100", "EM2": "none", "transmissionRatio": 5.1}, **values, **extra))
        s.do_step(0.0, duration)
        out = s.get(*names)
        s.terminate()
        s.free()
        return out
    runs = [once({"cycle": c}, DURATION[c], "energyDrawn", "energyNet", "distance", "EM1.maxTemperature")
            for c in CYCLES]
    a = np.mean([r[0] / r[2] for r in runs]) * WHKM
    b = np.mean([r[1] / r[2] for r in runs]) * WHKM
    returned = np.mean([(r[0] - r[1]) / r[2] for r in runs]) * WHKM
    t60 = once({"mission": "acceleration"}, 30.0, "mission.time0to60", "speed")[0]
    vmax = once({"mission": "maxSpeed"}, 300.0, "mission.steadySpeed", "speed")[0] * 3.6
    return dict(a=a, b=b, a_abs=a + returned, t60=t60, vmax=vmax, temp=runs[0][3] - 273.15, nedc_m=runs[0][2])


def sensitivity(out):
    t = THESIS
    lines = ["| reading | energy, no regeneration | energy, full regeneration | returned while braking (a - b) "
             "| 0-60 km/h | max speed | NEDC peak EM temperature |",
             "|---|---|---|---|---|---|---|",
             f"| thesis Table 2.6.2, configuration 1, tau 5.1 | {t['a']} Wh/km | {t['b']} Wh/km | {t['a'] - t['b']:.1f} Wh/km "
             f"| {t['t60']} s | {t['vmax']:.0f} km/h | {t['temp']:.0f} degC |"]
    base = None
    for what, values in CANDIDATES:
        f = figures(values)
        base = base or f
        lines.append(f"| {what} | {f['a']:.1f} Wh/km | {f['b']:.1f} Wh/km | {f['a'] - f['b']:.1f} Wh/km "
                     f"| {f['t60']:.2f} s | {f['vmax']:.0f} km/h | {f['temp']:.0f} degC |")
        if not values:
            lines.append(f"| the same, counting the returned energy as spent in case a | {f['a_abs']:.1f} Wh/km "
                         f"| {f['a']:.1f} Wh/km (drawn) | | | | |")
    # What one loss inside the motor, on all the time, would have to be to close each gap on the
    # NEDC: the energy's over the cycle's duration, the temperature's in the thermal node's steady
    # state (the NEDC lasts 14 of its 82 s time constants). The three agree, but such a loss would
    # return less energy while braking, not the thesis' more.
    per_km = lambda wh_km: wh_km * 3.6 * base["nedc_m"] / DURATION["NEDC"]  # noqa: E731  Wh/km -> W on the NEDC
    lines += ["",
              "One loss inside the motor that would close each gap on the NEDC: "
              f"no regeneration {per_km(t['a'] - base['a']):.0f} W, full regeneration {per_km(t['b'] - base['b']):.0f} W, "
              f"peak temperature {(t['temp'] - base['temp']) / R_TH:.0f} W (R_th = {R_TH} K/W); "
              f"the returned energy would fall below this model's {base['a'] - base['b']:.1f} Wh/km, "
              f"where the thesis' is {t['a'] - t['b']:.1f}."]
    (out / "sensitivity.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ratio", type=float, default=5.1)
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "fidelity")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    from fmpy import read_model_description
    md = read_model_description(str(FMU))
    radius = float(next(v.start for v in md.modelVariables if v.name == "vehicle.radius"))
    rows, points = [], {}
    for cycle in CYCLES:
        row, pts = breakdown(cycle, run(cycle, args.ratio), args.ratio, radius)
        rows.append(row)
        points[cycle] = pts
    mean = {"cycle": "mean of the four"}
    for k in rows[0]:
        if k != "cycle" and isinstance(rows[0][k], float):
            mean[k] = sum(r[k] for r in rows) / len(rows)
    rows.append(mean)
    keys = list(rows[0].keys())
    with open(args.out / "breakdown.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    fmt = lambda x: f"{x:.1f}" if isinstance(x, float) and abs(x) >= 1 else (f"{x:.3f}" if isinstance(x, float) else str(x))  # noqa: E731
    lines = ["| Wh/km unless stated | " + " | ".join(r["cycle"] for r in rows) + " |",
             "|---|" + "---|" * len(rows)]
    for k in keys[1:]:
        lines.append(f"| {k} | " + " | ".join(fmt(r.get(k, "")) for r in rows) + " |")
    (args.out / "breakdown.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    plot(points, args.out)
    sensitivity(args.out)
    print(f"wrote {args.out}/breakdown.csv, breakdown.md, operating_points.png, sensitivity.md")


if __name__ == "__main__":
    main()
