"""The Battery FMU in fmpy and libcosim: both agree with each other and with the physics."""
import math

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from importers import run_fmpy, variables

OUT = ["voltage", "openCircuitVoltage", "SOC", "chargeDrawn", "power", "lossPower",
       "energyChemical", "energyTerminal", "energyLoss", "temperature"]

def urban(t):
    """Piecewise-constant pack current, A."""
    return {"current": [45.0, -20.0, 80.0, 0.0][int(t // 37) % 4]}

def start_values(fmu):
    _, var = variables(fmu)
    return {n: float(v.start) for n, v in var.items() if v.start is not None and v.type == "Real"} | \
           {n: int(v.start) for n, v in var.items() if v.type == "Integer"}

def test_constant_current_discharge_matches_closed_form(battery_fmu):
    s = start_values(battery_fmu)
    i, ns, npar = 50.0, s["pack.nSeries"], s["pack.nParallel"]
    r = simulate_fmu(battery_fmu, start_values={"current": i}, stop_time=1800.0, output_interval=60.0,
                     output=["voltage", "SOC", "openCircuitVoltage"])
    q, e0, k, a, b, rc = (s[n] for n in ["cell.Q", "cell.E0", "cell.K", "cell.A", "cell.B", "cell.R"])
    x = (1 - s["SOC0"]) * q + i / npar * r["time"]
    e = e0 - k * q / (q - x) + a * np.exp(-b * x)
    np.testing.assert_allclose(r["openCircuitVoltage"], ns * e, rtol=1e-12)
    np.testing.assert_allclose(r["voltage"], ns * (e - rc * i / npar), rtol=1e-12)
    np.testing.assert_allclose(r["SOC"], 1 - x / q, rtol=1e-12)

def test_charge_is_conserved_and_energy_balances(battery_fmu):
    res = run_fmpy(battery_fmu, 3000.0, 1.0, OUT, urban)
    col = {n: res[:, j + 1] for j, n in enumerate(OUT)}
    drawn = sum(urban(float(t))["current"] * 1.0 for t in range(3000))
    assert math.isclose(col["chargeDrawn"][-1], drawn, rel_tol=1e-12)
    s = start_values(battery_fmu)
    capacity = s["cell.Q"] * s["pack.nParallel"]
    assert math.isclose(s["SOC0"] - col["SOC"][-1], drawn / capacity, rel_tol=1e-9)
    lhs, rhs = col["energyChemical"][-1], col["energyTerminal"][-1] + col["energyLoss"][-1]
    assert abs(lhs - rhs) <= 1e-9 * abs(lhs)
    r_pack = s["cell.R"] * s["pack.nSeries"] / s["pack.nParallel"]
    loss = sum(r_pack * urban(float(t))["current"] ** 2 for t in range(3000))
    assert math.isclose(col["energyLoss"][-1], loss, rel_tol=1e-12)

def test_thermal_step_response_is_exact(battery_fmu):
    s = start_values(battery_fmu)
    i = 60.0
    # A square wave of +-i: no net charge, and a constant R i^2.
    square = lambda t: {"current": i if int(t // 20) % 2 == 0 else -i}
    res = run_fmpy(battery_fmu, 6000.0, 20.0, ["temperature", "lossPower"], square)
    p = s["cell.R"] * s["pack.nSeries"] / s["pack.nParallel"] * i * i
    t = res[:, 0]
    amb, t0 = s["ambientTemperature"], s["thermal.T0"]
    expected = amb + s["thermal.Rth"] * p * (1 - np.exp(-t / s["thermal.tau"])) + (t0 - amb) * np.exp(-t / s["thermal.tau"])
    assert np.abs(res[:, 1] - expected).max() < 1e-9
    # initial slope R_th P / tau
    slope = (res[1, 1] - res[0, 1]) / (t[1] - t[0])
    assert math.isclose(slope, s["thermal.Rth"] * p / s["thermal.tau"], rel_tol=2e-2)

def test_results_do_not_depend_on_the_communication_step(battery_fmu):
    fine = run_fmpy(battery_fmu, 20.0, 0.001, OUT, lambda t: {"current": 70.0})
    coarse = run_fmpy(battery_fmu, 20.0, 10.0, OUT, lambda t: {"current": 70.0})
    np.testing.assert_allclose(fine[-1, 1:], coarse[-1, 1:], rtol=1e-12, atol=1e-9)

def test_fmpy_stops_at_the_empty_point(battery_fmu):
    r = simulate_fmu(battery_fmu, start_values={"current": 335.0}, stop_time=3600.0, output_interval=10.0,
                     output=["openCircuitVoltage", "SOC", "empty"])
    s = start_values(battery_fmu)
    assert r["empty"][-1] and not r["empty"][0]
    assert abs(r["openCircuitVoltage"][-1] - s["pack.nSeries"] * s["cell.Ecutoff"]) < 1e-6
    # The instant, worked out here from equation 3.3.4: E(x) = E0 - K Q / (Q - x) + A exp(-B x)
    # falls to Ecutoff at the charge x found by bisection; a cell carries 335 A / nParallel.
    q, e_cut = s["cell.Q"], s["cell.Ecutoff"]
    ocv = lambda x: s["cell.E0"] - s["cell.K"] * q / (q - x) + s["cell.A"] * math.exp(-s["cell.B"] * x)
    lo, hi = 0.0, q * (1 - 1e-15)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ocv(mid) > e_cut else (lo, mid)
    t_empty = (lo - (1.0 - s["SOC0"]) * q) / (335.0 / s["pack.nParallel"])
    assert abs(r["time"][-1] - t_empty) < 1e-9 * t_empty, (r["time"][-1], t_empty)

def test_out_of_range_input_is_reported_by_name(battery_fmu, capfd):
    from fmpy.fmi1 import FMICallException
    with pytest.raises(FMICallException, match="fmi2SetReal failed with status 3"):
        simulate_fmu(battery_fmu, start_values={"SOC0": 1.5}, stop_time=10.0)
    # fmpy's logger prints what the FMU logged: the variable, the value and the range
    log = capfd.readouterr().out
    assert "'SOC0' = 1.5" in log and "outside its range [0, 1]" in log, log

