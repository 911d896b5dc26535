"""The design study end to end on a small grid: Dask runs, the cache, the table and the plots."""
import csv
import subprocess
import sys

def test_study_on_two_ratios(root, tmp_path):
    out, cache = tmp_path / "out", tmp_path / "cache"
    cmd = [sys.executable, str(root / "scripts" / "study.py"), "--ratios", "4.8:4.9:0.1", "--workers", "2",
           "--out", str(out), "--cache", str(cache), "--no-nedc-plot"]
    first = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert first.returncode == 0, first.stdout + first.stderr
    assert "96 runs, 0 from the cache, 96 to compute" in first.stdout
    rows = list(csv.DictReader(open(out / "study.csv")))
    assert len(rows) == 6
    # Configurations 3 to 6 meet the requirements at these ratios; their consumption is plausible.
    for r in rows[2:]:
        assert r["allowed"] != "none", r
        assert 60.0 < float(r["wh_km_regen"]) < float(r["wh_km_no_regen"]) < 160.0, r
    assert (out / "consumption_vs_ratio.png").stat().st_size > 10_000
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert "96 runs, 96 from the cache, 0 to compute" in again.stdout
