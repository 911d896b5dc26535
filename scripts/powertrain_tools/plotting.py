"""Plots people read: values in the display units the model description declares (km/h, degC,
kW, %), one panel per unit so that what must be compared (speed and its reference, two torques)
shares an axis, Booleans as shaded spans, enumerations and integers as steps, and each legend
outside the data."""
from pathlib import Path

import numpy as np

# What a person wants to see of each model, in panel order; names the FMU lacks are skipped.
DEFAULT_OUTPUTS = {
    "Battery": ["current", "voltage", "openCircuitVoltage", "SOC", "power", "lossPower", "temperature"],
    "Motor": ["torque", "maxTorque", "minTorque", "current", "electricPower", "mechanicalPower", "lossPower",
              "temperature", "efficiency"],
    "Engine": ["torque", "maxTorque", "power", "fuelMassFlow", "fuelMass", "efficiency"],
    "ElectricVehicle": ["speed", "referenceSpeed", "EM1.torque", "EM2.torque", "EM1.temperature", "EM2.temperature",
                        "busPower", "energyBus", "battery.SOC"],
    "HybridVehicle": ["speed", "referenceSpeed", "engine.torque", "EM.torque", "gear", "engine.on", "battery.SOC",
                      "EM.temperature", "battery.temperature", "engine.fuelMass"],
    "ElectricChassis": ["speed", "referenceSpeed", "EM1.torqueReference", "EM2.torqueReference", "battery.current",
                        "energyBattery"],
    "HybridChassis": ["speed", "referenceSpeed", "engine.throttle", "EM.torqueReference", "gear", "engine.engineOn",
                      "battery.current"],
}

# Labels for units the description has no display unit for.
UNIT_LABELS = {"1": "", "N.m": "N m", "rad/s": "rad/s", "m/s": "m/s", "K": "K"}


def default_outputs(md):
    names = {v.name for v in md.modelVariables}
    wanted = [n for n in DEFAULT_OUTPUTS.get(md.modelName, []) if n in names]
    if wanted:
        return wanted
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"][:8]


def display_unit(md, name):
    """(label, factor, offset) that turn variable `name`'s SI value into its display unit."""
    units = {u.name: u for u in md.unitDefinitions}
    v = next(v for v in md.modelVariables if v.name == name)
    unit = v.unit or (v.declaredType.unit if v.declaredType is not None and hasattr(v.declaredType, "unit") else None)
    display = v.displayUnit or (getattr(v.declaredType, "displayUnit", None) if v.declaredType is not None else None)
    if unit and display and unit in units:
        for d in units[unit].displayUnits:
            if d.name == display:
                return d.name, d.factor, d.offset
    return UNIT_LABELS.get(unit, unit or ""), 1.0, 0.0


class Series:
    """What a plot needs to know of one variable: its name, kind and display unit."""

    def __init__(self, name, kind, unit, scale=1.0, offset=0.0):
        self.name, self.kind, self.unit, self.scale, self.offset = name, kind, unit, scale, offset

    @classmethod
    def of(cls, md, name, label=None):
        v = next(v for v in md.modelVariables if v.name == name)
        return cls(label or name, v.type, *display_unit(md, name))


def panels(series):
    """[(kind, unit, [Series])]: Reals grouped by display unit in the order first met, each
    integer or enumeration alone, the Booleans together at the bottom."""
    groups, booleans = [], []
    for s in series:
        if s.kind == "Boolean":
            booleans.append(s)
        elif s.kind in ("Integer", "Enumeration"):
            groups.append(("step", "", [s]))
        else:
            for g in groups:
                if g[0] == "line" and g[1] == s.unit:
                    g[2].append(s)
                    break
            else:
                groups.append(("line", s.unit, [s]))
    if booleans:
        groups.append(("spans", "", booleans))
    return groups


def spans(t, on):
    """[(start, width)] of the intervals where `on` is true."""
    on = np.asarray(on) > 0.5
    edges = np.flatnonzero(np.diff(on.astype(int))) + 1
    starts = ([0] if on[0] else []) + [e for e in edges if on[e]]
    ends = [e for e in edges if not on[e]] + ([len(on) - 1] if on[-1] else [])
    return [(t[a], t[b] - t[a]) for a, b in zip(starts, ends)]


def time_axis(t):
    return (t / 60.0, "time [min]") if t[-1] > 600 else (t, "time [s]")


def plot_result(md, result, names, path, title):
    plot_series([Series.of(md, n) for n in names], result, path, title)


def plot_series(series, result, path, title):
    """One figure of `result` ({name: array} with "time"), a panel per unit."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    groups = panels(series)
    heights = [0.3 * len(g[2]) + 0.3 if g[0] == "spans" else 1.0 for g in groups]
    fig, axes = plt.subplots(len(groups), 1, sharex=True, squeeze=False,
                             figsize=(10, 1.9 * sum(heights) + 1.0), gridspec_kw={"height_ratios": heights})
    t, xlabel = time_axis(np.asarray(result["time"], dtype=float))
    for ax, (kind, unit, members) in zip(axes[:, 0], groups):
        if kind == "spans":
            for row, s in enumerate(members):
                ax.broken_barh(spans(t, result[s.name]), (row + 0.15, 0.7), color="tab:orange", alpha=0.6)
            ax.set_yticks([row + 0.5 for row in range(len(members))], [f"{s.name} (shaded: true)" for s in members],
                          fontsize=8)
            ax.set_ylim(0, len(members))
        elif kind == "step":
            ax.step(t, result[members[0].name], where="post", lw=1.1)
            ax.set_ylabel(members[0].name)
        else:
            for s in members:
                style = {"color": "k", "ls": "--", "lw": 1.0} if "reference" in s.name.lower() else {"lw": 1.2}
                ax.plot(t, np.asarray(result[s.name], dtype=float) * s.scale + s.offset, label=s.name, **style)
            ax.set_ylabel(f"[{unit}]" if unit else "[1]")
            ax.legend(loc="upper left", bbox_to_anchor=(1.005, 1.0), fontsize=8, frameon=False)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel(xlabel)
    fig.suptitle(title)
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, bbox_inches="tight")  # the legends sit right of the axes
    plt.close(fig)
