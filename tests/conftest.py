from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
REAL_WOMD = ROOT.parent / "shared" / "womd" / "motion_data_one_scenario.tfrecord"
BUNDLED_WOMD = ROOT / "networks" / "womd"


@pytest.fixture(scope="session")
def real_record() -> Path:
    """The real WOMD record beside the project; tests using it skip where it is absent."""
    if not REAL_WOMD.is_file():
        pytest.skip(f"real WOMD record not found at {REAL_WOMD}")
    return REAL_WOMD
