"""The shared libraries inside the FMUs: exactly the standard's symbols, only the system C runtime,
and a C importer built against the standard's own headers."""
import re
import subprocess
import zipfile
from pathlib import Path

import fmpy
import pytest
from fmpy import read_model_description

HEADERS = Path(fmpy.__file__).parent / "c-code"
ALLOWED_LIBS = {"linux-vdso.so.1", "libc.so.6", "libm.so.6", "libgcc_s.so.1", "ld-linux-x86-64.so.2"}

def standard_functions():
    text = (HEADERS / "fmi2Functions.h").read_text()
    return set(re.findall(r"FMI2_Export\s+fmi2\w+TYPE\s+(fmi2\w+)\s*;", text))

@pytest.fixture
def library(battery_fmu, tmp_path):
    md = read_model_description(battery_fmu)
    name = f"binaries/linux64/{md.coSimulation.modelIdentifier}.so"
    with zipfile.ZipFile(battery_fmu) as z:
        z.extract(name, tmp_path)
    return tmp_path / name, md

def test_exports_exactly_the_standard_functions(library):
    so, _ = library
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], check=True, capture_output=True, text=True).stdout
    exported = {line.split()[-1] for line in out.splitlines() if line.strip()}
    expected = standard_functions()
    assert len(expected) == 44
    assert exported == expected, f"missing {expected - exported}, extra {exported - expected}"

def test_depends_only_on_the_system_c_runtime(library):
    so, _ = library
    out = subprocess.run(["ldd", str(so)], check=True, capture_output=True, text=True).stdout
    libs = {Path(line.split()[0]).name for line in out.splitlines() if line.strip()}
    assert libs <= ALLOWED_LIBS, f"unexpected dependencies: {libs - ALLOWED_LIBS}"

def test_c_importer_built_with_the_standard_headers(library, tmp_path, root):
    so, md = library
    exe = tmp_path / "importer"
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Werror", "-I", str(HEADERS), "-o", str(exe),
                    str(root / "tests" / "c" / "importer.c"), "-ldl"], check=True)
    var = {v.name: v for v in md.modelVariables}
    # Set the first Real input, read an output that integrates it.
    vr_in = next(v.valueReference for v in md.modelVariables if v.causality == "input" and v.type == "Real")
    r = subprocess.run([str(exe), str(so), md.guid, str(vr_in), str(var["chargeDrawn"].valueReference)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert " 0 failed" in r.stdout
