"""Draws the motor characterization written by `cargo run --release --bin characterize_motor`:
the steady-state torque envelope with efficiency contours (thesis Figure 2.3.4a) and the
temperature and efficiency transients at points A, B and C (Figure 2.3.4b).

    python scripts/plot_motor.py [--dir out/motor]
"""
import argparse
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from .paths import ROOT

RPM = 30 / np.pi
POINTS = {"A": (164.0, 500.0, "^"), "B": (74.0, 2150.0, "o"), "C": (80.0, 3700.0, "s")}

def plot_map(csv, png, title, points=True):
    d = np.genfromtxt(csv, delimiter=",", names=True)
    speeds = np.unique(d["speed_rad_s"])
    torques = np.unique(d["torque_Nm"])
    eta = d["efficiency"].reshape(len(torques), len(speeds))
    tmax = d["max_torque_Nm"][: len(speeds)]
    fig, ax = plt.subplots(figsize=(8, 5.5))
    drive = torques >= 0
    levels = [0.5, 0.6, 0.7, 0.8, 0.85, 0.88, 0.9, 0.92, 0.93, 0.94]
    inside = np.where(torques[drive][:, None] <= tmax[None, :] + 1e-9, eta[drive], np.nan)
    cs = ax.contour(speeds * RPM, torques[drive], inside, levels=levels, cmap="viridis")
    ax.clabel(cs, fmt=lambda v: f"{100 * v:.0f}%", fontsize=8)
    ax.plot(speeds * RPM, tmax, color="0.5", lw=2.5, label="max torque (steady state)")
    if points:
        for name, (t, rpm, m) in POINTS.items():
            ax.plot(rpm, t, m, color="k", ms=8)
            ax.annotate(name, (rpm, t), textcoords="offset points", xytext=(6, 6))
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel("torque [N m]")
    ax.set_ylim(0, 1.08 * tmax.max())
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)

def plot_points(csv, png):
    d = np.genfromtxt(csv, delimiter=",", names=True)
    t = d["time_s"]
    fig, ax = plt.subplots(figsize=(8, 5))
    ax2 = ax.twinx()
    for name, (_, _, m) in POINTS.items():
        line, = ax.plot(t, d[f"temperature_{name}_K"] - 273.15, lw=1.8, label=f"{name} temperature")
        ax2.plot(t, 100 * d[f"efficiency_{name}"], ":", lw=1.8, color=line.get_color(), label=f"{name} efficiency")
        ax.plot(t[-1], d[f"temperature_{name}_K"][-1] - 273.15, m, color=line.get_color())
    ax.set_xlabel("time [s]")
    ax.set_ylabel("temperature [degC] (solid)")
    ax2.set_ylabel("efficiency [%] (dotted)")
    ax2.set_ylim(40, 100)
    ax.grid(alpha=0.3)
    ax.set_title("TMK0175-100 at points A, B, C from 20 degC")
    # below the axes, so that no legend covers a curve or its end marker
    fig.legend(loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    fig.savefig(png, dpi=110)
    plt.close(fig)

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--dir", default=str(ROOT / "out" / "motor"))
    a = ap.parse_args(argv)
    d = Path(a.dir)
    plot_map(d / "TMK0175-100_map.csv", d / "TMK0175-100_map.png", "ETEL TMK0175-100: steady-state torque and efficiency")
    plot_map(d / "TMK0175-050_map.csv", d / "TMK0175-050_map.png", "ETEL TMK0175-050: steady-state torque and efficiency", points=False)
    plot_points(d / "TMK0175-100_points.csv", d / "TMK0175-100_points.png")
    for p in sorted(d.glob("*.png")):
        print(f"plot-motor: wrote {p}")

if __name__ == "__main__":
    main()
