from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# A planner far smaller than the `small` preset, for fast tests of the machinery.
TINY_PLANNER = dict(name="tiny", num_agents=4, num_polylines=24, num_points=10, num_lights=2, plan_steps=20, dim=32,
                    heads=2, encoder_layers=1, encoder_knn=12, denoiser_rounds=1, cross_knn=12, mixer_tokens=8,
                    mixer_token_hidden=16, mixer_channel_hidden=32)
REAL_WOMD = ROOT.parent / "shared" / "womd" / "motion_data_one_scenario.tfrecord"
BUNDLED_WOMD = ROOT / "networks" / "womd"


@pytest.fixture(scope="session")
def real_record() -> Path:
    """The real WOMD record beside the project; tests using it skip where it is absent."""
    if not REAL_WOMD.is_file():
        pytest.skip(f"real WOMD record not found at {REAL_WOMD}")
    return REAL_WOMD


@pytest.fixture(scope="session")
def real_bundle(tmp_path_factory: pytest.TempPathFactory, real_record: Path) -> Path:
    """The real record converted once per session (tests read it, none writes into it)."""
    from converters.convert import Configs, convert_all

    out = tmp_path_factory.mktemp("real-bundle")
    (outcome,) = convert_all([real_record], out, Configs())
    assert outcome.status == "converted", outcome.message
    return out / outcome.folder


@pytest.fixture(scope="session")
def four_way_bundle(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The bundled four-way record converted once per session without the SUMO check (tests read it only)."""
    from converters.convert import Configs, ConvertConfig, convert_all

    out = tmp_path_factory.mktemp("four-way-bundle")
    (outcome,) = convert_all([BUNDLED_WOMD / "four_way.tfrecord"], out, Configs(convert=ConvertConfig(check_seconds=0)))
    assert outcome.status == "converted", outcome.message
    return out / outcome.folder


@pytest.fixture(scope="module")
def one_thread():
    """One intra-op torch thread: on a shared 2-core machine, OpenMP spin-waiting makes 2 threads ~10x slower."""
    import torch

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


@pytest.fixture
def unwritable_folder(tmp_path: Path):
    """An existing folder nobody can create files in, this user included: read-only by its mode, or, for root
    (whom modes do not stop), immutable (chattr +i). Fails where neither holds, rather than passing untested."""
    import os
    import shutil
    import subprocess

    folder = tmp_path / "read-only"
    folder.mkdir()
    immutable = os.geteuid() == 0 and shutil.which("chattr") is not None
    if immutable:
        subprocess.run(["chattr", "+i", str(folder)], check=True, capture_output=True)
    else:
        folder.chmod(0o500)
    try:
        try:
            (folder / "probe").touch()
        except OSError:
            pass
        else:
            pytest.fail(f"{folder}: could not make it unwritable for this user")
        yield folder
    finally:
        if immutable:
            subprocess.run(["chattr", "-i", str(folder)], check=True, capture_output=True)
        else:
            folder.chmod(0o700)
