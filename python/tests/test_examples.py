"""The example scripts run (navigate.py on a short budget) or import (habitat_loop.py)."""
import importlib.util
import os
import pathlib
import subprocess
import sys

import numpy as np

import tango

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


def test_habitat_loop_builds_its_controller_without_habitat():
    spec = importlib.util.spec_from_file_location("habitat_loop", EXAMPLES / "habitat_loop.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    camera, controller = module.make_controller(90.0, 64, 48, 0.88)
    assert controller.config.bev.camera_height_m == 0.88 and controller.intrinsics.width == 64
    out = controller.step(np.full((48, 64), 2.0, np.float32), np.ones((48, 64), bool),
                          np.full((48, 64), 5.0, np.float32))
    assert out.command.v_m > 0
