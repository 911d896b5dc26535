"""The composite cars of build/ssp/ against the monolithic FMUs on the NEDC, per engine and
communication step: the electric car (ElectricCar<k>.ssp against the ElectricVehicle: consumption,
motor temperatures, trace errors, the composite's energy books) and the hybrid (HybridCar<k>.ssp
against the HybridVehicle: fuel, SOC, engine starts, the chassis' books). The tests
(tests/python/test_composite.py) use these functions; run as a script it writes the README's tables:

    python scripts/composite.py [--steps 0.1 0.01 0.001] [--configurations 1 4] [--stop 1100]
    python scripts/composite.py --hybrid [--strategies 3 4] [--steps 0.1 0.01 0.001]
"""
import argparse
import sys
import time
from pathlib import Path

from .paths import ROOT
from . import ssp
from .errors import UserError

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
        raise UserError(f"{path} is missing: scripts/package.sh builds it")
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


ENGINES = {"libcosim": ssp.run_libcosim, "ecos": ssp.run_ecos, "fmpy": ssp.run_fmpy}


def composite(k, step, stop=NEDC, path=None, engine="libcosim"):
    """The system file run by `engine` at communication step `step`: final values, and the
    seconds it took."""
    names = COMPOSITE + (["EM2.temperature", "EM2.energyElectric"] if CONFIGURATIONS[k][1] != "none" else [])
    t0 = time.perf_counter()
    _, s = ENGINES[engine](path or system(k), step, stop, names, every=stop)
    elapsed = time.perf_counter() - t0
    return {n: v[-1] for n, v in s.items()}, elapsed


# The hybrid: the HybridVehicle's EM choices by the Motor FMU's motorType items.
HYBRID_EM = {"TMK0175_050": 1, "TMK0175_100": 2}


def hybrid_system(strategy, motor="TMK0175_050"):
    suffix = "" if motor == "TMK0175_050" else "-" + motor.replace("_", "-")
    path = ROOT / "build" / "ssp" / f"HybridCar{strategy}{suffix}.ssp"
    if not path.exists():
        raise UserError(f"{path} is missing: scripts/package.sh builds it")
    return path


def hybrid_monolithic(strategy, motor="TMK0175_050", stop=NEDC):
    """The HybridVehicle FMU with the strategy and belt motor: final values by the composite's names."""
    from fmpy import simulate_fmu
    names = {"engine.fuelMass": "engine.fuelMass", "engine.fuelEnergy": "engine.fuelEnergy",
             "fuelCorrected": "fuelCorrected",
             "battery.SOC": "battery.SOC", "EM.temperature": "EM.temperature", "chassis.distance": "distance",
             "chassis.traceErrorMax": "traceErrorMax", "battery.energyChemical": "battery.energyChemical",
             "engine.restarts": "engine.restarts"}
    r = simulate_fmu(str(ROOT / "build" / "HybridVehicle.fmu"), stop_time=stop, output_interval=stop / 100,
                     start_values={"strategy": strategy, "EM": HYBRID_EM[motor]}, output=list(names.values()))
    return {ours: float(r[-1][theirs]) for ours, theirs in names.items()}


HYBRID = ["engine.fuelMass", "engine.fuelEnergy", "engine.positiveEnergy", "battery.SOC", "EM.temperature", "chassis.distance",
          "chassis.traceErrorMax", "battery.energyChemical", "chassis.energyEngineShaft",
          "chassis.shaftBalanceResidual"]


def hybrid_composite(strategy, step, engine="fmpy", motor="TMK0175_050", stop=NEDC):
    """A hybrid system file run by `engine` at communication step `step`: final values (fmpy adds
    the engine's restarts) with the charge-corrected fuel as the HybridVehicle computes it, and
    the seconds it took."""
    run = ENGINES[engine]
    names = HYBRID + (["engine.restarts"] if engine == "fmpy" else [])
    t0 = time.perf_counter()
    _, s = run(hybrid_system(strategy, motor), step, stop, names, every=stop)
    c = {n: float(v[-1]) for n, v in s.items()}
    # plus the pack's net chemical energy at the run's mean engine efficiency (fuelCorrected)
    lhv = c["engine.fuelEnergy"] / c["engine.fuelMass"]
    efficiency = c["engine.positiveEnergy"] / c["engine.fuelEnergy"]
    c["fuelCorrected"] = c["engine.fuelMass"] + c["battery.energyChemical"] / (efficiency * lhv)
    return c, time.perf_counter() - t0


def hybrid_table(strategies, steps, stop, engines=("fmpy",)):
    print("| strategy | belt motor | engine | step | fuel, composite | monolithic | difference | charge-corrected "
          "| SOC, composite | monolithic | engine starts | chassis books | time |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    runs = [(st, "TMK0175_050", e) for st in strategies for e in engines] + [(4, "TMK0175_100", "libcosim")]
    for st, motor, engine in runs:
        m = hybrid_monolithic(st, motor, stop)
        for h in steps:
            c, el = hybrid_composite(st, h, engine, motor, stop)
            fuel, mono = c["engine.fuelMass"] * 1e3, m["engine.fuelMass"] * 1e3
            starts = f"{c['engine.restarts']:.0f} / {m['engine.restarts']:.0f}" if "engine.restarts" in c \
                else f"- / {m['engine.restarts']:.0f}"
            books = c["chassis.shaftBalanceResidual"] / c["chassis.energyEngineShaft"]
            print(f"| {st} | {motor.replace('_', '-')} | {engine} | {h * 1e3:g} ms | {fuel:.2f} g | {mono:.2f} g "
                  f"| {(fuel - mono) / mono * 100:+.2f} % | {(c['fuelCorrected'] / m['fuelCorrected'] - 1) * 100:+.2f} % "
                  f"| {c['battery.SOC']:.4f} | {m['battery.SOC']:.4f} "
                  f"| {starts} | {books:.1e} | {el:.1f} s |", flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=float, nargs="*", default=[0.1, 0.01, 0.001])
    ap.add_argument("--configurations", type=int, nargs="*", default=[1, 4])
    ap.add_argument("--stop", type=float, default=NEDC, help="end of the run, s (1100: below the voltage limit)")
    ap.add_argument("--hybrid", action="store_true", help="the hybrid's systems instead of the electric car's")
    ap.add_argument("--strategies", type=int, nargs="*", default=[3, 4])
    ap.add_argument("--engines", nargs="*", default=["fmpy"], choices=sorted(ENGINES),
                    help="the engines that run the hybrid's systems with the TMK0175-050 (the TMK0175-100's run in libcosim)")
    a = ap.parse_args(argv)
    if a.hybrid:
        return hybrid_table(a.strategies, a.steps, a.stop, a.engines)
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
