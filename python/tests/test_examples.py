"""The example scripts run (navigate.py on a short budget) or import (habitat_loop.py)."""
import importlib.util
import os
import pathlib
import subprocess
import sys

import numpy as np

import pytest

import tango

pytestmark = pytest.mark.skipif(not tango.WITH_SIM, reason="the examples run in tango's simulator")

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"


def test_navigate_writes_the_top_down_picture(tmp_path):
    out = tmp_path / "nav.png"
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(tango.__file__).resolve().parents[1]))
    run = subprocess.run([sys.executable, str(EXAMPLES / "navigate.py"), "--max-steps", "15", "--out", str(out)],
                         capture_output=True, text=True, env=env, timeout=120)
    assert run.returncode == 0, run.stderr
    assert "map:" in run.stdout and out.exists()
    picture = tango.read_image(out)
    assert picture.ndim == 3 and picture.dtype == np.uint8


def test_habitat_loop_builds_its_navigator_without_habitat(world, tmp_path):
    """make_navigator on a map of the session's teach run, stepped with habitat-like arrays."""
    spec = importlib.util.spec_from_file_location("habitat_loop", EXAMPLES / "habitat_loop.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    backends = tango.perception.perception_preset("classical")
    cam = world.episode.teach_camera
    meta = tango.topomap.MapMetadata()
    meta.camera, meta.perception = cam, backends
    tmap = tango.topomap.build_map(world.teach, tango.perception.Segmenter(backends, cam),
                                   tango.perception.SegmentMatcher(backends, cam), tango.topomap.MapBuildConfig(), meta)
    tmap.save(tmp_path / "map")
    robot = world.episode.robot_camera
    navigator = module.make_navigator(tmp_path / "map", f"node:{tmap.graph.node_count - 1}", robot.hfov_deg,
                                      robot.width, robot.height, robot.height_m)
    obs = world.renderer.render(world.episode.teach_poses[0], robot)
    rgba = np.dstack([obs.rgb, np.full(obs.rgb.shape[:2], 255, np.uint8)])  # habitat's color sensor
    step = navigator.step(rgba, depth=obs.depth, timestamp=0.0)
    assert step.velocity.linear_m_s > 0 and step.localization in ("localized", "relocalized", "tracked", "lost")
