"""How each FMU is driven in the importer tests: inputs held over each step, outputs to compare,
and for the C importer an input to set and an output that integrates it. The outputs are those of
the model's cross-check case (declared with the model, Model::CASES), read from its committed
reference results."""
import csv
import math
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

def case_outputs(model):
    """The outputs of the model's first reference case (cases.txt lists them in declared order):
    the header of its reference results."""
    first = (ROOT / "data" / "reference" / model / "cases.txt").read_text().split()[0]
    with open(ROOT / "data" / "reference" / model / first / f"{model}_ref.csv") as f:
        return next(csv.reader(f))[1:]

def battery_inputs(t):
    return {"current": [45.0, -20.0, 80.0, 0.0][int(t // 37) % 4]}

def motor_inputs(t):
    return {"torqueReference": [50.0, -30.0, 120.0, 0.0][int(t // 0.37) % 4],
            "speed": 150.0 + 100.0 * math.sin(t / 3.0)}

def engine_inputs(t):
    phase = int(t // 3.7) % 5
    return {"throttle": [0.3, 0.8, 0.0, 1.0, 0.0][phase], "speed": 250.0 + 150.0 * math.sin(t / 9.0),
            "engineOn": phase != 4}

def vehicle_inputs(t):
    return {"grade": 0.02 * math.sin(t / 40.0)}

def chassis_inputs(t):
    """A motor playing steps of torque and power on a 350 V pack. The step is 0.5 s, a binary
    fraction: the chassis reads its cycle at absolute time, and k h must round alike in fmpy
    (float seconds) and libcosim (integer nanoseconds) for the two to agree bit for bit."""
    phase = int(t // 23) % 3
    return {"EM1.torque": [60.0, -30.0, 0.0][phase], "EM1.electricPower": [20e3, -5e3, 200.0][phase],
            "EM1.maxTorque": 164.0, "EM1.minTorque": -164.0, "battery.voltage": 350.0}

def hybrid_chassis_inputs(t):
    """An engine and a motor playing steps of torque on a 350 V pack (h 0.5 s, as for the
    electric chassis)."""
    phase = int(t // 23) % 3
    return {"engine.torque": [60.0, 0.0, 20.0][phase], "engine.fullLoadTorque": 100.0,
            "engine.overrunTorque": -10.0, "engine.bestTorque": 70.0,
            "EM.torque": [10.0, -5.0, 0.0][phase], "EM.electricPower": [2e3, -1e3, 100.0][phase],
            "EM.maxTorque": 41.0, "EM.minTorque": -41.0, "battery.voltage": 350.0, "battery.SOC": 0.7}

SCENARIOS = {
    "Battery": dict(inputs=battery_inputs, t_end=1500.0, h=1.0, c_in="current", c_out="chargeDrawn",
                    outputs=case_outputs("Battery")),
    "Motor": dict(inputs=motor_inputs, t_end=30.0, h=0.01, c_in="torqueReference", c_out="energyElectric",
                  outputs=case_outputs("Motor")),
    "Engine": dict(inputs=engine_inputs, t_end=120.0, h=0.1, c_in="throttle", c_out="fuelMass",
                   outputs=case_outputs("Engine")),
    "ElectricVehicle": dict(inputs=vehicle_inputs, t_end=400.0, h=1.0, c_in="grade", c_out="energyBus",
                            outputs=case_outputs("ElectricVehicle")),
    "HybridVehicle": dict(inputs=vehicle_inputs, t_end=400.0, h=1.0, c_in="grade", c_out="energyClutchPositive",
                          outputs=case_outputs("HybridVehicle")),
    "ElectricChassis": dict(inputs=chassis_inputs, t_end=200.0, h=0.5, c_in="EM1.electricPower", c_out="energyBus",
                            outputs=case_outputs("ElectricChassis")),
    "HybridChassis": dict(inputs=hybrid_chassis_inputs, t_end=200.0, h=0.5, c_in="EM.electricPower",
                          c_out="EM.electricEnergy", outputs=case_outputs("HybridChassis")),
}
