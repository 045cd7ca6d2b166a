"""Plans of a fixed tiny planner (weights, normaliser) and padded scene, as planned by the code of the
checkout this runs in: tests/data/reference_plans.pt, which `tests/test_planner.py` replans with today's
code. The stored file was made by commit eb03ed9, before the planning speed-ups of f01e12a; remake it
only where a change is meant to change plans.

    python scripts/make_reference_plans.py tests/data/reference_plans.pt
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from scorp_sumo.dynamics import ControlNormalizer
from scorp_sumo.planner import Planner, get_preset
from scorp_sumo.train import SyntheticSceneDataset

from conftest import TINY_PLANNER

torch.set_num_threads(1)
cfg = get_preset("small", **TINY_PLANNER)
torch.manual_seed(0)
planner = Planner(cfg, normalizer=ControlNormalizer(torch.tensor([0.1, 0.0]), torch.tensor([1.0, 0.2])))
with torch.no_grad():
    for p in planner.parameters():
        p.add_(torch.randn_like(p) * 0.05)
planner.eval()
ctx = SyntheticSceneDataset(cfg, 2, 1, seed=3)[0]
ctx.agent_valid[1, -1] = False
ctx.map_valid[1, 5:] = False
out = planner.plan(ctx, 3, torch.Generator().manual_seed(7), return_chain=True, sample_sigma_min=0.2)
torch.save({"config": cfg.to_dict(), "model": planner.model.state_dict(), "normalizer": planner.normalizer.to_dict(),
            "context": {f.name: getattr(ctx, f.name) for f in dataclasses.fields(ctx)},
            "states": out.states, "log_probs": out.log_probs}, sys.argv[1])
print(f"wrote {sys.argv[1]}")
