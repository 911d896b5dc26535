"""The design study end to end on a small grid: Dask runs, the cache, the table and the plots."""
import csv
from pathlib import Path
import subprocess
import sys

def test_study_on_two_ratios(root, tmp_path):
    out, cache = tmp_path / "out", tmp_path / "cache"
    cmd = [str(Path(sys.executable).parent / "powertrain"), "study", "--ratios", "4.8:4.9:0.1", "--workers", "2",
           "--out", str(out), "--cache", str(cache)]
    first = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert first.returncode == 0, first.stdout + first.stderr
    assert "96 runs, 0 from the cache, 96 to compute" in first.stdout
    rows = list(csv.DictReader(open(out / "study.csv")))
    assert len(rows) == 6
    # Configurations 3 to 6 meet the requirements at these ratios; their consumption is plausible.
    for r in rows[2:]:
        assert r["allowed"] != "none", r
        assert 60.0 < float(r["wh_km_regen"]) < float(r["wh_km_no_regen"]) < 160.0, r
    # the three figures, drawn by two processes beside the three-NEDC runs
    for figure in ("consumption_vs_ratio", "missions_vs_ratio", "third_nedc_configurations_3_and_5"):
        assert (out / f"{figure}.png").stat().st_size > 10_000, figure
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert "96 runs, 96 from the cache, 0 to compute" in again.stdout

def test_study_on_a_cluster_whose_workers_have_no_checkout(root, tmp_path):
    """A scheduler and workers started as separate processes in a folder that holds no checkout:
    the FMU and the helper reach the workers through Dask, not through a shared file system."""
    import json
    import os
    import signal
    import time
    bare = tmp_path / "elsewhere"
    bare.mkdir()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    dask = str(Path(sys.executable).parent / "dask")
    sched_file = bare / "scheduler.json"
    procs = [subprocess.Popen([dask, "scheduler", "--scheduler-file", str(sched_file), "--no-dashboard", "--port", "0"],
                              cwd=bare, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)]
    try:
        for _ in range(300):
            if sched_file.exists() and sched_file.stat().st_size > 0:
                break
            time.sleep(0.1)
        address = json.loads(sched_file.read_text())["address"]
        procs.append(subprocess.Popen([dask, "worker", "--scheduler-file", str(sched_file), "--nworkers", "2",
                                       "--nthreads", "1", "--no-dashboard"], cwd=bare, env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True))
        out, cache = tmp_path / "out", tmp_path / "cache"
        cmd = [str(Path(sys.executable).parent / "powertrain"), "study", "--ratios", "4.9:4.9:0.1", "--scheduler", address,
               "--out", str(out), "--cache", str(cache), "--no-nedc-plot"]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stdout + r.stderr
        assert "48 runs, 0 from the cache, 48 to compute" in r.stdout
        rows = list(csv.DictReader(open(out / "study.csv")))
        assert rows[5]["allowed"] != "none", rows[5]
    finally:
        for p in procs:
            os.killpg(p.pid, signal.SIGTERM)
        for p in procs:
            p.wait(timeout=30)

def test_hybrid_study_tables_and_cache(root, tmp_path):
    """The section 3.7 studies end to end (without the time-series plots): Dask runs, the cache,
    the tables, and figures a reader can check against the books: pure ICE is the reference."""
    out, cache = tmp_path / "out", tmp_path / "cache"
    cmd = [str(Path(sys.executable).parent / "powertrain"), "hybrid-study", "--workers", "2", "--out", str(out),
           "--cache", str(cache), "--no-traces"]
    first = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert first.returncode == 0, first.stdout + first.stderr
    # 15 strategy x over-running runs for each engine and pack, 5 x 5 cycles, 2 x 13 full-electric
    # speeds, 2 x 4 ambients, 2 x 6 motor thermal variants
    assert "hybrid study: 131 runs, 0 from the cache, 131 to compute" in first.stdout
    rows = list(csv.DictReader(open(out / "strategies.csv")))
    assert len(rows) == 15
    for r in rows:
        assert abs(float(r["3.6.10 residual / fuel"])) < 1e-6, r
        if r["strategy"].startswith("1 "):
            assert r["corrected vs pure ICE"] == "+0.0 %", r
    assert (out / "fuel_by_strategy.png").stat().st_size > 10_000
    engines = list(csv.DictReader(open(out / "engines.csv")))
    assert len(engines) == 15 and all(e["FC_INSIGHT"] for e in engines), engines[0]
    for stem in ["fc_si41_60_cell_pack", "fc_insight_60_cell_pack", "fc_si41_first_pack", "fc_insight_first_pack"]:
        assert len(list(csv.DictReader(open(out / f"detail_{stem}.csv")))) == 15, stem
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert "131 runs, 131 from the cache, 0 to compute" in again.stdout
