"""DDP pre-training (torchrun, gloo on CPU): 2 processes of batch b take the same steps as 1 process of batch 2b.

The test launches this file itself as the worker script: ``python -m torch.distributed.run
--standalone --nproc_per_node 2 tests/test_ddp.py OUT`` (see ``_worker`` at the bottom).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from scorp_sumo.planner import get_preset
from scorp_sumo.train import SyntheticSceneDataset, TrainConfig, train
from scorp_sumo.train.pretrain import _batches, _global_batches

from conftest import TINY_PLANNER

TINY = get_preset("small", **TINY_PLANNER)
STEPS, BATCH, WORLD = 3, 4, 2  # BATCH: scenes per step and process


def run_config(out: Path, batch_size: int) -> TrainConfig:
    return TrainConfig(steps=STEPS, batch_size=batch_size, lr=2e-3, warmup_steps=5, decay_every=1000, out=str(out),
                       checkpoint_every=1000, log_every=1, normalizer_batches=2, synthetic_batches=50, device="cpu")


def _gloo() -> bool:
    import torch.distributed as dist

    return dist.is_available() and dist.is_gloo_available()


def test_rank_slices_make_the_global_batch() -> None:
    """Map-style and plain iterable data: the ranks' slices of a step are that step's global batch, from any start."""
    data = SyntheticSceneDataset(TINY, BATCH * WORLD, 6, seed=3)
    for source in (data, [data[i] for i in range(len(data))]):
        for start in (0, 4):  # 4: a resumed run, fast-forwarded; the iterable one wraps around after item 5
            shares = [_batches(source, start, rank, WORLD) for rank in range(WORLD)]
            for step, whole in zip(range(start, start + 4), _global_batches(source, start), strict=False):
                parts = [next(s) for s in shares]
                assert all(p.agent_valid.shape[0] == BATCH for p in parts)
                expected = data[step % len(data)]
                assert torch.equal(torch.cat([p.target_pose for p in parts]), expected.target_pose)
                assert torch.equal(whole.target_pose, expected.target_pose)


@pytest.mark.skipif(not _gloo(), reason="torch.distributed with the gloo backend is not available")
def test_two_processes_match_one_with_double_batch(tmp_path: Path) -> None:
    # The two halves of the global batches hold different numbers of valid elements, so a per-rank
    # masked mean averaged by DDP would differ from the global one.
    data = SyntheticSceneDataset(TINY, BATCH * WORLD, 50, seed=0)
    counts = [[int((c.target_valid & c.agent_valid[..., None]).sum()) for c in (ctx.index(slice(0, BATCH)),
                                                                                ctx.index(slice(BATCH, None)))]
              for ctx in (data[i] for i in range(STEPS))]
    assert any(a != b for a, b in counts), counts

    ddp_out = tmp_path / "ddp"
    env = {k: v for k, v in os.environ.items() if k not in ("WORLD_SIZE", "RANK", "LOCAL_RANK", "MASTER_ADDR",
                                                            "MASTER_PORT")}
    env.update(OMP_NUM_THREADS="1", PYTHONPATH=os.pathsep.join(filter(None, [str(Path(__file__).parents[1]),
                                                                            env.get("PYTHONPATH")])))
    if sys.platform.startswith("linux"):
        env.setdefault("GLOO_SOCKET_IFNAME", "lo")
    command = [sys.executable, "-m", "torch.distributed.run", "--standalone", f"--nproc_per_node={WORLD}",
               __file__, str(ddp_out)]
    done = subprocess.run(command, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        single = train(run_config(tmp_path / "single", BATCH * WORLD), planner_config=TINY, quiet=True)
    finally:
        torch.set_num_threads(threads)

    ddp_losses = [torch.load(ddp_out / f"losses{rank}.pt") for rank in range(WORLD)]
    print(f"losses: 1 process, batch {BATCH * WORLD}: {single.losses}; {WORLD} processes, batch {BATCH}: "
          f"{ddp_losses[0]}")
    assert len(single.losses) == STEPS
    assert ddp_losses[1] == ddp_losses[0]  # every rank reports the global loss
    assert ddp_losses[0] == pytest.approx(single.losses, rel=1e-5, abs=1e-6)
    a = torch.load(single.checkpoint, weights_only=True)
    b = torch.load(ddp_out / "last.pt", weights_only=True)
    assert a["step"] == b["step"] == STEPS
    assert all(torch.equal(torch.as_tensor(a["normalizer"][k]), torch.as_tensor(b["normalizer"][k]))
               for k in ("mean", "std"))  # every rank fitted the single process's normalizer
    worst = max((a["model"][k].float() - b["model"][k].float()).abs().max().item() for k in a["model"])
    print(f"largest weight difference after {STEPS} steps: {worst:.2e}")
    assert set(a["model"]) == set(b["model"]) and worst <= 1e-5
    assert torch.equal(a["rng"][0], b["rng"][0])  # the noise generator ends in the same state


def _worker(out: Path) -> None:
    """One torchrun process: train with BATCH scenes per process, keep this rank's losses."""
    torch.set_num_threads(1)
    rank = int(os.environ["RANK"])
    result = train(run_config(out, BATCH), planner_config=TINY, quiet=True)
    torch.save(result.losses, out / f"losses{rank}.pt")


if __name__ == "__main__":
    _worker(Path(sys.argv[1]))
