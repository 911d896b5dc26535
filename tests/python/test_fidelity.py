"""`powertrain fidelity` from a fresh tree: its tables and plot, and its baseline row is the model's
own figures (issue 11's table: 107.2 and 78.7 Wh/km, 6.65 s, 97 km/h, 87 degC; before issue 13's
second-order driver 107.3 and 6.7 s, the 0-60 km/h time then read at a step's end)."""
import re
from pathlib import Path
import subprocess
import sys


def test_fidelity_tables_and_plot(root, tmp_path):
    r = subprocess.run([str(Path(sys.executable).parent / "powertrain"), "fidelity", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    rows = (tmp_path / "sensitivity.md").read_text().splitlines()
    baseline = next(line for line in rows if line.startswith("| this model"))
    assert "| 107.2 Wh/km | 78.7 Wh/km | 28.6 Wh/km | 6.65 s | 97 km/h | 87 degC |" in baseline, baseline
    # issue 11's outcome: the one motor loss that would close each of the three gaps comes out
    # about the same (the README says they agree: within 25 %), and the thesis returns more
    # while braking than this model
    line = next(r for r in rows if r.startswith("One loss inside the motor"))
    powers = [float(w) for w in re.findall(r"(\d+) W\b", line)]
    assert len(powers) == 3 and max(powers) < 1.25 * min(powers), line
    assert "this model's 28.6 Wh/km, where the thesis' is 33.1" in line, line
    breakdown = (tmp_path / "breakdown.md").read_text()
    assert "| drawn (no regeneration) | 106.0 | 117.3 | 107.0 | 98.6 | 107.2 |" in breakdown, breakdown
    assert (tmp_path / "operating_points.png").stat().st_size > 20_000
