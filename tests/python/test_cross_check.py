"""The reference cases as the FMI Cross-Check sees them: the vendor layout the packager writes
passes fmpy's validator, every replay in fmpy and libcosim (FMI 2.0) and in fmpy (FMI 3.0) passes
both the cross-check's band test and our 1e-6 test, and the 1e-6 test does catch a reference
moved by 1 %."""
import shutil

import numpy as np
import pytest
from fmpy.cross_check.validate_vendor_repo import validate_cross_check_result, validate_test_fmu

from powertrain_tools import cross_check as xc

@pytest.fixture(scope="module")
def replays(root, tmp_path_factory):
    """All replays, into a copy of build/ (the tests leave build/cross-check/results alone)."""
    build = tmp_path_factory.mktemp("build")
    for fmu in (root / "build").glob("*.fmu"):
        shutil.copy(fmu, build)
    (build / "fmi3").mkdir()
    for fmu in (root / "build" / "fmi3").glob("*.fmu"):
        shutil.copy(fmu, build / "fmi3")
    src = root / "build" / "cross-check" / "fmus"
    if not src.exists():
        pytest.fail("build/cross-check is missing: run scripts/package.sh first (scripts/test.sh does)")
    shutil.copytree(src, build / "cross-check" / "fmus")
    rows, validated = xc.run_all(build)
    return build, rows, validated

@pytest.mark.parametrize("fmi", ["2.0", "3.0"])
def test_every_fmu_has_a_cross_check_case_the_validator_accepts(replays, fmi):
    build, rows, _ = replays
    layout = build / "cross-check" / "fmus" / fmi / "cs" / xc.PLATFORM[fmi] / xc.TOOL
    dirs = sorted(p for p in layout.glob("*/*") if p.is_dir())
    assert [d.name for d in dirs] == sorted(p.stem for p in build.glob("*.fmu"))
    for d in dirs:
        assert validate_test_fmu(str(d)) == [], d
        assert {f"{d.name}.fmu", f"{d.name}_ref.csv", f"{d.name}_ref.opt", "ReadMe.txt"} <= {f.name for f in d.iterdir()}

def test_every_replay_passes_both_tests(replays):
    build, rows, (n_fmus, n_results, problems) = replays
    # every packaged FMU, its FMI 2.0 cross-check case replayed in both importers, its FMI 3.0 one
    # in fmpy
    fmus = len(list(build.glob("*.fmu")))
    assert len(list(build.glob("fmi3/*.fmu"))) == fmus
    assert problems == [] and n_fmus == 2 * fmus and n_results == 3 * fmus
    assert len({(r["case"].model, r["case"].name) for r in rows}) >= 5
    for r in rows:
        what = f"{r['case'].model} {r['case'].name} in {r['importer']}"
        if r["status"] == "rejected":
            # the one importer limitation met: libcosim 0.0.6 drops Enumeration variables, so a
            # case that sets one (the EV's mission) cannot run in it
            assert r["importer"] == "libcosim" and "Enumeration" in r["band"], what
            assert any(p for p in r["case"].parameters if p == "mission"), what
            continue
        assert r["status"] == "passed", f"{what}: {r['band']}, {r['worst']} ({r['where']})"
        assert r["band"] is None and r["worst"] <= 1.0, what

def test_the_results_layout_is_what_the_validator_reads(replays):
    build, rows, _ = replays
    results = build / "cross-check" / "results"
    dirs = [p for p in results.glob("*/cs/*/*/*/*/*/*") if p.is_dir()]
    assert len(dirs) == 3 * len(list(build.glob("*.fmu")))
    for d in dirs:
        assert (d / "passed").exists() and (d / f"{d.name}_out.csv").exists(), d
        assert validate_cross_check_result(str(d)) == [], d

def test_a_reference_moved_by_one_percent_is_detected(replays):
    _, rows, _ = replays
    r = next(r for r in rows if r["case"].model == "Engine" and r["importer"] == "fmpy")
    moved = r["case"].reference.copy()
    k = len(moved) // 3
    moved["fuelMass"][k] *= 1.01
    worst, where = xc.strict(r["result"], moved)
    assert worst > 1.0 and where == f"fuelMass at t = {moved['time'][k]:g}"
    assert xc.strict(r["result"], r["case"].reference)[0] <= 1.0

def test_inputs_follow_the_cross_check_rules():
    rows = np.rec.fromrecords([(0.0, 1.0), (2.0, 3.0), (2.0, 7.0), (4.0, 7.0)], names=["time", "u"])
    assert [xc.input_at(rows, "u", t) for t in (0.0, 1.0, 2.0, 2.0 - 1e-13, 3.0, 9.0)] == [1.0, 2.0, 7.0, 7.0, 7.0, 7.0]

def test_each_fmu_documents_its_cases_with_a_plot(root):
    import zipfile
    for fmu in sorted((root / "build").glob("*.fmu")):
        cases = xc.cases_of(fmu)
        assert cases, fmu
        with zipfile.ZipFile(fmu) as z:
            html = z.read("documentation/index.html").decode()
            for c in cases:
                svg = z.read(f"documentation/reference_{c.name}.svg").decode()
                assert f'src="reference_{c.name}.svg"' in html and svg.count("<polyline") == len(c.outputs)
