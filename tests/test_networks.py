"""Random demonstration networks from SUMO's own tools, and the split of training and held-out data by network."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from scorp_sumo.planner import get_preset
from scorp_sumo.train.data import BundleDataset, bundle_folders
from scorp_sumo.train.generate import GenerateConfig, generate
from scorp_sumo.train.networks import NetworkSpec, build_scenario, net_digest, network_split, split_networks


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> tuple[list[Path], list[Path]]:
    root = tmp_path_factory.mktemp("networks")
    train, held = split_networks(3, 3)
    return [build_scenario(s, root) for s in train], [build_scenario(s, root) for s in held]


def test_split_is_disjoint_by_network(built: tuple[list[Path], list[Path]], tmp_path: Path) -> None:
    train, held = built
    split = network_split(train, held)
    train_nets = {r["net_sha1"] for r in split["train"]}
    assert len(train_nets) == 3 and not train_nets & {r["net_sha1"] for r in split["held_out"]}
    # Seeds: every held-out one after every training one, each family on both sides.
    specs_train, specs_held = split_networks(7, 5)
    assert max(s.seed for s in specs_train) < min(s.seed for s in specs_held)
    assert {s.family for s in specs_train} == {s.family for s in specs_held} == {"grid", "spider", "random"}
    # The same network under another name (a copy) is caught by its digest, whatever the file's comments.
    copy = tmp_path / "copy"
    copy.mkdir()
    for f in train[0].parent.iterdir():
        text = f.read_text()
        (copy / f.name).write_text(re.sub(r"<!--.*?-->", "<!-- copied -->", text, count=1, flags=re.S))
    assert net_digest(copy / train[0].name) == net_digest(train[0])
    with pytest.raises(ValueError, match="also a training network"):
        network_split(train, [held[0], copy / train[0].name])


def test_generated_networks_differ_and_drive(built: tuple[list[Path], list[Path]], tmp_path: Path) -> None:
    train, held = built
    assert len({net_digest(c) for c in train + held}) == 6  # six different networks
    # Demand with driver imperfection, rebuilt the same from the same seed.
    vtypes = (train[0].parent / "vtypes.add.xml").read_text()
    assert all(float(s) > 0 for s in re.findall(r'sigma="([0-9.]+)"', vtypes))
    again = build_scenario(NetworkSpec("grid", 0), tmp_path)
    assert net_digest(again) == net_digest(train[0])
    # SUMO drives every one of them, and the windows become training scenes.
    names = generate(train + held, tmp_path / "demos", GenerateConfig(windows=6, windows_per_run=1, warmup_s=30.0),
                     progress=False)
    assert len(names) == 6
    data = BundleDataset(bundle_folders(tmp_path / "demos"), get_preset("small"))
    assert len(data) == 6 and all(bool(data[i].agent_controlled.any()) for i in range(len(data)))
