"""The car FMUs through their C API (fmpy's FMU2Slave) against NREL's FASTSim 3, side by side in one
process, on FTP-75 and NEDC: the ElectricVehicle against FASTSim's demo BEV, the HybridVehicle
(each of its five strategies at its default step) against its demo HEV; median wall-clock of
repeated runs, each of ours against FASTSim timed just before and just after it.

    .venv/bin/python scripts/bench_vehicle.py [--runs 9]
"""
import argparse
import csv
import platform
import statistics
import time
from pathlib import Path

from .fmu import Slave

from .paths import ROOT
# item of the 'cycle' enumeration, file in data/cycles
CYCLES = {"FTP75": "ftp75.csv", "NEDC": "nedc.csv"}
# their durations, s: a doStep per second makes as many calls
DURATION = {"FTP75": 1874.0, "NEDC": 1180.0}

def ours(fmu, cycle, internal_step, h, runs, output="consumption", scale=1 / 3.6, extra=None, in_use=None):
    """Median wall-clock of `runs` runs, the output's last value times `scale`, and the value of
    `in_use` (a variable the FMU reports, such as the internal step it chose) when named."""
    duration = DURATION[cycle]
    times, wh, used = [], None, None
    for _ in range(runs):
        s = Slave(fmu, instance_name="bench")
        s.initialize(dict({"cycle": cycle, "internalStep": internal_step}, **(extra or {})))
        step = duration if h is None else h
        n = int(round(duration / step))
        do_step = s.slave.doStep  # the bare fmpy call in the timed loop, as before
        t0 = time.perf_counter()
        for k in range(n):
            do_step(k * step, step)
        times.append(time.perf_counter() - t0)
        wh = s.get(output) * scale
        used = s.get(in_use) if in_use else None
        s.terminate()
        s.free()
    if in_use:
        return statistics.median(times), wh, used
    return statistics.median(times), wh

def host_alone(fmu, cycle, runs):
    """What fmpy itself costs a doStep per second: as many calls through the same FMU2Slave
    wrapper as the cycle has seconds, of a call that does nothing (fmi2SetReal of no values), so
    the part of a "doStep per second" row that is the host's, not the model's, is seen in the
    same run."""
    import ctypes
    n = int(DURATION[cycle])
    s = Slave(fmu, instance_name="bench")
    s.initialize({"cycle": cycle})
    f, c = s.slave.fmi2SetReal, s.slave.component
    vr, values = (ctypes.c_uint * 0)(), (ctypes.c_double * 0)()
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        for _ in range(n):
            f(c, vr, 0, values)
        times.append(time.perf_counter() - t0)
    s.terminate()
    s.free()
    return statistics.median(times), n

class Bracket:
    """FASTSim timed before and after each of our rows: this machine's speed moves within seconds,
    so each ratio is taken against the mean of the two FASTSim medians around it."""

    def __init__(self, time_it):
        self.time_it = time_it
        self.last = time_it()
        self.all = [self.last]

    def around(self):
        before, self.last = self.last, self.time_it()
        self.all.append(self.last)
        return 0.5 * (before + self.last)

    def __str__(self):
        return (f"{statistics.median(self.all) * 1e3:.1f} ms (median of {len(self.all)}, "
                f"{min(self.all) * 1e3:.1f} to {max(self.all) * 1e3:.1f})")

def fastsim_cycle(fsim, name):
    rows = list(csv.DictReader(open(ROOT / "data" / "cycles" / CYCLES[name])))
    t = [float(r["time_s"]) for r in rows]
    v = [float(r["speed_kmh"]) / 3.6 for r in rows]
    base = fsim.Cycle.from_resource("udds.csv").to_dict()
    n = len(t)
    return fsim.Cycle.from_dict(dict(base, time_seconds=t, speed_meters_per_second=v, dist_meters=[0.0] * n,
                                     grade=[0.0] * n, elev_meters=[base["init_elev_meters"]] * n,
                                     pwr_max_chrg_watts=[0.0] * n, temp_amb_air_kelvin=[295.15] * n,
                                     pwr_solar_load_watts=[0.0] * n))

def theirs(cycle, runs, vehicle="2022_Renault_Zoe_ZE50_R135.yaml"):
    import fastsim as fsim
    veh = fsim.Vehicle.from_resource(vehicle)
    cyc = fastsim_cycle(fsim, cycle)
    times = []
    for _ in range(runs):
        sd = fsim.SimDrive(veh, cyc)
        t0 = time.perf_counter()
        sd.run()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--runs", type=int, default=9)
    a = ap.parse_args(argv)
    fmu = str(ROOT / "build" / "ElectricVehicle.fmu")
    print(f"machine: {platform.processor() or platform.machine()}, {platform.system()} {platform.release()}, "
          f"Python {platform.python_version()}; median of {a.runs} runs")
    print("| cycle | model | steps | time | vs FASTSim | Wh/km |")
    print("|---|---|---|---|---|---|")
    for cycle in CYCLES:
        fastsim = Bracket(lambda: theirs(cycle, a.runs))
        rows = []
        # internalStep 0: the step chosen from the dynamics, 0.1 s for configuration 1; 20 ms was
        # the default before the step was chosen from the dynamics
        for dt in (0.0, 0.02):
            step = "the default (automatic, 100 ms)" if dt == 0.0 else f"{dt * 1e3:.0f} ms"
            for h, label in ((1.0, "doStep per second"), (None, "one doStep")):
                el, wh = ours(fmu, cycle, dt, h, a.runs)
                ref = fastsim.around()
                rows.append(f"| {cycle} | ElectricVehicle, internal step {step} | {label} | {el * 1e3:.1f} ms | "
                            f"{ref / el:.2f}x {'faster' if ref > el else 'slower'} | {wh:.3f} |")
        host, n = host_alone(fmu, cycle, a.runs)
        print(f"| {cycle} | FASTSim 3.1 demo BEV (Renault Zoe), quasi-static 1 s | - | {fastsim} | 1.0 | - |")
        print("\n".join(rows))
        print(f"| {cycle} | fmpy alone: {n} calls that do nothing (fmi2SetReal of no values), the host's "
              f"share of a doStep per second | - | {host * 1e3:.1f} ms | - | - |")
    hybrid = str(ROOT / "build" / "HybridVehicle.fmu")
    print()
    print("| cycle | model | steps | time | vs FASTSim | l/100 km |")
    print("|---|---|---|---|---|---|")
    for cycle in CYCLES:
        try:
            fastsim = Bracket(lambda: theirs(cycle, a.runs, "2016_TOYOTA_Prius_Two.yaml"))
        except RuntimeError as e:
            # FASTSim 3.1's Prius stops short of the NEDC's 120 km/h ("failed to meet speed trace").
            why = "failed to meet speed trace" if "failed to meet speed trace" in str(e) else str(e).splitlines()[0][:60]
            print(f"| {cycle} | FASTSim 3.1 demo HEV (2016 Toyota Prius Two) | - | fails: {why} | - | - |")
            continue
        rows = []
        # internalStep 0: each strategy's own step
        for strategy, label_st in STRATEGIES.items():
            for h, label in ((1.0, "doStep per second"), (None, "one doStep")):
                el, litres, used = ours(hybrid, cycle, 0.0, h, a.runs, "fuelConsumption", 1e8, {"strategy": strategy},
                                        "internalStepInUse")
                ref = fastsim.around()
                rows.append(f"| {cycle} | HybridVehicle, {label_st}, its default steps, cruising {used * 1e3:.0f} ms | "
                            f"{label} | {el * 1e3:.1f} ms | {ref / el:.2f}x {'faster' if ref > el else 'slower'} | "
                            f"{litres:.2f} |")
        host, n = host_alone(hybrid, cycle, a.runs)
        print(f"| {cycle} | FASTSim 3.1 demo HEV (2016 Toyota Prius Two), quasi-static 1 s | - | {fastsim} | 1.0 | - |")
        print("\n".join(rows))
        print(f"| {cycle} | fmpy alone, as above | - | {host * 1e3:.1f} ms | - | - |")

# strategy: its name (its default internal step is the FMU's internalStepInUse)
STRATEGIES = {1: "1 pure ICE", 2: "2 start&stop", 3: "3 full hybrid", 4: "4 simple hybrid",
              5: "5 full hybrid, no regen."}

if __name__ == "__main__":
    main()
