"""Soak test: many short episodes through the Gymnasium env, resetting and branching, and whether the
process's resources stay flat.

    python scripts/soak.py --episodes 1000

Cycles over scenarios of three kinds: a converted WOMD-format bundle, plain SUMO scenarios of
networks/sumo (flows, persons, actuated lights), and one whose route breaks mid-episode (a SUMO error:
the episode must end with ``info["SimulationError"]`` and the next reset start cleanly). Each episode
resets, steps random control chunks and, every other step, branches G candidates in forked copies of the
simulation (`CoSim.branch`). Every --every episodes it prints resident memory, open file descriptors,
live child processes, and files under the process's own temporary folder (SUMO logs, state files), then
a verdict: growth after warm-up (the first report) within the tolerances.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def resources(temp: Path) -> dict[str, float]:
    """RSS (MiB), open fds, live (non-zombie) children, files under ``temp``."""
    with open("/proc/self/status") as f:
        rss = next(int(line.split()[1]) for line in f if line.startswith("VmRSS")) / 1024
    me, children = os.getpid(), 0
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                fields = Path(f"/proc/{entry}/stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            children += int(fields[1]) == me and fields[0] != "Z"
    files = sum(len(names) for _, _, names in os.walk(temp))
    return {"rss_mib": rss, "fds": len(os.listdir("/proc/self/fd")), "children": children, "temp_files": files}


def broken_scenario(folder: Path) -> Path:
    """grid_actuated with one vehicle whose route does not connect, departing 1 s into the episode."""
    grid = ROOT / "networks/sumo/grid_actuated"
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "broken.rou.xml").write_text(
        '<routes>\n    <vehicle id="broken" depart="21.0"><route edges="A0A1 C2C1"/></vehicle>\n</routes>\n')
    cfg = folder / "broken.sumocfg"
    cfg.write_text(f'<configuration>\n  <input>\n    <net-file value="{grid / "grid_actuated.net.xml"}"/>\n'
                   f'    <route-files value="{grid / "grid_actuated.rou.xml"},{folder / "broken.rou.xml"}"/>\n'
                   '  </input>\n</configuration>\n')
    return cfg


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--every", type=int, default=100, help="episodes between reports")
    parser.add_argument("--episode-seconds", type=float, default=2.0)
    parser.add_argument("--candidates", type=int, default=3, help="G of each branch")
    parser.add_argument("--rss-tolerance-mib", type=float, default=50.0)
    args = parser.parse_args()

    temp = Path(tempfile.mkdtemp(prefix="scorp-soak-"))
    os.environ["TMPDIR"] = str(temp)  # every temporary file of this process and of SUMO lands here
    tempfile.tempdir = str(temp)

    import numpy as np

    from converters.convert import Configs, convert_all
    from scorp_sumo.rl.gym_env import GymConfig, ScorpGymEnv
    from scorp_sumo.scene import SceneConfig
    from scorp_sumo.sim.cosim import SimConfig
    from scorp_sumo.sim.env import EnvConfig

    work = Path(tempfile.mkdtemp(prefix="scenarios-"))  # inside the temp folder: a constant count
    (outcome,) = convert_all([ROOT / "networks/womd/four_way.tfrecord"], work / "bundles", Configs())
    scenarios = [str(work / "bundles" / outcome.folder),
                 *(str(ROOT / f"networks/sumo/{n}/{n}.sumocfg") for n in ("random_mixed", "grid_actuated", "merge")),
                 str(broken_scenario(work / "broken"))]
    sim = SimConfig(max_cavs=4, polyline_points=10, episode_seconds=args.episode_seconds)
    config = GymConfig(env=EnvConfig(sim=sim,
                                     scene=SceneConfig(num_agents=8, num_polylines=32, points_per_polyline=10,
                                                       num_lights=4)))
    rng = np.random.default_rng(0)
    env: ScorpGymEnv | None = None
    current = ""
    errors = branches = steps = 0
    reports: list[tuple[int, dict[str, float]]] = []
    tick = time.perf_counter()
    print(f"soak: {args.episodes} episodes over {len(scenarios)} scenarios, temp folder {temp}", flush=True)
    for episode in range(1, args.episodes + 1):
        scenario = scenarios[(episode - 1) % len(scenarios)]
        if scenario != current:  # one libsumo per process: the previous scenario's simulation closes first
            if env is not None:
                env.close()
            env, current = ScorpGymEnv(scenario, config), scenario
        env.reset(seed=episode)
        over = False
        while not over:
            if steps % 2 == 0:
                current_states, _ = env.env.sim.cav_states()
                plans = np.repeat(current_states[None, :, None], args.candidates, 0).repeat(5, 2)
                plans[..., 3] = rng.uniform(0, 1, (args.candidates, 1, 1))  # standing still, creeping
                env.env.sim.branch(plans)
                branches += 1
            _, _, terminated, truncated, info = env.step(env.action_space.sample() * 0.2)
            steps += 1
            errors += "SimulationError" in info
            over = terminated or truncated
        if episode % args.every == 0 or episode == args.episodes:
            figures = resources(temp)
            reports.append((episode, figures))
            print(f"episode {episode:5d}: RSS {figures['rss_mib']:.1f} MiB, fds {figures['fds']}, children "
                  f"{figures['children']}, temp files {figures['temp_files']} | {steps} steps, {branches} branches, "
                  f"{errors} SUMO errors, {time.perf_counter() - tick:.0f} s", flush=True)
    if env is not None:
        env.close()
    (first_episode, first), (last_episode, last) = reports[0], reports[-1]
    growth = {k: last[k] - first[k] for k in first}
    flat = (growth["rss_mib"] <= args.rss_tolerance_mib and growth["fds"] <= 0 and last["children"] == 0
            and growth["temp_files"] <= 0)
    print(f"growth from episode {first_episode} to {last_episode}: RSS {growth['rss_mib']:+.1f} MiB (tolerance "
          f"{args.rss_tolerance_mib:g}), fds {growth['fds']:+d}, children {last['children']} live, temp files "
          f"{growth['temp_files']:+d} -> {'flat' if flat else 'GROWING'}")
    raise SystemExit(0 if flat else 1)


if __name__ == "__main__":
    main()
