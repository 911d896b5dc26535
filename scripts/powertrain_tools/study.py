"""The design study of thesis section 2.6 with the ElectricVehicle FMU, driven by fmpy on this machine's cores or on Dask.

For six motor configurations it sweeps the transmission ratio tau_T, runs the four missions of
section 2.5 (hill start, hill travel, maximum speed, 0-60 km/h) and four cycles (NEDC, NYCC,
FTP-75, JPN 15), finds the range of tau_T that meets the requirements, and inside it the tau_T that
minimizes the average Wh/km (equal weights), without and with regeneration. Writes a table
(Markdown and CSV) and plots to out/study/. Results are cached in .cache/study/, keyed by the
FMU's GUID and every parameter of a run, so a re-run only computes what changed.

    .venv/bin/python scripts/study.py [--scheduler tcp://host:8786] [--workers 2] [--ratios 2.5:7:0.1]

Choices the thesis leaves open, made here: every run starts with the motors at 20 degC in 20 degC
air; missions start from standstill; the car's internal step is its automatic one (0.1 s for one
TMK0175-100, 1/16 s for two at tau_T = 7; consumption within 2.7e-4 of 1 ms over the study's ratios, see the FMU's page); hill start passes when 30 km/h is held within 1 km/h for 60 s without a break within a
400 s mission (a marginal ratio accelerates slowly: 0.05 m/s^2 at tau_T = 4.75 for configuration 1); hill travel passes when 50 km/h is still held within 2 % after 1200 s on 15 % (thermal
steady state: about ten motor time constants); the maximum speed is the speed once the
acceleration stayed below 0.005 m/s^2 for 10 s on a 300 s full-request run; the 0-60 km/h time
comes from a 30 s full-request run. Current-controller gains, T0 and the rest: see the Motor
FMU's documentation.
"""
import argparse
import csv
import os
import sys
from pathlib import Path

from . import runs as runs_on_dask

from .paths import ROOT
FMU = ROOT / "build" / "ElectricVehicle.fmu"
CACHE = ROOT / ".cache" / "study"
OUT = ROOT / "out" / "study"

# (label, EM1, EM2, strategy), by the items of the FMU's enumerations
A, B = "TMK0175_050", "TMK0175_100"
CONFIGURATIONS = [
    ("1: 100", B, "none", "em1First"),
    ("2: 050 + 100, s1", A, B, "em1First"),
    ("3: 100 + 050, s1", B, A, "em1First"),
    ("4: 100 + 100, s1", B, B, "em1First"),
    ("5: 100 + 050, s2", B, A, "proportional"),
    ("6: 100 + 100, s2", B, B, "proportional"),
]
# item of the 'cycle' enumeration and duration, s
CYCLES = {"NEDC": 1180.0, "NYCC": 598.0, "FTP75": 1874.0, "JPN15": 231.0}
# item of the 'mission' enumeration and duration, s
MISSIONS = {"hillStart": 400.0, "hillTravel": 1200.0, "maxSpeed": 300.0, "acceleration": 30.0}
OUTPUTS = ["consumption", "consumptionNoRegeneration", "mission.maxSpeed", "mission.steadySpeed",
           "mission.timeAtTarget", "mission.time0to60", "EM1.maxTemperature", "EM2.maxTemperature", "speed",
           "distance"]

def runs(ratios):
    for label, em1, em2, strategy in CONFIGURATIONS:
        for ratio in ratios:
            base = {"EM1": em1, "EM2": em2, "strategy": strategy, "transmissionRatio": ratio}
            for name, duration in CYCLES.items():
                yield (label, ratio, name), {"set": dict(base, cycle=name), "duration": duration, "outputs": OUTPUTS}
            for name, duration in MISSIONS.items():
                yield (label, ratio, name), {"set": dict(base, mission=name), "duration": duration, "outputs": OUTPUTS}

def configure(out, cache):
    global OUT, CACHE
    OUT, CACHE = Path(out), Path(cache)

def analyse(results, ratios):
    rows, curves = [], {}
    for label, *_ in CONFIGURATIONS:
        ok, per_ratio = [], []
        for r in ratios:
            g = lambda n, k: results[(label, r, n)][k]
            hill_start = g("hillStart", "mission.timeAtTarget") >= 60.0
            hill_travel = g("hillTravel", "speed") >= (50 - 1) / 3.6
            vmax = g("maxSpeed", "mission.steadySpeed") * 3.6
            t60 = g("acceleration", "mission.time0to60")
            fine = hill_start and hill_travel and vmax > 100.0 and 0.0 < t60 < 8.0
            regen = sum(g(c, "consumption") for c in CYCLES) / len(CYCLES) / 3.6
            none = sum(g(c, "consumptionNoRegeneration") for c in CYCLES) / len(CYCLES) / 3.6
            per_ratio.append(dict(ratio=r, fine=fine, regen=regen, none=none, vmax=vmax, t60=t60,
                                  hill_start=g("hillStart", "mission.maxSpeed") * 3.6,
                                  hill_travel=g("hillTravel", "speed") * 3.6,
                                  cycles={c: (g(c, "consumptionNoRegeneration") / 3.6, g(c, "consumption") / 3.6) for c in CYCLES},
                                  t1=max(g(c, "EM1.maxTemperature") for c in CYCLES) - 273.15,
                                  t2=max(g(c, "EM2.maxTemperature") for c in CYCLES) - 273.15))
            if fine:
                ok.append(per_ratio[-1])
        curves[label] = per_ratio
        if not ok:
            rows.append(dict(configuration=label, allowed="none"))
            continue
        best_none = min(ok, key=lambda p: p["none"])
        best_regen = min(ok, key=lambda p: p["regen"])
        rows.append(dict(configuration=label, allowed=f"{ok[0]['ratio']:g} - {ok[-1]['ratio']:g}",
                         ratio_no_regen=best_none["ratio"], wh_km_no_regen=round(best_none["none"], 2),
                         ratio_regen=best_regen["ratio"], wh_km_regen=round(best_regen["regen"], 2),
                         t0_60_s=round(best_regen["t60"], 2), max_speed_kmh=round(best_regen["vmax"], 1),
                         max_temp_em1_degC=round(best_regen["t1"], 1),
                         max_temp_em2_degC=round(best_regen["t2"], 1) if CONFIGURATIONS[[c[0] for c in CONFIGURATIONS].index(label)][2] else "-"))
    return rows, curves

def spans(curve):
    """The runs of ratios that miss a requirement, each as one (first, last) band half a step
    wider on each side (one patch per band: drawing one per ratio cost a tenth of a second)."""
    out, half = [], 0.5 * (curve[1]["ratio"] - curve[0]["ratio"]) if len(curve) > 1 else 0.05
    for p in curve:
        if p["fine"]:
            continue
        lo, hi = p["ratio"] - half, p["ratio"] + half
        if out and abs(out[-1][1] - lo) < 1e-9:
            out[-1] = (out[-1][0], hi)
        else:
            out.append((lo, hi))
    return out

def plots(curves):
    consumption_figure(curves)
    missions_figure(curves)

def consumption_figure(curves):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 3, figsize=(15, 8), sharex=True)
    for ax, (label, c) in zip(axes.flat, curves.items()):
        r = [p["ratio"] for p in c]
        for cyc in CYCLES:
            line, = ax.plot(r, [p["cycles"][cyc][0] for p in c], lw=1, label=f"{cyc} no regen.")
            ax.plot(r, [p["cycles"][cyc][1] for p in c], "--", lw=1, color=line.get_color(), label=f"{cyc} regen.")
        ax.plot(r, [p["none"] for p in c], "k", lw=2.2, label="average, no regen.")
        ax.plot(r, [p["regen"] for p in c], "k--", lw=2.2, label="average, regen.")
        for lo, hi in spans(c):
            ax.axvspan(lo, hi, color="0.9", lw=0)
        ax.set_title(f"configuration {label}")
        ax.set_ylabel("Wh/km")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("transmission ratio tau_T (grey: requirements not met)")
    axes.flat[0].legend(fontsize=7, ncol=2)
    fig.subplots_adjust(left=0.05, right=0.99, bottom=0.08, top=0.96, wspace=0.18, hspace=0.15)  # tight_layout: a third of the drawing
    fig.savefig(OUT / "consumption_vs_ratio.png", dpi=100)
    plt.close(fig)

def missions_figure(curves):
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5), sharex=True)
    for label, c in curves.items():
        r = [p["ratio"] for p in c]
        axes[0].plot(r, [p["hill_start"] for p in c], label=label)
        axes[1].plot(r, [p["hill_travel"] for p in c], label=label)
        axes[2].plot(r, [p["vmax"] for p in c], label=label)
    for ax, title, req in zip(axes, ["hill start, 25 %: highest speed", "hill travel, 15 %: speed after 1200 s", "maximum speed, flat"], [30, 50, 100]):
        ax.axhline(req, color="r", lw=1)
        ax.set_title(title)
        ax.set_ylabel("km/h")
        ax.set_xlabel("tau_T")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.subplots_adjust(left=0.05, right=0.99, bottom=0.12, top=0.93, wspace=0.2)  # tight_layout: a third of the drawing
    fig.savefig(OUT / "missions_vs_ratio.png", dpi=100)
    plt.close(fig)

def third_nedc(rows):
    """Temperatures and efficiency along the third of three NEDCs, configurations 3 and 5, at their
    chosen ratio (thesis section 2.6): (label, time in the third NEDC, EM1 and EM2 in degC,
    cumulative efficiency in %) for each."""
    from .fmu import Slave
    slave, curves = None, []
    for row in rows:
        label = row["configuration"]
        if not (label.startswith("3") or label.startswith("5")) or "ratio_regen" not in row:
            continue
        _, em1, em2, strategy = CONFIGURATIONS[[c[0] for c in CONFIGURATIONS].index(label)]
        if slave is None:
            slave = Slave(FMU, instance_name="third-nedc")
        else:
            slave.reset()
        slave.initialize({"EM1": em1, "EM2": em2, "strategy": strategy, "repetitions": 3,
                          "transmissionRatio": row["ratio_regen"]})
        t, series = [], []
        for k in range(3 * 1180):
            slave.do_step(float(k), 1.0)
            if k + 1 >= 2 * 1180:
                t.append(k + 1 - 2 * 1180)
                series.append(slave.get("EM1.temperature", "EM2.temperature", "powertrainEfficiency"))
        curves.append((label, t, [s[0] - 273.15 for s in series], [s[1] - 273.15 for s in series],
                       [100 * s[2] for s in series]))
    if slave is not None:
        slave.free()
    return curves

def draw_third_nedc(curves):
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    for label, t, t1, t2, eff in curves:
        axes[0].plot(t, t1, label=f"{label}: EM1")
        axes[0].plot(t, t2, "--", label=f"{label}: EM2")
        axes[1].plot(t, eff, label=f"{label} (cumulative)")
    axes[0].set_ylabel("temperature [degC]")
    axes[1].set_ylabel("powertrain efficiency [%]")
    axes[1].set_xlabel("time in the third NEDC [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(OUT / "third_nedc_configurations_3_and_5.png", dpi=100)
    plt.close(fig)

def drawer(inbox):
    """The figures, in a process of its own forked at the start: it imports matplotlib (half a
    second) at low priority while the runs keep both cores busy, so the import is off the
    study's critical path; then it draws the sweep while the main process runs the three NEDCs."""
    os.nice(10)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot  # noqa: F401
    curves = inbox.recv()
    if curves is None:
        return
    # the heaviest figure here, the two others in a fork of this process (matplotlib imported)
    second = os.fork()
    if second == 0:
        code = 0
        try:
            missions_figure(curves)
            nedc = inbox.recv()
            if nedc:
                draw_third_nedc(nedc)
        except BaseException:
            import traceback
            traceback.print_exc()
            code = 1
        os._exit(code)
    consumption_figure(curves)
    _, status = os.waitpid(second, 0)
    if status != 0:
        sys.exit(f"study: drawing the missions' or the three NEDCs' figure failed (status {status})")

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scheduler", help="address of a Dask scheduler (default: worker processes on this machine)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", default=str(OUT), help="folder for the table and the plots")
    ap.add_argument("--cache", default=str(CACHE), help="folder of cached runs")
    ap.add_argument("--no-nedc-plot", action="store_true", help="skip the three-NEDC runs of configurations 3 and 5")
    # With the thesis' 850 V bus the TMK0175-100 loses its torque at 4018 rpm, so 100 km/h needs
    # tau_T below 5.0, while the 25 % hill start needs more than 4.66: a fine step is needed.
    ap.add_argument("--ratios", default="2.5:7:0.1", help="first:last:step of tau_T")
    a = ap.parse_args(argv)
    configure(a.out, a.cache)
    import multiprocessing
    inbox, drawing_inbox = multiprocessing.Pipe(duplex=False)
    drawing = multiprocessing.get_context("fork").Process(target=drawer, args=(inbox,), daemon=True)
    drawing.start()
    lo, hi, step = (float(x) for x in a.ratios.split(":"))
    ratios = [round(lo + k * step, 6) for k in range(int(round((hi - lo) / step)) + 1)]
    OUT.mkdir(parents=True, exist_ok=True)
    tasks = list(runs(ratios))
    results = runs_on_dask.compute(tasks, FMU, CACHE, a.scheduler, a.workers)
    rows, curves = analyse(results, ratios)
    fields = ["configuration", "allowed", "ratio_no_regen", "wh_km_no_regen", "ratio_regen", "wh_km_regen",
              "t0_60_s", "max_speed_kmh", "max_temp_em1_degC", "max_temp_em2_degC"]
    with open(OUT / "study.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    lines = ["| " + " | ".join(fields) + " |", "|" + "---|" * len(fields)]
    lines += ["| " + " | ".join(str(r.get(k, "")) for k in fields) + " |" for r in rows]
    (OUT / "study.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    drawing_inbox.send(curves)
    drawing_inbox.send(third_nedc(rows) if not a.no_nedc_plot else None)
    drawing.join()
    if drawing.exitcode != 0:
        sys.exit(f"study: drawing the figures failed (exit code {drawing.exitcode})")
    print(f"study: wrote {OUT}/study.md, study.csv and the plots")

if __name__ == "__main__":
    main()
