import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(Path(__file__).parent))

from scenarios import SCENARIOS  # noqa: E402

def fmu_path(name):
    path = ROOT / "build" / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/package.sh first (scripts/test.sh does)")
    return str(path)

@pytest.fixture(scope="session")
def root():
    return ROOT

@pytest.fixture(scope="session")
def battery_fmu():
    return fmu_path("Battery")

@pytest.fixture(scope="session")
def motor_fmu():
    return fmu_path("Motor")

@pytest.fixture(params=sorted(SCENARIOS), scope="session")
def scenario(request):
    return request.param, fmu_path(request.param), SCENARIOS[request.param]
