#!/usr/bin/env python3
"""Python call overhead of one TANGO controller step and of one Navigator step, each
against the same step in a C++ loop.

Same inputs, same process, same objects: a robot-camera view of a generated house at the
easy start of an episode. The C++ numbers are TangoController.time_steps and
Navigator.time_steps (C++ loops over the same arrays, no Python in them); the Python
numbers time `.step(...)` from a Python loop.

- controller: depth, gt traversable mask and gt-metric goal mask; alone and with the debug
  arrays read back as numpy; a 16x12 view shows the absolute per-call cost in microseconds.
- navigator: the whole step from the frame (float32 metres, used in place, and uint16
  millimetres, converted in C++) with the gt-metric source (navmesh geodesics through
  tango.eval.NavMeshOracle, in C++) and the classical no-gt source (classical map of the
  episode's teach run).

Medians of --repetitions runs of --steps steps, interleaved so drift on a shared machine
hits every variant alike.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--part controller|navigator]
"""
import argparse
import statistics
import time
from types import SimpleNamespace

import numpy as np

import tango
from tango import control, perception, sim, topomap


def episode(seed):
    house = sim.HouseConfig(min_rooms=3, max_rooms=3)
    w = SimpleNamespace(scene=sim.generate_house(seed, house))
    w.navmesh = sim.NavMesh.build(w.scene)
    w.renderer = sim.Renderer(w.scene)
    ref = sim.SceneRef(house_seed=seed)
    ref.house = house
    w.ep = sim.generate_episodes(w.scene, w.navmesh, w.renderer, ref, "bench", 1, seed)[0]
    w.start = w.ep.start(sim.Difficulty.EASY)
    w.pose = w.ep.teach_poses[w.start.index]
    w.obs = w.renderer.render(w.pose, w.ep.robot_camera)
    return w


def medians(rows):
    return [statistics.median(r[i] for r in rows) for i in range(len(rows[0]))]


def loop(step, steps):
    t0 = time.perf_counter()
    for _ in range(steps):
        step()
    return (time.perf_counter() - t0) / steps


def controller_table(a, w):
    cam, obs = w.ep.robot_camera, w.obs
    trav = perception.Traversability(perception.PerceptionConfig(), cam, w.scene).traversable(obs)
    mask = topomap.gt_metric_goal_mask(obs.instances, obs.depth, tango.Intrinsics.from_config(cam), w.pose,
                                       cam.height_m, w.navmesh, w.ep.goal_position)
    ctl = control.TangoController(control.TangoControllerConfig(), cam)
    args = (obs.depth, trav, mask.costs)
    first = ctl.step(*args)
    print(f"controller: {cam.width}x{cam.height} view, acting {first.acting.name}, "
          f"{len(first.tango.cells)} path cells; {a.repetitions} x {a.steps} steps")

    def read(out):
        return (out.command.yaw_rad, out.tango.cost, out.tango.cells, out.tango.path)

    # A tiny 16x12 view isolates the per-call cost (argument and result conversion).
    tiny_ctl = control.TangoController(control.TangoControllerConfig(), tango.CameraConfig(width=16, height=12))
    tiny = tuple(x[::20, ::20].copy() for x in args)
    rows = [(ctl.time_steps(*args, repeats=a.steps), loop(lambda: ctl.step(*args), a.steps),
             loop(lambda: read(ctl.step(*args)), a.steps), tiny_ctl.time_steps(*tiny, repeats=a.steps * 10),
             loop(lambda: tiny_ctl.step(*tiny), a.steps * 10)) for _ in range(a.repetitions)]
    cpp, py, py_read, tiny_cpp, tiny_py = medians(rows)
    print(f"{'variant':<40}{'median us/step':>16}{'overhead':>11}")
    print(f"{'C++ loop (time_steps)':<40}{cpp * 1e6:>16.1f}{'':>11}")
    for name, t in (("Python step()", py), ("Python step() + read debug arrays", py_read)):
        print(f"{name:<40}{t * 1e6:>16.1f}{(t / cpp - 1) * 100:>10.1f}%")
    print(f"{'C++ loop, 16x12 view':<40}{tiny_cpp * 1e6:>16.1f}{'':>11}")
    print(f"{'Python step(), 16x12 view':<40}{tiny_py * 1e6:>16.1f}{(tiny_py - tiny_cpp) * 1e6:>9.1f}us")


def navigators(w):
    """(name, navigator, simulator extras of each frame) per goal source."""
    gt = tango.NavigatorConfig(goal_source="gt-metric")
    gt.camera, gt.perception = w.ep.robot_camera, perception.perception_preset("gt")
    oracle = tango.eval.NavMeshOracle(w.navmesh, w.ep.goal_position)
    yield ("gt-metric", tango.Navigator(gt, None, tango.NavGoal.instance(w.ep.goal_instance_id), categories=w.scene,
                                        geodesic=oracle), dict(instances=w.obs.instances, pose=w.pose))
    teach = sim.render_teach_run(w.renderer, w.ep)
    classical = perception.perception_preset("classical")
    meta = topomap.MapMetadata()
    meta.camera, meta.perception = w.ep.teach_camera, classical
    tmap = topomap.build_map(teach, perception.Segmenter(classical, w.ep.teach_camera),
                             perception.SegmentMatcher(classical, w.ep.teach_camera), topomap.MapBuildConfig(), meta)
    cfg = tango.NavigatorConfig(goal_source="topological")
    cfg.camera, cfg.perception = w.ep.robot_camera, classical
    last = tmap.image_count - 1
    goal = tango.NavGoal.image_mask(last, teach[last].instances == w.ep.goal_instance_id)
    yield "classical no-gt", tango.Navigator(cfg, tango.NavMap(tmap), goal, start_image=w.start.index), {}


def navigator_table(a, w):
    steps = max(1, a.steps // 5)  # a Navigator step costs milliseconds, not microseconds
    obs = w.obs
    depth_mm = np.round(obs.depth * 1000).astype(np.uint16)
    print(f"navigator: {obs.rgb.shape[1]}x{obs.rgb.shape[0]} frame; {a.repetitions} x {steps} steps")
    print(f"{'goal source':<18}{'variant':<30}{'median ms/step':>16}{'overhead':>10}")
    for name, nv, extra in navigators(w):
        nv.step(obs.rgb, depth=obs.depth, **extra)  # warm: features, caches
        rows = [(nv.time_steps(obs.rgb, obs.depth, repeats=steps, **extra),
                 loop(lambda: nv.step(obs.rgb, depth=obs.depth, **extra), steps),
                 loop(lambda: nv.step(obs.rgb, depth=depth_mm, **extra), steps)) for _ in range(a.repetitions)]
        cpp, py, py_mm = medians(rows)
        print(f"{name:<18}{'C++ loop (time_steps)':<30}{cpp * 1e3:>16.3f}{'':>10}")
        print(f"{name:<18}{'Python step(), float32 m':<30}{py * 1e3:>16.3f}{(py / cpp - 1) * 100:>9.1f}%")
        print(f"{name:<18}{'Python step(), uint16 mm':<30}{py_mm * 1e3:>16.3f}{(py_mm / cpp - 1) * 100:>9.1f}%")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--part", choices=["controller", "navigator", "all"], default="all")
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repetitions", type=int, default=5)
    ap.add_argument("--seed", type=int, default=3)
    a = ap.parse_args()
    w = episode(a.seed)
    if a.part in ("controller", "all"):
        controller_table(a, w)
    if a.part in ("navigator", "all"):
        navigator_table(a, w)


if __name__ == "__main__":
    main()
