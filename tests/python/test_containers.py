"""The composite cars as single FMUs (build/containers/, built by fmucontainer from our system
files, see powertrain_tools.container): each passes fmpy's validation, exposes the components'
outputs and parameters with the system's values, and gives libcosim's run of the same system
file at the same step to 1e-6 relative."""
import io
from contextlib import redirect_stdout

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from powertrain_tools import container, ssp

SYSTEMS = [f"ElectricCar{k}" for k in range(1, 7)] + [f"HybridCar{k}" for k in range(1, 6)] + ["HybridCar4-TMK0175-100"]
NAMES = ["chassis.distance", "chassis.speed", "battery.SOC", "battery.energyChemical"]


def paths(root, name):
    fmu, system = root / "build" / "containers" / f"{name}.fmu", root / "build" / "ssp" / f"{name}.ssp"
    if not fmu.exists():
        pytest.fail(f"{fmu} is missing: run scripts/package.sh first (scripts/test.sh does)")
    return str(fmu), system


@pytest.mark.parametrize("name", SYSTEMS)
def test_a_container_is_the_system_as_one_fmu(root, name):
    fmu, system = paths(root, name)
    assert validate_fmu(fmu) == []
    md = read_model_description(fmu)
    variables = {v.name: v for v in md.modelVariables}
    # a linked port is the container's local, any other connector an output, of the same name
    assert all(variables[n].causality in ("output", "local") for n in NAMES)
    assert any(v.causality == "output" for v in md.modelVariables)
    # every SSV value is the exposed parameter's start value
    exposed = 0
    for comp, ps in ssp.parameter_sets(system).items():
        for pname, kind, text in ps:
            v = variables.get(f"{comp.lower()}.{pname}")
            if v is None:
                continue
            exposed += 1
            want = {"Real": float, "Integer": int, "Boolean": lambda t: t == "true"}[kind](text)
            got = {"Real": float, "Integer": int, "Boolean": lambda t: t in ("true", "1", True)}[kind](v.start)
            assert got == want, (comp, pname, v.start, text)
    assert exposed >= 8
    step, stop = container.step_of(system), 60.0
    with redirect_stdout(io.StringIO()):
        r = simulate_fmu(fmu, stop_time=stop, output_interval=1.0, output=NAMES)
    _, lc = ssp.run_libcosim(system, step, stop, NAMES)
    # fmucontainer gives the components their linked inputs only before the first step, not in
    # initialization mode as libcosim does; our FMUs start alike either way (the Motor's armature
    # starts at the speed it has when the first step begins), so every container is held to 1e-6
    tolerance = 1e-6
    for n in NAMES:
        a, b = np.array(r[n][1:]), np.array(lc[n])
        assert a.shape == b.shape, n
        assert np.abs(a - b).max() <= tolerance * max(np.abs(b).max(), 1e-12), (n, a[-1], b[-1])
    assert lc["chassis.distance"][-1] > 50.0, "the car drove (95 m in the first minute of the NEDC)"
