"""The composite electric cars (build/ssp/ElectricCar<k>.ssp) against the monolithic ElectricVehicle
FMU on the NEDC: consumption, motor temperatures, trace errors and the composite's energy books,
per engine and communication step. The tests (tests/python/test_composite.py) use these functions;
run as a script it writes the README's table:

    python scripts/composite.py [--steps 0.1 0.01 0.001] [--configurations 1 4] [--stop 1100]
"""
import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).parent))
import ssp  # noqa: E402

# What each configuration of Table 2.6.1 puts at EM1 and EM2 (ElectricVehicle's MotorChoice
# items) and its torque split; the system files are generated from the same table in Rust.
CONFIGURATIONS = {
    1: ("TMK0175_100", "none", 1), 2: ("TMK0175_050", "TMK0175_100", 1), 3: ("TMK0175_100", "TMK0175_050", 1),
    4: ("TMK0175_100", "TMK0175_100", 1), 5: ("TMK0175_100", "TMK0175_050", 2), 6: ("TMK0175_100", "TMK0175_100", 2),
}
CHOICE = {"none": 0, "TMK0175_050": 1, "TMK0175_100": 2}
RATIO = 4.5
NEDC = 1180.0


def system(k):
    path = ROOT / "build" / "ssp" / f"ElectricCar{k}.ssp"
    if not path.exists():
        raise SystemExit(f"{path} is missing: scripts/package.sh builds it")
    return path


def monolithic(k, stop=NEDC):
    """The ElectricVehicle FMU in the configuration, on its Battery pack (dcBus = battery), as the
    composite: final values by the composite's names."""
    from fmpy import simulate_fmu
    em1, em2, strategy = CONFIGURATIONS[k]
    start = {"EM1": CHOICE[em1], "EM2": CHOICE[em2], "strategy": strategy, "transmissionRatio": RATIO, "dcBus": 2}
    names = ["consumption", "traceErrorMax", "traceErrorRms", "energyBus", "EM1.temperature", "EM2.temperature",
             "battery.SOC", "battery.voltage", "distance"]
    r = simulate_fmu(str(ROOT / "build" / "ElectricVehicle.fmu"), stop_time=stop, output_interval=stop / 100,
                     start_values=start, output=names)
    last = r[-1]
    out = {f"chassis.{n}": float(last[n]) for n in ["consumption", "traceErrorMax", "traceErrorRms", "energyBus",
                                                    "distance"]}
    out.update({"EM1.temperature": float(last["EM1.temperature"]), "EM2.temperature": float(last["EM2.temperature"]),
                "battery.SOC": float(last["battery.SOC"]), "battery.voltage": float(last["battery.voltage"])})
    return out


COMPOSITE = ["chassis.consumption", "chassis.traceErrorMax", "chassis.traceErrorRms", "chassis.energyBus",
             "chassis.distance", "chassis.energyBattery", "EM1.temperature", "EM1.energyElectric",
             "battery.SOC", "battery.voltage", "battery.energyTerminal"]


def composite(k, step, stop=NEDC, path=None):
    """The system file run by libcosim at communication step `step`: final values, and the
    seconds it took."""
    names = COMPOSITE + (["EM2.temperature", "EM2.energyElectric"] if CONFIGURATIONS[k][1] != "none" else [])
    t0 = time.perf_counter()
    _, s = ssp.run_libcosim(path or system(k), step, stop, names, every=stop)
    elapsed = time.perf_counter() - t0
    return {n: v[-1] for n, v in s.items()}, elapsed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=float, nargs="*", default=[0.1, 0.01, 0.001])
    ap.add_argument("--configurations", type=int, nargs="*", default=[1, 4])
    ap.add_argument("--stop", type=float, default=NEDC, help="end of the run, s (1100: below the voltage limit)")
    a = ap.parse_args()
    print("| configuration | step | consumption, composite | monolithic | difference | EM1 final, composite "
          "| monolithic | trace error max, composite | monolithic | pack terminal vs asked | libcosim time |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for k in a.configurations:
        m = monolithic(k, a.stop)
        for h in a.steps:
            c, el = composite(k, h, a.stop)
            cc, mc = c["chassis.consumption"] / 3.6, m["chassis.consumption"] / 3.6
            books = (c["battery.energyTerminal"] - c["chassis.energyBattery"]) / c["chassis.energyBattery"]
            print(f"| {k} | {h * 1e3:g} ms | {cc:.2f} Wh/km | {mc:.2f} Wh/km | {(cc - mc) / mc * 100:+.2f} % "
                  f"| {c['EM1.temperature'] - 273.15:.2f} degC | {m['EM1.temperature'] - 273.15:.2f} degC "
                  f"| {c['chassis.traceErrorMax'] * 3.6:.2f} km/h | {m['chassis.traceErrorMax'] * 3.6:.2f} km/h "
                  f"| {books * 100:+.3f} % | {el:.1f} s |", flush=True)


if __name__ == "__main__":
    main()
