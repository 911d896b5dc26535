"""Writes data/gearbox/efficiency_example.csv, the example per-gear efficiency table the
HybridVehicle FMU ships (gearbox.efficiencyModel = table with no file of your own). It is made
from a textbook loss model, not measured: a constant mesh loss per gear, plus a load-independent
drag torque (churning and bearings) that grows with speed and with the oil's viscosity, which
falls as the gearbox warms. The format is the point: replace it with your gearbox's measurements.

    efficiency = 1 - (1 - eta_mesh) - T_drag(theta, w) / T,   clamped to [0.30, 1)
    T_drag = (0.3 N m + 0.0015 N m s/rad * w) * exp(-0.02 (theta - 353.15 K))
    eta_mesh = 0.975 in gears 1 to 3, 0.980 in 4 and 5

    .venv/bin/python scripts/gearbox_example.py
"""
import math
from pathlib import Path

from .paths import ROOT
TEMPERATURES = [253.15, 293.15, 333.15, 373.15]
TORQUES = [2.0, 5.0, 10.0, 20.0, 40.0, 60.0, 80.0, 120.0]
SPEEDS = [0.0, 50.0, 100.0, 200.0, 300.0, 400.0, 500.0, 600.0]

def efficiency(gear, theta, torque, speed):
    mesh = 0.975 if gear <= 3 else 0.980
    drag = (0.3 + 0.0015 * speed) * math.exp(-0.02 * (theta - 353.15))
    return min(max(mesh - drag / torque, 0.30), 0.999)

def main(argv=None):
    out = ROOT / "data" / "gearbox" / "efficiency_example.csv"
    lines = ["# Example only: made by scripts/gearbox_example.py from a loss model, not measured (see its docstring).",
             "gear,temperature_K,torque_Nm,speed_rad_s,efficiency"]
    for gear in range(1, 6):
        for theta in TEMPERATURES:
            for torque in TORQUES:
                for speed in SPEEDS:
                    lines.append(f"{gear},{theta},{torque},{speed},{efficiency(gear, theta, torque, speed):.5f}")
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {out}: {len(lines) - 2} points")

if __name__ == "__main__":
    main()
