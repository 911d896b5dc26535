"""The FMI 3.0 builds against the FMI 2.0 ones in fmpy and in Ecos: each validates without a
problem, and its default experiment and every reference case give the FMI 2.0 build's outputs
bit for bit (the same model code stepped the same way; only the C face differs). The comparison
is exact, and a test shows it catches a change in the last bit of one value."""
import io
from contextlib import redirect_stdout

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from powertrain_tools import cross_check as xc

MODELS = ["Battery", "Motor", "Engine", "ElectricVehicle", "HybridVehicle", "ElectricChassis", "HybridChassis"]

def paths(root, model):
    fmi2, fmi3 = root / "build" / f"{model}.fmu", root / "build" / "fmi3" / f"{model}.fmu"
    if not (fmi2.exists() and fmi3.exists()):
        pytest.fail(f"{fmi2} or {fmi3} is missing: run scripts/package.sh first (scripts/test.sh does)")
    return str(fmi2), str(fmi3)

def differences(a, b):
    """The outputs whose values differ in any bit (with the first time they do), or whose sample
    grids differ."""
    # fmpy orders the columns by value reference, which the two standards number differently
    if set(a.dtype.names) != set(b.dtype.names) or len(a) != len(b):
        return [("shape", None)]
    out = []
    for n in a.dtype.names:
        x, y = np.ascontiguousarray(a[n]), np.ascontiguousarray(b[n])
        if x.dtype.kind in "iu" and y.dtype.kind in "iu":
            # an enumeration: an Int32 in FMI 2.0, an Int64 in FMI 3.0; the values must agree
            x, y = x.astype(np.int64), y.astype(np.int64)
        elif x.dtype != y.dtype:
            out.append((n, None))
            continue
        same = x.view(np.uint8).reshape(len(x), -1) == y.view(np.uint8).reshape(len(y), -1)
        rows = np.nonzero(~same.all(axis=1))[0]
        if len(rows):
            out.append((n, float(a[a.dtype.names[0]][rows[0]])))
    return out

@pytest.mark.parametrize("model", MODELS)
def test_fmi3_fmu_validates(root, model):
    _, fmi3 = paths(root, model)
    assert validate_fmu(fmi3) == []

@pytest.mark.parametrize("model", MODELS)
def test_default_experiment_is_bit_identical(root, model):
    fmi2, fmi3 = paths(root, model)
    with redirect_stdout(io.StringIO()):
        r2 = simulate_fmu(fmi2, fmi_type="CoSimulation")
        r3 = simulate_fmu(fmi3, fmi_type="CoSimulation")
    assert len(r2) > 10 and len(r2.dtype.names) > 5
    assert differences(r2, r3) == []

@pytest.mark.parametrize("model", MODELS)
def test_every_reference_case_is_bit_identical(root, model):
    fmi2, fmi3 = paths(root, model)
    cases2, cases3 = xc.cases_of(fmi2), xc.cases_of(fmi3)
    assert [c.name for c in cases2] == [c.name for c in cases3] and cases3
    for c2, c3 in zip(cases2, cases3):
        assert (c2.fmi, c3.fmi) == ("2.0", "3.0")
        r2, r3 = xc.replay_fmpy(c2), xc.replay_fmpy(c3)
        assert differences(r2, r3) == [], f"{model} {c2.name}"

def test_one_changed_bit_is_caught(root):
    fmi2, _ = paths(root, "Battery")
    with redirect_stdout(io.StringIO()):
        r = simulate_fmu(fmi2, fmi_type="CoSimulation")
    moved = r.copy()
    name = r.dtype.names[3]
    moved[name][len(r) // 2] = np.nextafter(moved[name][len(r) // 2], np.inf)
    assert differences(r, r.copy()) == []
    assert differences(r, moved) == [(name, float(r["time"][len(r) // 2]))]

@pytest.mark.parametrize("model", MODELS)
def test_terminals_are_schema_valid_and_name_real_variables(root, model):
    """The FMUs with physical connectors carry terminalsAndIcons.xml; it passes FMI 3.0's schema
    (fmpy ships it) and each member is a variable of the FMU's description with the causality a
    connector has."""
    import zipfile
    from pathlib import Path
    import fmpy
    from lxml import etree
    from fmpy import read_model_description
    _, fmi3 = paths(root, model)
    with zipfile.ZipFile(fmi3) as z:
        names = z.namelist()
        if model in ("ElectricVehicle", "HybridVehicle"):
            assert "terminalsAndIcons/terminalsAndIcons.xml" not in names
            return
        text = z.read("terminalsAndIcons/terminalsAndIcons.xml")
    xsd = Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3TerminalsAndIcons.xsd"
    schema = etree.XMLSchema(etree.parse(str(xsd)))
    doc = etree.fromstring(text)
    schema.assertValid(doc)
    variables = {v.name: v for v in read_model_description(fmi3).modelVariables}
    members = doc.findall(".//TerminalMemberVariable")
    assert len(members) >= 6
    for m in members:
        v = variables[m.get("variableName")]
        assert v.causality in ("input", "output"), v.name
        assert m.get("variableName").endswith(m.get("memberName"))

@pytest.mark.parametrize("model", MODELS)
def test_both_archives_carry_the_same_library_and_resources(root, model):
    """One library for both standards (so the glibc 2.17 check of the FMI 2.0 build holds for the
    FMI 3.0 one), the same documentation, resources and reference cases."""
    import zipfile
    fmi2, fmi3 = paths(root, model)
    with zipfile.ZipFile(fmi2) as a, zipfile.ZipFile(fmi3) as b:
        so = [n for n in b.namelist() if n.startswith("binaries/") and n.endswith(".so")]
        assert so == [f"binaries/x86_64-linux/{model}.so"]
        assert a.read(f"binaries/linux64/{model}.so") == b.read(so[0])
        shared = [n for n in a.namelist() if n.startswith(("resources/", "documentation/")) and not n.endswith("/")]
        assert shared and all(a.read(n) == b.read(n) for n in shared)

def run_ecos(fmu, names, h, steps):
    """Ecos (NTNU's co-simulation engine, ecospy) stepping one FMU alone: the named Reals after
    every step."""
    from ecospy import EcosSimulation, EcosSimulationStructure
    s = EcosSimulationStructure()
    s.add_model("m", fmu)
    sim = EcosSimulation(structure=s, step_size=float(h))
    try:
        sim.init()
        rows = []
        for _ in range(steps):
            sim.step(1)
            rows.append([sim.get_real(f"m::{n}") for n in names])
        return np.array(rows)
    finally:
        sim.terminate()
        sim.free()

@pytest.mark.parametrize("model", MODELS)
def test_ecos_runs_the_fmi3_build_as_the_fmi2_one_and_as_fmpy(root, model):
    """A second FMI 3.0 importer: Ecos 0.7.2 loads both builds of every FMU and steps them to the
    same bits, and to fmpy's values at the same communication points (to 1e-12: fmpy's step
    sizes are differences of its time grid, a last bit off Ecos's h)."""
    from fmpy import read_model_description
    fmi2, fmi3 = paths(root, model)
    md = read_model_description(fmi3)
    names = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Float64"]
    h, steps = float(md.defaultExperiment.stepSize), 50
    e2, e3 = run_ecos(fmi2, names, h, steps), run_ecos(fmi3, names, h, steps)
    assert e2.tobytes() == e3.tobytes()
    with redirect_stdout(io.StringIO()):
        r = simulate_fmu(fmi3, fmi_type="CoSimulation", stop_time=steps * h, output_interval=h, output=names)
    f = np.array([[row[n] for n in names] for row in r[1:]])
    assert f.shape == e3.shape
    scale = np.maximum(np.abs(f).max(axis=0), 1e-300)
    assert (np.abs(f - e3) / scale).max() < 1e-12
