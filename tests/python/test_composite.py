"""The composite cars: the SSP system files the packager writes (build/ssp/), run by libcosim, Ecos
and fmpy, against the monolithic ElectricVehicle and HybridVehicle FMUs on the same packs, and
with a component swapped."""
import os
import zipfile

import numpy as np
import pytest
from lxml import etree

from powertrain_tools import composite, ssp

# The first 1100 s of the NEDC, for the swaps: the motors stay below their voltage limit there.
BELOW_THE_LIMIT = 1100.0


def schema(name):
    import fmpy.ssp
    return etree.XMLSchema(etree.parse(os.path.join(os.path.dirname(fmpy.ssp.__file__), "schema", name)))


def test_every_system_file_is_valid_against_the_ssp_schemas_and_ships_the_packaged_fmus(root):
    ssd_schema, ssv_schema = schema("SystemStructureDescription.xsd"), schema("SystemStructureParameterValues.xsd")
    files = sorted((root / "build" / "ssp").glob("*.ssp"))
    hybrids = [f"HybridCar{k}.ssp" for k in range(1, 6)]
    hybrids.insert(3, "HybridCar4-TMK0175-100.ssp")  # "-" sorts before "."
    assert [f.name for f in files] == [f"ElectricCar{k}.ssp" for k in range(1, 7)] + hybrids
    for f in files:
        with zipfile.ZipFile(f) as z:
            ssd = etree.fromstring(z.read("SystemStructure.ssd"))
            assert ssd_schema.validate(ssd), (f.name, ssd_schema.error_log)
            ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
            for binding in ssd.iterfind(".//ssd:ParameterBinding", ns):
                ssv = etree.fromstring(z.read(binding.get("source")))
                assert ssv_schema.validate(ssv), (f.name, binding.get("source"), ssv_schema.error_log)
            for comp in ssd.iterfind(".//ssd:Component", ns):
                packed = z.read(comp.get("source"))
                assert packed == (root / "build" / os.path.basename(comp.get("source"))).read_bytes()


SYSTEMS = [f"ElectricCar{k}" for k in range(1, 7)] + [f"HybridCar{k}" for k in range(1, 6)] + ["HybridCar4-TMK0175-100"]


@pytest.mark.parametrize("name", SYSTEMS)
def test_every_system_file_runs_in_libcosim_and_ecos_with_every_parameter_applied(root, name):
    """Both engines load each system file we ship, read back every parameter of its SSV files as
    it was set (a strategy and a motor by their Integer twins, strategyNumber and motorTypeNumber,
    since neither engine sets an Enumeration; Ecos the sets named "default"), and give the same
    car to 1e-9 over 30 s at 10 ms (measured: 3e-15)."""
    path = root / "build" / "ssp" / f"{name}.ssp"
    # States and integrals: an algebraic output such as the pack's voltage is read by Ecos after
    # it has passed the step's values on (the current of the next step already set), by libcosim's
    # observer before, so samples of it differ by what one exchange moves.
    names = ["chassis.distance", "chassis.speed", "battery.SOC", "battery.energyChemical"]
    pl, pe = {}, {}
    tl, lc = ssp.run_libcosim(path, 0.01, 30.0, names, parameters=pl)
    te, ec = ssp.run_ecos(path, 0.01, 30.0, names, parameters=pe)
    assert tl == te
    expected = {}
    for comp, ps in ssp.parameter_sets(path).items():
        for pname, kind, text in ps:
            expected[f"{comp}.{pname}"] = {"Real": float, "Integer": int, "Boolean": lambda t: t == "true"}[kind](text)
    assert len(expected) >= 8
    assert pl == expected and pe == expected
    assert not any(t == "Enumeration" for ps in ssp.parameter_sets(path).values() for _, t, _ in ps)
    for n in names:
        a, b = np.array(lc[n]), np.array(ec[n])
        assert np.abs(a - b).max() <= 1e-9 * max(np.abs(a).max(), 1.0), n
    assert lc["chassis.distance"][-1] > 40.0, "the car drove"


def test_the_twins_choose_what_the_enumerations_choose():
    """HybridCar1 (pure ICE, strategyNumber 1) and HybridCar3 (full hybrid, 3) differ where the
    strategies do (the full hybrid launches on the motor: less fuel in the first 30 s), and the
    FMU's enumeration reads what its twin set."""
    from powertrain_tools.fmu import Slave
    fuel = lambda k: ssp.run_ecos(composite.hybrid_system(k), 0.01, 30.0, ["engine.fuelMass"])[1]["engine.fuelMass"][-1]  # noqa: E731
    pure, full = fuel(1), fuel(3)
    assert pure > 1e-3 and full < 0.5 * pure, (pure, full)
    s = Slave(ssp_fmu("HybridChassis"))
    s.initialize({"strategyNumber": 3})
    assert s.get_any(["strategy"]) == [3.0]
    s.free()


def ssp_fmu(name):
    from conftest import fmu_path
    return fmu_path(name)


@pytest.mark.parametrize("configuration", range(1, 7))
def test_composite_gives_the_monolithic_answer_over_the_nedc(configuration):
    """10 ms in libcosim against the ElectricVehicle on the same pack (measured, the six
    configurations: consumption within 0.1 %, motor temperatures 0.9 K, trace errors 1.1 %, SOC
    1e-4 apart), the top of the EUDC included, where the motors are voltage-limited and balance
    their draw against the pack."""
    m = composite.monolithic(configuration)
    c, _ = composite.composite(configuration, 0.01)
    rel = lambda n: abs(c[n] - m[n]) / abs(m[n])  # noqa: E731
    assert rel("chassis.consumption") < 0.01, (c, m)
    for motor in ["EM1", "EM2"] if configuration == 4 else ["EM1"]:
        assert abs(c[f"{motor}.temperature"] - m[f"{motor}.temperature"]) < 2.0, (c, m)
    assert rel("chassis.traceErrorMax") < 0.02 and rel("chassis.traceErrorRms") < 0.02, (c, m)
    assert abs(c["battery.SOC"] - m["battery.SOC"]) < 1e-3, (c, m)
    # The books: the chassis' bus energy is the motors' draw as it saw it, each motor's power
    # held over a communication step, so it trails the motors' own integrals by a step (measured
    # 8e-5); the pack delivered what the chassis asked of it (current times the voltage it saw)
    # up to the voltage moving within a step (measured 8e-5).
    motors = c["EM1.energyElectric"] + c.get("EM2.energyElectric", 0.0)
    assert abs(c["chassis.energyBus"] - motors) < 1e-3 * motors, (c["chassis.energyBus"], motors)
    assert abs(c["battery.energyTerminal"] - c["chassis.energyBattery"]) < 1e-3 * c["chassis.energyBattery"]


def test_fmpy_runs_our_system_files_as_libcosim_does():
    """fmpy 0.3.32's simulate_ssp wires an input connector without a connection to the source of
    the input before it (its get_connections keeps the last match); our files declare only
    connected connectors, and then both engines agree to 1e-6 at the same step and order."""
    names = ["battery.voltage", "EM1.electricPower", "EM1.torque", "chassis.EM1.speed"]
    system = composite.system(1)
    tf, f = ssp.run_fmpy(system, 0.01, 300.0, names)
    tl, lc = ssp.run_libcosim(system, 0.01, 300.0, names)
    assert np.allclose(tf, tl, atol=1e-9)
    for n in names:
        a, b = np.array(f[n]), np.array(lc[n])
        scale = max(np.abs(b).max(), 1.0)
        assert np.abs(a - b).max() < 1e-6 * scale, n
    assert np.abs(np.array(f["EM1.electricPower"])).max() > 1e3, "the car drives"


def test_another_battery_in_the_car_changes_soc_and_voltage_as_physics_says(root, tmp_path):
    """The Battery component replaced by a separately packed battery FMU with another cell (3.3 V,
    2.3 Ah, 10 mOhm, LFP-like) and pack (104s16p); the chassis' voltage scale keeps the motors'
    nominal 850 V. The car asks the same energy; the pack with the lower voltage gives more
    charge for it, and its SOC falls by that charge over its own capacity."""
    other = tmp_path / "LfpBattery.fmu"
    other.write_bytes((root / "build" / "Battery.fmu").read_bytes())
    cell = {"cell.E0": 3.366, "cell.K": 0.0076, "cell.Q": 2.3 * 3600, "cell.A": 0.26422, "cell.B": 26.5487 / 3600,
            "cell.R": 0.01, "pack.nSeries": 104, "pack.nParallel": 16, "SOC0": 0.8}
    chassis = {"battery.voltageScale": 850.0 / (104 * 3.3), "battery.resistance": 104 * 0.01 / 16}
    swapped = ssp.rewrite(composite.system(1), tmp_path / "ElectricCar1-lfp.ssp", fmus={"battery": other},
                          parameters={"battery": cell, "chassis": chassis})
    names = ["chassis.energyBus", "battery.energyTerminal", "battery.chargeDrawn", "battery.SOC", "battery.voltage",
             "battery.openCircuitVoltage"]
    _, a = ssp.run_libcosim(composite.system(1), 0.01, BELOW_THE_LIMIT, names, every=10.0)
    _, b = ssp.run_libcosim(swapped, 0.01, BELOW_THE_LIMIT, names, every=10.0)
    ocv_a, ocv_b = np.mean(a["battery.openCircuitVoltage"]), np.mean(b["battery.openCircuitVoltage"])
    a, b = {n: v[-1] for n, v in a.items()}, {n: v[-1] for n, v in b.items()}
    # the same car: the same energy asked (the motors see nearly the same voltage)
    assert abs(b["chassis.energyBus"] - a["chassis.energyBus"]) < 0.005 * a["chassis.energyBus"], (a, b)
    # the LFP pack: 104 cells of about 3.3 V, against 96 of about 4 V
    assert 3.2 < b["battery.voltage"] / 104 < 3.45 and 3.6 < a["battery.voltage"] / 96 < 4.2, (a, b)
    # the same energy at a lower voltage is more charge (measured 7.5 % more), but less than the
    # packs' mean open-circuit voltages alone say (9.8 %): under load the default pack, whose
    # resistance is the higher, gives its charge at a lower terminal voltage
    ratio = b["battery.chargeDrawn"] / a["battery.chargeDrawn"]
    assert 1.02 < ratio < ocv_a / ocv_b, (ratio, ocv_a / ocv_b)
    # and its SOC falls by that charge over its pack's capacity
    assert abs((0.8 - b["battery.SOC"]) - b["battery.chargeDrawn"] / (16 * 2.3 * 3600)) < 1e-9


def test_the_map_based_motor_in_place_of_the_analytic_one(tmp_path):
    """EM1 as the Motor FMU's map variant (thesis 3.5; an Enumeration parameter, so fmpy runs it):
    the car follows the cycle as with the analytic motor and draws 2.2 % more over 400 s of the
    NEDC: the map is the motor's efficiency at its thermal steady state of each point (hot
    copper), the analytic motor on this cycle runs at 20 to 60 degC; 5 % bounds it."""
    swapped = ssp.rewrite(composite.system(1), tmp_path / "ElectricCar1-map.ssp",
                          parameters={"EM1": {"modelType": "map"}})
    names = ["EM1.electricPower", "EM1.torque", "chassis.EM1.speed"]
    _, analytic = ssp.run_fmpy(composite.system(1), 0.01, 400.0, names, every=0.01)
    _, mapped = ssp.run_fmpy(swapped, 0.01, 400.0, names, every=0.01)
    e_a, e_m = (0.01 * np.sum(np.array(r["EM1.electricPower"])) for r in (analytic, mapped))
    assert 0.0 < e_m - e_a < 0.05 * abs(e_a), (e_a, e_m)
    speed_a, speed_m = np.array(analytic["chassis.EM1.speed"]), np.array(mapped["chassis.EM1.speed"])
    assert np.abs(speed_a - speed_m).max() < 0.02 * speed_a.max()
    assert not np.array_equal(np.array(analytic["EM1.electricPower"]), np.array(mapped["EM1.electricPower"]))


@pytest.mark.parametrize("engine", ["fmpy", "libcosim", "ecos"])
@pytest.mark.parametrize("strategy", [3, 4])
def test_the_composite_hybrid_gives_the_monolithic_fuel_over_the_nedc(strategy, engine):
    """The full and the simple hybrid at 10 ms in each engine (the belt motor, the TMK0175-050,
    chosen by motorTypeNumber) against the HybridVehicle: the chassis decides at the
    communication point and drives with what the machines give for it, so the fuel is within
    1 % and the charge-corrected fuel within 0.5 % (measured: +0.09 % and +0.17 %, simple hybrid
    -0.02 %, the same digits as the Rust test in one process). The SOC within 0.002, the engine's
    starts within one (the full hybrid's within three: its count is not a converged number, the
    monolithic car's own runs give 31 at 1 to 5 ms and 34 at 0.5 ms), the distance, the trace,
    and the chassis' books closed to rounding."""
    m = composite.hybrid_monolithic(strategy)
    c, _ = composite.hybrid_composite(strategy, 0.01, engine)
    assert abs(c["fuelCorrected"] / m["fuelCorrected"] - 1.0) < 0.005, (c, m)
    assert abs(c["engine.fuelMass"] / m["engine.fuelMass"] - 1.0) < 0.01, (c, m)
    assert abs(c["battery.SOC"] - m["battery.SOC"]) < 0.002, (c, m)
    assert abs(c["chassis.distance"] / m["chassis.distance"] - 1.0) < 1e-3, (c, m)
    if "engine.restarts" in c:  # fmpy's runs read the Integer too
        assert abs(c["engine.restarts"] - m["engine.restarts"]) <= (3 if strategy == 3 else 1), (c, m)
    assert c["chassis.traceErrorMax"] < 1.5 * m["chassis.traceErrorMax"], (c, m)
    assert abs(c["chassis.shaftBalanceResidual"]) < 1e-9 * c["chassis.energyEngineShaft"], c


def test_the_hybrid_runs_in_libcosim_as_in_fmpy_and_as_the_monolithic_car():
    """The simple hybrid with the Motor FMU's default motor (TMK0175-100: no Enumeration
    parameter) in libcosim: the same values as fmpy at the same step (300 s, the connectors), and
    over the NEDC at 10 ms the HybridVehicle's with the same motor: fuel within 1 %, charge-corrected
    fuel within 0.5 % (measured -0.05 % and -0.04 %)."""
    system = composite.hybrid_system(4, "TMK0175_100")
    names = ["engine.fuelMass", "battery.SOC", "EM.torque", "chassis.engine.throttle", "engine.torque"]
    # A binary-fraction step: fmpy adds the step to a float time (at 10 ms it reads 58.91999999999685
    # for 58.92), libcosim counts nanoseconds; the driver reads the cycle at the step's time, and
    # the hybrid's discrete decisions (here the throttle saturating at 58.92 s) turn 3e-12 s into
    # a different step. At 2^-7 s both times are exact.
    step = 1.0 / 128.0
    tf, f = ssp.run_fmpy(system, step, 300.0, names)
    tl, lc = ssp.run_libcosim(system, step, 300.0, names)
    assert np.allclose(tf, tl, atol=1e-9)
    for n in names:
        a, b = np.array(f[n]), np.array(lc[n])
        scale = max(np.abs(b).max(), 1.0)
        assert np.abs(a - b).max() < 1e-6 * scale, n
    assert np.array(lc["engine.fuelMass"])[-1] > 0.02, "the engine ran (32 g in 300 s)"
    m = composite.hybrid_monolithic(4, "TMK0175_100")
    c, _ = composite.hybrid_composite(4, 0.01, "libcosim", "TMK0175_100")
    assert abs(c["fuelCorrected"] / m["fuelCorrected"] - 1.0) < 0.005, (c, m)
    assert abs(c["engine.fuelMass"] / m["engine.fuelMass"] - 1.0) < 0.01, (c, m)
    assert abs(c["battery.SOC"] - m["battery.SOC"]) < 0.01, (c, m)


def test_another_teams_battery_in_the_car_in_libcosim_and_ecos(root, tmp_path):
    """A battery made the way another team would make one (PythonFMU 0.7.0, its own equations: a
    constant open-circuit voltage E with no resistance and a charge counter; our connector
    names, units and signs; none of our parameters) in ElectricCar1 in place of ours, over the
    whole NEDC in both engines. By hand: the pack's voltage is E throughout, so the charge it
    gave is the energy the chassis drew from it over E, and SOC_end = SOC0 - energyBattery /
    (E Q); both integrate the same current held over the same steps, so the only error is
    rounding (measured 6e-14 and 1e-12 of the SOC change)."""
    import subprocess
    import sys
    script = root / "tests" / "python" / "other_team" / "battery.py"
    pythonfmu = os.path.join(os.path.dirname(sys.executable), "pythonfmu")
    subprocess.run([pythonfmu, "build", "-f", str(script), "-d", str(tmp_path)], check=True, capture_output=True)
    fmu = tmp_path / "OtherTeamBattery.fmu"
    e, q, soc0 = 345.6, 33.5 * 3600, 0.8
    system = ssp.rewrite(root / "build" / "ssp" / "ElectricCar1.ssp", tmp_path / "ElectricCar1-other.ssp",
                         fmus={"battery": fmu},
                         parameters={"battery": {"E": e, "R": 0.0, "Q": q, "SOC0": soc0},
                                     "chassis": {"battery.resistance": 0.0}},
                         drop=("battery",))
    names = ["battery.SOC", "battery.voltage", "chassis.energyBattery", "chassis.distance"]
    for run in (ssp.run_libcosim, ssp.run_ecos):
        _, v = run(system, 0.01, composite.NEDC, names, every=10.0)
        soc, drawn = v["battery.SOC"][-1], v["chassis.energyBattery"][-1]
        by_hand = soc0 - drawn / (e * q)
        assert abs(soc - by_hand) < 1e-9 * (soc0 - by_hand), (run.__name__, soc, by_hand)
        assert set(v["battery.voltage"]) == {e}, run.__name__
        assert abs(v["chassis.distance"][-1] - 10946.4) < 1.0, (run.__name__, v["chassis.distance"][-1])
        assert 0.05 < soc0 - soc < 0.15, "the car drew its NEDC's charge"
