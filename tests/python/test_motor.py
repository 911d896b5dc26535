"""The Motor FMU in fmpy: thesis point B, the map-based variant against the analytic one, and the
temperature controller, as a user would run them."""
import math

import numpy as np
from fmpy import simulate_fmu

RPM = math.pi / 30

def run(fmu, stop, **start):
    return simulate_fmu(fmu, start_values=start, stop_time=stop, output_interval=1.0,
                        output=["torque", "temperature", "efficiency", "lossPower", "electricPower", "derating"])

def test_point_b_at_thermal_steady_state(motor_fmu):
    r = run(motor_fmu, 900.0, torqueReference=74.0, speed=2150 * RPM)
    assert abs(r["torque"][-1] - 74.0) < 1e-6
    assert abs(r["temperature"][-1] - 273.15 - 63.0) <= 8.0
    assert abs(r["efficiency"][-1] - 0.90) <= 0.03

def test_map_variant_matches_the_analytic_model_at_a_grid_point(motor_fmu):
    # A grid point of the default map: torque row 30 (82 N m), speed column 12 (194.8 rad/s).
    torque, speed = -164.0 + 328.0 * 30 / 40, 4960 * RPM * 12 / 32
    a = run(motor_fmu, 900.0, torqueReference=torque, speed=speed)
    m = run(motor_fmu, 900.0, torqueReference=torque, speed=speed, modelType=2)
    assert abs(a["efficiency"][-1] - m["efficiency"][-1]) <= 0.01 * a["efficiency"][-1]
    assert abs(a["lossPower"][-1] - m["lossPower"][-1]) <= 0.01 * a["lossPower"][-1]
    assert abs(a["temperature"][-1] - m["temperature"][-1]) < 0.5

def test_temperature_controller_holds_the_motor_below_theta_max(motor_fmu):
    r = run(motor_fmu, 900.0, torqueReference=164.0, speed=500 * RPM)
    assert r["temperature"].max() <= 273.15 + 130.0 + 1e-6
    assert r["derating"][-1] < 1.0 and r["torque"][-1] < 0.9 * 164.0
    # Without the controller (thetaMax out of reach) point A runs away to about 230 degC.
    # 2400 s: the copper's temperature feedback stretches the thermal time constant to about 146 s.
    hot = run(motor_fmu, 2400.0, torqueReference=164.0, speed=500 * RPM, **{"control.thetaMax": 573.15})
    assert abs(hot["temperature"][-1] - 273.15 - 230.0) <= 8.0
    assert hot["efficiency"][-1] < 0.60 + 0.03
