import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(Path(__file__).parent))

@pytest.fixture(scope="session")
def root():
    return ROOT

@pytest.fixture(scope="session")
def battery_fmu():
    path = ROOT / "build" / "Battery.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/package.sh first (scripts/test.sh does)")
    return str(path)
