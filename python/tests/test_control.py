"""tango.control: the controllers give what `tango control step --json` gives on the same
saved inputs; bad inputs raise tango.Error."""
import json
import subprocess

import numpy as np
import pytest

import tango
from tango import control, perception, topomap

sim = getattr(tango, "sim", None)  # None in a robot build

from conftest import cli_env


@pytest.fixture(scope="module")
def step_inputs(world):
    """Robot-camera depth, gt traversable mask and gt-metric goal mask at the easy start."""
    ep = world.episode
    cam = ep.robot_camera
    pose = ep.start_pose(sim.Difficulty.EASY)
    obs = world.renderer.render(pose, cam)
    trav = perception.Traversability(perception.PerceptionConfig(), cam, world.scene).traversable(obs)
    mask = topomap.gt_metric_goal_mask(obs.instances, obs.depth, tango.Intrinsics.from_config(cam), pose,
                                       cam.height_m, world.navmesh, ep.goal_position)
    return obs.depth, trav, mask.costs, obs.instances


def cli_step(exe, tmp_path, depth, trav, goal, *flags):
    paths = {}
    for name, array in (("depth", depth), ("traversable", trav), ("goal-mask", goal)):
        paths[name] = tmp_path / f"{name}.npy"
        tango.write_npy(paths[name], array)
    cmd = [exe, "control", "step", "--json", "--hfov", "120"] + [
        a for name, p in paths.items() for a in (f"--{name}", str(p))] + list(flags)
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True, env=cli_env()).stdout)


@pytest.mark.parametrize("flags", [(), ("--reference-compat",), ("--no-switch",)])
def test_tango_step_equals_the_cli(world, step_inputs, tango_exe, tmp_path, flags):
    depth, trav, goal, _ = step_inputs
    config = control.TangoControllerConfig(reference_compat="--reference-compat" in flags,
                                           auto_switch="--no-switch" not in flags)
    cam = tango.CameraConfig(width=depth.shape[1], height=depth.shape[0], hfov_deg=120.0)
    out = control.TangoController(config, cam).step(depth, trav, goal)
    expected = cli_step(tango_exe, tmp_path, depth, trav, goal, *flags)
    assert out.to_dict() == expected
    # The bound attributes carry the same numbers as the JSON.
    assert out.command.v_m == expected["command"]["v_m"]
    assert out.command.yaw_rad == expected["command"]["yaw_rad"]
    assert out.acting.name.lower() == expected["acting"].lower().replace("-", "")
    assert out.tango.cells.tolist() == expected["tango"]["cells"]
    assert np.allclose(out.tango.path, np.array(expected["tango"]["smoothed_path_x_z_heading"]).reshape(-1, 3))
    assert out.tango.free_cells == expected["tango"]["free_cells_after_erosion"]


def test_tango_plans_a_path_on_the_rendered_view(world, step_inputs):
    depth, trav, goal, _ = step_inputs
    out = control.TangoController(control.TangoControllerConfig(), world.episode.robot_camera).step(depth, trav, goal)
    assert out.acting == control.ActingController.TANGO and out.reason == control.StepReason.TANGO_PATH
    bev = control.BevConfig()
    for grid in (out.tango.bev_free, out.tango.bev_occupied, out.tango.eroded):
        assert grid.shape == (bev.rows, bev.cols) and grid.dtype == np.uint8
    assert out.tango.cost.dtype == np.float32 and out.tango.cost.shape == (bev.rows, bev.cols)
    assert out.tango.cells.shape[1] == 2 and tuple(out.tango.cells[0]) == out.tango.start
    picture = control.render_control_debug(out, bev)
    assert picture.ndim == 3 and picture.shape[2] == 3 and picture.dtype == np.uint8


def test_fallback_without_free_cells_and_robohop_controller(step_inputs):
    depth, trav, goal, instances = step_inputs
    cam = tango.CameraConfig()
    out = control.TangoController(control.TangoControllerConfig(), cam).step(depth, np.zeros_like(trav), goal,
                                                                               instances=instances)
    assert out.acting == control.ActingController.ROBOHOP
    assert out.reason == control.StepReason.TOO_FEW_FREE_CELLS
    assert out.tango.cost is None
    rh = control.RoboHopController().step(goal, instances=instances)
    segs = control.segments_from_instances(instances, goal)
    assert rh.robohop.segments[0].cost == segs[0].cost and len(rh.robohop.segments) == len(segs)
    # The same segments given explicitly, as an array or as SegmentCost objects.
    rows = np.array([[s.cost, s.x, s.y] for s in segs])
    assert control.RoboHopController().step(goal, segments=rows).command.yaw_rad == rh.command.yaw_rad
    assert control.RoboHopController().step(goal, segments=segs).command.yaw_rad == rh.command.yaw_rad


def test_inputs_are_used_without_copies(step_inputs):
    depth, trav, goal, _ = step_inputs
    assert tango._tango._testing.mat_data_address(depth) == depth.ctypes.data
    # Non-contiguous views work (through a contiguous copy) and give the same result.
    ctl = control.TangoController(control.TangoControllerConfig(), tango.CameraConfig())
    a = ctl.step(depth, trav, goal)
    ctl.reset()
    wide = np.repeat(depth, 2, axis=1)[:, ::2]
    assert not wide.flags.c_contiguous
    assert ctl.step(wide, trav, goal).to_dict() == a.to_dict()


def bad_step_cases(depth, trav, goal):
    nan = depth.copy()
    nan[3, 4] = np.nan
    return [
        ("wrong depth dtype", (depth.astype(np.float64), trav, goal), "depth"),
        ("sizes differ", (depth[:100], trav[:100], goal), ""),
        ("NaN depth", (nan, trav, goal), "depth"),
        ("negative depth", (-depth, trav, goal), "depth"),
        ("3-D mask", (depth, np.dstack([trav] * 5), goal), "channels"),
        ("1-D array", (depth.ravel(), trav, goal), "dimensions"),
        ("complex dtype", (depth.astype(np.complex64), trav, goal), "dtype"),
        ("empty", (np.zeros((0, 5), np.float32), trav, goal), "empty"),
        ("inf goal", (depth, trav, np.full_like(goal, np.inf)), ""),
    ]


def test_every_bad_step_input_raises_tango_error(step_inputs):
    depth, trav, goal, _ = step_inputs
    ctl = control.TangoController(control.TangoControllerConfig(), tango.CameraConfig())
    for name, args, words in bad_step_cases(depth, trav, goal):
        with pytest.raises(tango.Error, match=words) as info:
            ctl.step(*args)
        assert str(info.value), name
    with pytest.raises(tango.Error, match="segments"):
        ctl.step(depth, np.zeros_like(trav), goal, segments=np.zeros((3, 2)))
    with pytest.raises(TypeError):
        ctl.step("depth", trav, goal)
    with pytest.raises(tango.Error):
        control.RoboHopController().step(goal[:, :, None].repeat(2, axis=2))
    with pytest.raises(tango.Error, match="repeats"):
        ctl.time_steps(depth, trav, goal, 0)


def test_bad_configs_and_intrinsics_raise():
    with pytest.raises(tango.Error, match="bev.cell_size_m"):
        control.TangoControllerConfig(bev=dict(cell_size_m=-1.0))
    with pytest.raises(tango.Error):
        control.TangoController(control.TangoControllerConfig(), tango.Intrinsics())
    with pytest.raises(tango.Error, match="robohop.gain|gain"):
        control.RoboHopConfig(gain=float("nan"))


def test_load_control_array_matches_write_npy(tmp_path, step_inputs):
    depth = step_inputs[0]
    tango.write_npy(tmp_path / "d.npy", depth)
    assert np.array_equal(control.load_control_array(tmp_path / "d.npy", control.ArrayKind.DEPTH), depth)
    with pytest.raises(tango.Error, match="missing|exist|open|read"):
        control.load_control_array(tmp_path / "none.npy", control.ArrayKind.DEPTH)
