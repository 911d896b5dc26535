"""The HybridVehicle's driveline options chosen by name through fmpy, as a user picks them: each
runs the NEDC's first 400 s with its books closed, and only the tyre options slip."""
import pytest

from conftest import fmu_path
from powertrain_tools.fmu import Slave


@pytest.mark.parametrize("driveline", ["rigid", "clutchCompliance", "tyreLinear", "tyreMagicFormula"])
def test_each_driveline_option_runs_with_its_books_closed(driveline):
    s = Slave(fmu_path("HybridVehicle"))
    s.initialize({"driveline": driveline})
    t = 0.0
    while t < 400.0:
        s.do_step(t, 1.0)  # fmpy raises on a status other than OK
        t += 1.0
    fuel, car, residual, vehicle = s.get("energyFuel", "energyClutchPositive", "balanceResidual",
                                         "vehicleBalanceResidual")
    slip, speed, wheel, error = s.get("energyTyreSlip", "speed", "wheelSpeed", "traceErrorMax")
    # the Rust tests' bounds: 1e-6 of the fuel energy for 3.6.10 and the car side
    assert abs(residual) < 1e-6 * fuel and abs(vehicle) < 1e-6 * fuel, (residual, vehicle, fuel)
    assert car > 0.0 and error < 3.0 / 3.6, (car, error)
    if driveline.startswith("tyre"):
        assert slip > 0.0
    else:
        assert slip == 0.0 and wheel == speed
    s.terminate()
    s.free()
