#!/usr/bin/env python3
"""Python call overhead of one TANGO controller step vs the same step in a C++ loop.

Same inputs, same process, same controller: a robot-camera view of a generated house
(depth, gt traversable mask, gt-metric goal mask). The C++ number is
TangoController.time_steps (a C++ loop of steps over the same arrays, no Python in it);
the Python numbers time `controller.step(...)` from a Python loop, alone and with the
debug arrays read back as numpy; a 16x12 view shows the absolute per-call cost in
microseconds. Medians of --repetitions runs of --steps steps.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py
"""
import argparse
import statistics
import time

import tango
from tango import control, perception, sim, topomap


def inputs(seed):
    house = sim.HouseConfig(min_rooms=3, max_rooms=3)
    scene = sim.generate_house(seed, house)
    navmesh = sim.NavMesh.build(scene)
    renderer = sim.Renderer(scene)
    ref = sim.SceneRef(house_seed=seed)
    ref.house = house
    ep = sim.generate_episodes(scene, navmesh, renderer, ref, "bench", 1, seed)[0]
    cam, pose = ep.robot_camera, ep.start_pose(sim.Difficulty.EASY)
    obs = renderer.render(pose, cam)
    trav = perception.Traversability(perception.PerceptionConfig(), cam, scene).traversable(obs)
    mask = topomap.gt_metric_goal_mask(obs.instances, obs.depth, tango.Intrinsics.from_config(cam), pose,
                                       cam.height_m, navmesh, ep.goal_position)
    return cam, obs.depth, trav, mask.costs


def python_loop(ctl, args, steps, read_outputs):
    t0 = time.perf_counter()
    for _ in range(steps):
        out = ctl.step(*args)
        if read_outputs:
            _ = (out.command.yaw_rad, out.tango.cost, out.tango.cells, out.tango.path)
    return (time.perf_counter() - t0) / steps


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repetitions", type=int, default=5)
    ap.add_argument("--seed", type=int, default=3)
    a = ap.parse_args()
    cam, depth, trav, goal = inputs(a.seed)
    ctl = control.TangoController(control.TangoControllerConfig(), cam)
    args = (depth, trav, goal)
    first = ctl.step(*args)
    print(f"inputs: {depth.shape[1]}x{depth.shape[0]} view, acting {first.acting.name}, "
          f"{len(first.tango.cells)} path cells; {a.repetitions} x {a.steps} steps")
    # A tiny 16x12 view isolates the per-call cost (argument and result conversion).
    tiny_cam = tango.CameraConfig(width=16, height=12)
    tiny_ctl = control.TangoController(control.TangoControllerConfig(), tiny_cam)
    tiny = tuple(x[::20, ::20].copy() for x in args)
    rows = []
    for _ in range(a.repetitions):  # interleaved so drift hits every variant alike
        rows.append((ctl.time_steps(*args, repeats=a.steps), python_loop(ctl, args, a.steps, False),
                     python_loop(ctl, args, a.steps, True), tiny_ctl.time_steps(*tiny, repeats=a.steps * 10),
                     python_loop(tiny_ctl, tiny, a.steps * 10, False)))
    cpp, py, py_read, tiny_cpp, tiny_py = (statistics.median(r[i] for r in rows) for i in range(5))
    print(f"{'variant':<40}{'median us/step':>16}{'overhead':>11}")
    print(f"{'C++ loop (time_steps)':<40}{cpp * 1e6:>16.1f}{'':>11}")
    for name, t in (("Python step()", py), ("Python step() + read debug arrays", py_read)):
        print(f"{name:<40}{t * 1e6:>16.1f}{(t / cpp - 1) * 100:>10.1f}%")
    print(f"{'C++ loop, 16x12 view':<40}{tiny_cpp * 1e6:>16.1f}{'':>11}")
    print(f"{'Python step(), 16x12 view':<40}{tiny_py * 1e6:>16.1f}{(tiny_py - tiny_cpp) * 1e6:>9.1f}us")


if __name__ == "__main__":
    main()
