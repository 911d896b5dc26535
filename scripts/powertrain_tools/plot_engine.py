"""Draws the Engine FMU's own data as thesis Figure 3.4.1 (BSFC map with iso-lines and the
wide-open-throttle curve, and the efficiency map) and, given a simulation result with speed,
torque and fuel flow, overlays the share of fuel used in each region of the map (Figure 3.7.2).

    python scripts/plot_engine.py build/Engine.fmu [--result out/engine.csv] [--out out/engine]
"""
import argparse
import zipfile
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from fmpy import read_model_description

RPM = 30 / np.pi

def fmu_data(fmu):
    """The BSFC map and WOT curve exactly as the FMU ships them, and its heating value."""
    with zipfile.ZipFile(fmu) as z:
        bsfc_lines = z.read("resources/fc_si41_bsfc.csv").decode().splitlines()
        wot_lines = z.read("resources/fc_si41_max_torque.csv").decode().splitlines()
    header = bsfc_lines[0].split(",")
    torques = np.array([float(h.removeprefix("torque_").removesuffix("_Nm")) for h in header[1:]])
    rows = np.array([[float(v) for v in l.split(",")] for l in bsfc_lines[1:] if l.strip()])
    wot = np.array([[float(v) for v in l.split(",")] for l in wot_lines[1:] if l.strip()])
    md = read_model_description(fmu)
    lhv = next(float(v.start) for v in md.modelVariables if v.name == "fuel.lowerHeatingValue")
    return rows[:, 0], torques, rows[:, 1:], wot, lhv

def draw_map(ax, speeds, torques, z, wot, levels, fmt, label):
    W, T = np.meshgrid(speeds, torques, indexing="ij")
    inside = np.where(T <= np.interp(W, wot[:, 0], wot[:, 1]) + 1e-9, z, np.nan)
    cs = ax.contour(W * RPM, T, inside, levels=levels, cmap="viridis")
    ax.clabel(cs, fmt=fmt, fontsize=8)
    ax.plot(wot[:, 0] * RPM, wot[:, 1], color="red", lw=2.2, label="wide-open-throttle torque")
    ax.set_xlabel("engine speed [rpm]")
    ax.set_ylabel("brake torque [N m]")
    ax.set_title(label)
    ax.grid(alpha=0.3)
    ax.set_ylim(0, 1.1 * wot[:, 1].max())

def fuel_shares(result, speeds, torques):
    """Share of the fuel burnt in each map cell (cells centred on the grid points)."""
    d = np.genfromtxt(result, delimiter=",", names=True)
    dt = np.diff(d["time"], prepend=d["time"][0])
    fuel = d["fuelMassFlow"] * dt
    burning = (d["torque"] > 0) & (fuel > 0)
    def edges(a):
        mid = 0.5 * (a[1:] + a[:-1])
        return np.concatenate([[-np.inf], mid, [np.inf]])
    h, _, _ = np.histogram2d(d["speed"][burning], d["torque"][burning], bins=[edges(speeds), edges(torques)],
                             weights=fuel[burning])
    total = fuel.sum()
    return h / total if total > 0 else h, fuel[~burning].sum() / total if total > 0 else 0.0

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("fmu")
    ap.add_argument("--result", help="simulation CSV with time, speed, torque, fuelMassFlow")
    ap.add_argument("--out", default="out/engine")
    a = ap.parse_args(argv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    speeds, torques, bsfc, wot, lhv = fmu_data(a.fmu)
    eta = 1.0 / (lhv * bsfc / 3.6e9)  # g/kWh -> kg/J
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5))
    draw_map(ax1, speeds, torques, bsfc, wot, [250, 260, 275, 300, 330, 380, 450, 550], "%.0f", "BSFC [g/kWh]")
    draw_map(ax2, speeds, torques, eta, wot, [0.15, 0.2, 0.25, 0.28, 0.3, 0.32, 0.33, 0.34],
             lambda v: f"{100 * v:.0f}%", "efficiency")
    for ax in (ax1, ax2):
        ax.legend(loc="lower right")
    fig.suptitle("Engine FMU data: ADVISOR FC_SI41, 1.0 L SI (thesis Figure 3.4.1)")
    fig.tight_layout()
    fig.savefig(out / "engine_map.png", dpi=110)
    plt.close(fig)
    print(f"plot_engine: wrote {out / 'engine_map.png'}")
    if a.result:
        share, idle = fuel_shares(a.result, speeds, torques)
        fig, ax = plt.subplots(figsize=(8, 5.5))
        draw_map(ax, speeds, torques, bsfc, wot, [250, 260, 275, 300, 330, 380, 450], "%.0f",
                 f"share of fuel per map region (idle and over-running: {100 * idle:.1f} %)")
        W, T = np.meshgrid(speeds, torques, indexing="ij")
        keep = share > 0.001
        ax.scatter(W[keep] * RPM, T[keep], s=3000 * share[keep], color="tab:orange", alpha=0.6, edgecolor="k")
        for w, t, s in zip(W[keep], T[keep], share[keep]):
            if s > 0.02:
                ax.annotate(f"{100 * s:.0f}%", (w * RPM, t), ha="center", va="center", fontsize=8)
        fig.tight_layout()
        fig.savefig(out / "engine_fuel_share.png", dpi=110)
        plt.close(fig)
        print(f"plot_engine: wrote {out / 'engine_fuel_share.png'}")

if __name__ == "__main__":
    main()
