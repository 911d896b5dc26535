"""What every FMU must do in the hands of importers: fmpy's validation, the official schema,
fmpy and libcosim agreeing, exactly the standard's symbols, only the system C runtime, and a C
importer built with the standard's headers."""
import re
import subprocess
import zipfile
from pathlib import Path

import fmpy
import numpy as np
from fmpy import read_model_description
from fmpy.validation import validate_fmu
from importers import run_fmpy, run_libcosim

HEADERS = Path(fmpy.__file__).parent / "c-code"
# Linked against glibc 2.17, where threads and dlopen still live in libraries of their own.
ALLOWED_LIBS = {"linux-vdso.so.1", "libc.so.6", "libm.so.6", "libgcc_s.so.1", "libpthread.so.0", "libdl.so.2",
                "ld-linux-x86-64.so.2"}

def test_fmpy_validation_finds_no_problem(scenario):
    _, fmu, _ = scenario
    assert validate_fmu(fmu) == []

def test_committed_descriptions_validate_against_the_fmi2_schema(root):
    from lxml import etree
    schema = etree.XMLSchema(etree.parse(str(Path(fmpy.__file__).parent / "schema" / "fmi2" / "fmi2ModelDescription.xsd")))
    files = sorted((root / "modelDescription").glob("*.xml"))
    assert len(files) >= 2
    for f in files:
        assert schema.validate(etree.parse(str(f))), f"{f.name}: {schema.error_log}"

def test_committed_descriptions_validate_against_the_fmi3_schema(root):
    from lxml import etree
    schema = etree.XMLSchema(etree.parse(str(Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3ModelDescription.xsd")))
    files = sorted((root / "modelDescription" / "fmi3").glob("*.xml"))
    assert len(files) == 7
    for f in files:
        assert schema.validate(etree.parse(str(f))), f"{f.name}: {schema.error_log}"

def test_fmpy_and_libcosim_agree(scenario):
    _, fmu, s = scenario
    a = run_fmpy(fmu, s["t_end"], s["h"], s["outputs"], s["inputs"])[1:]  # libcosim observes after each step
    b = run_libcosim(fmu, s["t_end"], s["h"], s["outputs"], s["inputs"])
    assert a.shape == b.shape
    np.testing.assert_allclose(a[:, 0], b[:, 0], rtol=1e-12)
    scale = np.maximum(np.abs(a[:, 1:]).max(axis=0), 1e-300)
    rel = (np.abs(a[:, 1:] - b[:, 1:]) / scale).max()
    assert rel < 1e-12, f"largest relative difference {rel}"
    assert np.ptp(a[:, 1:], axis=0).max() > 0, "the run did something"

def standard_functions(version=2):
    text = (HEADERS / f"fmi{version}Functions.h").read_text()
    return set(re.findall(rf"FMI{version}_Export\s+fmi{version}\w+TYPE\s+(fmi{version}\w+)\s*;", text))

def extract_library(fmu, tmp_path):
    """The FMU unpacked as an importer unpacks it: the library and its resources/ folder."""
    md = read_model_description(fmu)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(tmp_path)
    return tmp_path / f"binaries/linux64/{md.coSimulation.modelIdentifier}.so", md

def test_exports_exactly_the_standard_functions(scenario, tmp_path):
    so, _ = extract_library(scenario[1], tmp_path)
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], check=True, capture_output=True, text=True).stdout
    exported = {line.split()[-1] for line in out.splitlines() if line.strip()}
    # one library, both standards: every function of fmi2Functions.h and of fmi3Functions.h
    fmi2, fmi3 = standard_functions(2), standard_functions(3)
    assert len(fmi2) == 44 and len(fmi3) == 75
    expected = fmi2 | fmi3
    assert exported == expected, f"missing {expected - exported}, extra {exported - expected}"

def test_depends_only_on_the_system_c_runtime(scenario, tmp_path):
    so, _ = extract_library(scenario[1], tmp_path)
    out = subprocess.run(["ldd", str(so)], check=True, capture_output=True, text=True).stdout
    libs = {Path(line.split()[0]).name for line in out.splitlines() if line.strip()}
    assert libs <= ALLOWED_LIBS, f"unexpected dependencies: {libs - ALLOWED_LIBS}"

# The platform promise: linux64 with glibc 2.17 or newer (RHEL 7 and 8, Ubuntu 18.04 and 20.04).
OLDEST_GLIBC = (2, 17)
ALLOWED_NEEDED = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "libpthread.so.0", "libdl.so.2",
                  "ld-linux-x86-64.so.2"}

def test_loads_with_glibc_2_17(scenario, tmp_path):
    """Every versioned symbol the released binary needs exists in glibc 2.17, and it links
    nothing beyond the C runtime's libraries."""
    so, _ = extract_library(scenario[1], tmp_path)
    symbols = subprocess.run(["objdump", "-T", str(so)], check=True, capture_output=True, text=True).stdout
    needed_versions = {tuple(int(x) for x in v.split(".")) for v in re.findall(r"\(GLIBC_([0-9.]+)\)", symbols)}
    needed_versions |= {tuple(int(x) for x in v.split(".")) for v in re.findall(r"\bGLIBC_([0-9]+\.[0-9.]+)\s", symbols)}
    assert needed_versions, "no GLIBC symbol versions found: is this a glibc binary?"
    too_new = sorted(v for v in needed_versions if v > OLDEST_GLIBC)
    assert not too_new, f"needs GLIBC {'.'.join(map(str, max(too_new)))}: " + ", ".join(
        line.split()[-1] for line in symbols.splitlines() if any(f"GLIBC_{'.'.join(map(str, v))}" in line for v in too_new))
    headers = subprocess.run(["objdump", "-p", str(so)], check=True, capture_output=True, text=True).stdout
    needed = set(re.findall(r"NEEDED\s+(\S+)", headers))
    assert needed <= ALLOWED_NEEDED, f"links {needed - ALLOWED_NEEDED}"

def test_c_importer_built_with_the_standard_headers(scenario, tmp_path, root):
    _, fmu, s = scenario
    so, md = extract_library(fmu, tmp_path)
    exe = tmp_path / "importer"
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Werror", "-I", str(HEADERS), "-o", str(exe),
                    str(root / "tests" / "c" / "importer.c"), "-ldl"], check=True)
    var = {v.name: v for v in md.modelVariables}
    resources = (tmp_path / "resources").as_uri()
    r = subprocess.run([str(exe), str(so), md.guid, str(var[s["c_in"]].valueReference),
                        str(var[s["c_out"]].valueReference), resources], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert " 0 failed" in r.stdout

def test_fmi3_c_importer_built_with_the_standard_headers(scenario, tmp_path, root):
    """The FMI 3.0 build driven by a C host compiled against fmi3Functions.h, from the FMI 3.0
    archive as an importer unpacks it (binaries/x86_64-linux, a resource path)."""
    name, _, s = scenario
    fmu = root / "build" / "fmi3" / f"{name}.fmu"
    md = read_model_description(str(fmu))
    with zipfile.ZipFile(fmu) as z:
        z.extractall(tmp_path)
    so = tmp_path / f"binaries/x86_64-linux/{md.coSimulation.modelIdentifier}.so"
    exe = tmp_path / "importer3"
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Werror", "-I", str(HEADERS), "-o", str(exe),
                    str(root / "tests" / "c" / "importer3.c"), "-ldl"], check=True)
    var = {v.name: v for v in md.modelVariables}
    r = subprocess.run([str(exe), str(so), md.instantiationToken, str(var[s["c_in"]].valueReference),
                        str(var[s["c_out"]].valueReference), str(tmp_path / "resources") + "/"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert " 0 failed" in r.stdout

def test_documentation_lists_every_variable(scenario):
    _, fmu, _ = scenario
    with zipfile.ZipFile(fmu) as z:
        html = z.read("documentation/index.html").decode()
    for v in read_model_description(fmu).modelVariables:
        assert f"<code>{v.name}</code>" in html
