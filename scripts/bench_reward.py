"""Cost of the planning reward for G candidates x A controlled agents x H steps (+ B background agents), one core.

    /root/venv/bin/python scripts/bench_reward.py [--net NET.net.xml] [--repeat 30]

The drivable area comes from a real converted network where one is given or found under
/tmp/bench_bundles (`scorp convert <record> --out /tmp/bench_bundles`), else from a generated grid
of roads. Agents follow chained lane shapes of that net; candidates differ by lateral offsets.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):  # numpy single-threaded: set before import
    os.environ[_var] = "1"

import argparse  # noqa: E402
import glob  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import shapely  # noqa: E402
import torch  # noqa: E402

from scorp_sumo.metrics import (  # noqa: E402
    KinematicsConfig,
    OffroadMap,
    RewardConfig,
    Routes,
    fast_planning_reward,
    infeasible_steps,
    overlaps_any,
    planning_reward,
)

TARGET_MS = 20.0


def net_routes(path: str, count: int, rng: np.random.Generator) -> tuple[shapely.Geometry, list[np.ndarray]]:
    """Drivable area of a SUMO net and ``count`` route centrelines (~150 m of chained lane shapes)."""
    import sumolib

    from converters.geometry.drivable import drivable_area

    net = sumolib.net.readNet(path, withInternal=True)
    lanes = [lane for edge in net.getEdges() if not edge.isSpecial() for lane in edge.getLanes()]
    routes = []
    while len(routes) < count:
        lane = lanes[rng.integers(len(lanes))]
        pts = list(lane.getShape())
        length = lane.getLength()
        while length < 150:
            nxt = [c.getToLane() for c in lane.getOutgoing()]
            if not nxt:
                break
            lane = nxt[rng.integers(len(nxt))]
            pts += list(lane.getShape())[1:]
            length += lane.getLength()
        if length >= 80:
            routes.append(np.array(pts))
    return drivable_area(net), routes


def grid_routes(count: int, rng: np.random.Generator) -> tuple[shapely.Geometry, list[np.ndarray]]:
    """Fallback: a 4 x 4 grid of 7 m wide roads, 200 m apart; routes along them, points every 0.5 m."""
    lines = [shapely.LineString([(x, -50), (x, 650)]) for x in range(0, 601, 200)]
    lines += [shapely.LineString([(-50, y), (650, y)]) for y in range(0, 601, 200)]
    area = shapely.union_all([ln.buffer(3.5, cap_style="flat") for ln in lines])
    routes = []
    for _ in range(count):
        c = rng.integers(4) * 200.0
        t = np.arange(0.0, 300.0, 0.5) + rng.uniform(0, 300)
        fixed = np.full_like(t, c)
        routes.append(np.column_stack([fixed, t] if rng.random() < 0.5 else [t, fixed]))
    return area, routes


def along(route: np.ndarray, s: np.ndarray, offset: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points at arc lengths ``s`` (...) shifted ``offset`` (...) to the left, and the route heading there."""
    d = np.diff(route, axis=0)
    seg = np.hypot(d[:, 0], d[:, 1])
    cum = np.r_[0.0, np.cumsum(seg)]
    k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
    u = d[k] / seg[k][..., None]
    xy = route[k] + (s - cum[k])[..., None] * u + offset[..., None] * np.stack([-u[..., 1], u[..., 0]], axis=-1)
    return xy, np.arctan2(u[..., 1], u[..., 0])


def scene(area: shapely.Geometry, routes: list[np.ndarray], g: int, a: int, b: int, h: int,
          rng: np.random.Generator) -> dict:
    """Controlled states (G, A, T, 4) along the first A routes, background states (B, 4) on the others."""
    t = np.arange(h + 1) * 0.1
    placed: list[np.ndarray] = []

    def start(route: np.ndarray) -> float:
        """An arc length on ``route`` whose point is at least 8 m from every agent placed so far."""
        for _ in range(100):
            s0 = rng.uniform(0, 60)
            xy, _ = along(route, np.array(s0), np.array(0.0))
            if all(np.hypot(*(xy - q)) >= 8 for q in placed):
                break
        placed.append(xy)
        return s0

    ctrl = np.zeros((g, a, h + 1, 4))
    for i in range(a):
        v = rng.uniform(5, 15)
        s = start(routes[i]) + v * t[None] + rng.normal(0, 0.3, (g, 1)) * t[None] ** 2  # (G, T): accelerations differ
        xy, head = along(routes[i], s, rng.normal(0, 0.2, (g, 1)) * t[None])
        ctrl[:, i] = np.concatenate([xy, head[..., None], np.gradient(s, 0.1, axis=-1)[..., None]], axis=-1)
    bg = np.zeros((b, 4))
    for j in range(b):
        xy, head = along(routes[a + j], np.array(start(routes[a + j])), np.array(0.0))
        bg[j] = [*xy, head, rng.uniform(0, 15)]
    size = np.tile([4.8, 2.0], (a, 1))
    return {"ctrl": ctrl, "ctrl_size": size, "bg": bg, "bg_size": np.tile([4.5, 1.9], (b, 1))}


def timed(fn, repeat: int) -> float:
    fn()
    best = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best.append(time.perf_counter() - t0)
    return 1e3 * float(np.median(best))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--net", help="SUMO network (default: /tmp/bench_bundles/*/network.net.xml if present)")
    parser.add_argument("--candidates", type=int, default=10)
    parser.add_argument("--agents", type=int, default=32)
    parser.add_argument("--background", type=int, default=32)
    parser.add_argument("--horizon", type=int, default=40)
    parser.add_argument("--repeat", type=int, default=30)
    args = parser.parse_args()
    torch.set_num_threads(1)
    rng = np.random.default_rng(0)
    net = args.net or next(iter(sorted(glob.glob("/tmp/bench_bundles/*/network.net.xml"))), None)
    count = args.agents + args.background
    area, routes = net_routes(net, count, rng) if net else grid_routes(count, rng)
    print(f"drivable area: {net or 'generated 4x4 road grid'} ({shapely.get_num_coordinates(area)} vertices)")
    t0 = time.perf_counter()
    road = OffroadMap.build(area)
    print(f"OffroadMap.build: {1e3 * (time.perf_counter() - t0):.0f} ms (once per scenario), grid {road.grid.shape}")
    t0 = time.perf_counter()
    route_set = Routes.from_polylines(routes[:args.agents])
    print(f"Routes.from_polylines: {1e3 * (time.perf_counter() - t0):.1f} ms, {route_set.valid.shape[1]} segments "
          f"padded (from {max(len(r) for r in routes[:args.agents]) - 1} before simplification)")
    g, a, b, h = args.candidates, args.agents, args.background, args.horizon
    sc = scene(area, routes, g, a, b, h, rng)
    cfg, kin = RewardConfig(horizon=h), KinematicsConfig()
    # Branch-state inputs, as a co-simulation branch returns them (background at constant velocity here).
    sizes = np.broadcast_to(sc["ctrl_size"][None, :, None], (g, a, h + 1, 2))
    ctrl_boxes = np.concatenate([sc["ctrl"][..., :3], sizes], axis=-1)
    ctrl_valid = np.ones((g, a, h + 1), bool)
    t = np.arange(h + 1) * 0.1
    bgs = sc["bg"]
    heading = np.stack([np.cos(bgs[:, 2]), np.sin(bgs[:, 2])], axis=-1)[:, None]  # (B, 1, 2)
    bg_xy = bgs[:, None, :2] + (bgs[:, 3:4] * t)[..., None] * heading
    bg_boxes = np.concatenate([bg_xy, np.broadcast_to(bgs[:, None, 2:3], (b, h + 1, 1)),
                               np.broadcast_to(sc["bg_size"][:, None], (b, h + 1, 2))], -1)
    bg_boxes = np.ascontiguousarray(np.broadcast_to(bg_boxes, (g, b, h + 1, 5)))
    bg_valid = np.ones((g, b, h + 1), bool)
    speed = sc["ctrl"][..., 3]
    states = sc["ctrl"]
    parts = {
        "SAT (ctrl-ctrl + ctrl-bg)": lambda: overlaps_any(ctrl_boxes[..., 1:, :], ctrl_valid[..., 1:],
                                                          bg_boxes[..., 1:, :], bg_valid[..., 1:]),
        "off-road (4 corners)": lambda: road.boxes_offroad(ctrl_boxes[..., 1:, :], ctrl_valid[..., 1:]),
        "progress (projection)": lambda: route_set.project(ctrl_boxes[..., :2]),
        "kinematics": lambda: infeasible_steps(states, ctrl_valid, kin),
    }
    total = {
        "total, branch-state mode": lambda: planning_reward(ctrl_boxes, speed, ctrl_valid, bg_boxes, bg_valid,
                                                            route_set, road, cfg, kin),
        "total, fast mode (CV background)": lambda: fast_planning_reward(states, sc["ctrl_size"], ctrl_valid, bgs,
                                                                         sc["bg_size"], np.ones(b, bool), route_set,
                                                                         road, cfg, kin),
    }
    st = torch.as_tensor(ctrl_boxes)
    sv = torch.as_tensor(ctrl_valid)
    torch_parts = {
        "SAT torch (ctrl-ctrl)": lambda: overlaps_any(st[..., 1:, :], sv[..., 1:]),
        "progress torch": lambda: route_set.project(st[..., :2]),
        "kinematics torch": lambda: infeasible_steps(torch.as_tensor(states), sv, kin),
    }
    print(f"G={g} candidates x A={a} agents x H={h} steps, B={b} background; median of {args.repeat}, 1 thread")
    for name, fn in {**parts, **total, **torch_parts}.items():
        print(f"  {name:34s} {timed(fn, args.repeat):7.2f} ms")
    ms = timed(total["total, branch-state mode"], args.repeat)
    r = total["total, branch-state mode"]()
    f = total["total, fast mode (CV background)"]()
    print(f"branch-state total {ms:.2f} ms; target {TARGET_MS:.0f} ms; target/measured = {TARGET_MS / ms:.2f}")
    print(f"fast mode equals branch-state mode on these inputs: {np.allclose(r.total, f.total)}; "
          f"R_ENV per candidate: {np.array2string(r.total, precision=2)}")
    print("terms (mean per agent): " + ", ".join(f"{k} {v.mean():.2f}" for k, v in r.terms.items()))


if __name__ == "__main__":
    main()
