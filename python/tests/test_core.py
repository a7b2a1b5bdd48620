"""tango core bindings: config helper, camera, poses, errors, numpy bridge."""
import math

import numpy as np
import pytest

import tango


def test_error_is_one_value_error_type():
    assert issubclass(tango.Error, ValueError)
    assert tango.Error is tango._tango.Error


def test_config_defaults_and_attributes_follow_the_yaml_keys():
    c = tango.CameraConfig()
    assert c.width == 320 and c.height == 240 and c.hfov_deg == 120.0
    c.width = 640
    assert c.width == 640
    assert list(c.to_dict()) == ["hfov_deg", "width", "height", "height_m", "max_depth_m", "reference_intrinsics"]
    # Defaults are in the docstrings, taken from the struct.
    assert "width = 320" in tango.CameraConfig.__doc__
    assert "default: 320" in tango.CameraConfig.width.__doc__


def test_config_dict_round_trip():
    c = tango.CameraConfig(width=640, hfov_deg=90.0, reference_intrinsics=True)
    d = c.to_dict()
    assert d["width"] == 640 and d["reference_intrinsics"] is True
    back = tango.CameraConfig.from_dict(d)
    assert back == c
    assert back.to_dict() == d
    assert repr(back) == repr(c)
    assert repr(c).startswith("CameraConfig(hfov_deg=90.0, width=640")


def test_config_yaml_round_trip():
    c = tango.CameraConfig(height=120, max_depth_m=5.5)
    assert tango.CameraConfig.from_yaml(c.to_yaml()) == c


def test_unknown_key_raises_value_error_naming_it():
    with pytest.raises(ValueError, match="widht"):
        tango.CameraConfig.from_dict({"widht": 640})
    with pytest.raises(tango.Error, match="widht"):
        tango.CameraConfig(widht=640)


def test_wrong_types_raise():
    with pytest.raises(tango.Error):
        tango.CameraConfig.from_dict({"width": "wide"})
    c = tango.CameraConfig()
    with pytest.raises(TypeError, match="width"):
        c.width = 3.5
    assert c.width == 320


def test_bad_camera_raises_tango_error():
    with pytest.raises(tango.Error, match="hfov_deg = 500"):
        tango.CameraConfig(hfov_deg=500.0)
    c = tango.CameraConfig()
    c.width = 2  # attributes are checked where the config is used
    with pytest.raises(tango.Error, match="width = 2"):
        c.validate()
    with pytest.raises(tango.Error, match="camera.width"):
        tango.Intrinsics.from_config(c)


def test_intrinsics_project_unproject():
    k = tango.Intrinsics.from_config(tango.CameraConfig(width=320, height=240, hfov_deg=90.0))
    assert k.fx == pytest.approx(160.0)  # (W / 2) / tan(45°)
    assert k.cx == pytest.approx(159.5) and k.cy == pytest.approx(119.5)
    p = k.unproject(10.0, 20.0, 2.0)
    assert p.shape == (3,) and p[2] == 2.0
    assert k.project(p) == pytest.approx([10.0, 20.0])
    with pytest.raises(tango.Error, match="z > 0"):
        k.project([0.0, 0.0, -1.0])
    with pytest.raises(tango.Error, match="depth"):
        k.unproject(1.0, 1.0, float("nan"))


def test_pose_command_and_frames():
    pose = tango.Pose([1.0, 0.0, 2.0], math.pi / 2)
    assert pose.forward() == pytest.approx([-1.0, 0.0, 0.0])  # yaw +90° from -z turns left, to -x
    t = tango.world_from_camera(pose, 0.5)
    assert t.shape == (4, 4)
    assert t[:3, 3] == pytest.approx([1.0, 0.5, 2.0])
    cmd = tango.Command(v_m=0.1, yaw_rad=-0.2)
    assert (cmd.v_m, cmd.yaw_rad) == (0.1, -0.2)
    assert "Command(" in repr(cmd)
    assert tango.wrap_angle(3 * math.pi) == pytest.approx(math.pi)


@pytest.mark.parametrize("dtype", [np.uint8, np.int8, np.uint16, np.int16, np.int32, np.float32, np.float64])
@pytest.mark.parametrize("shape", [(3, 5), (3, 5, 3)])
def test_npy_written_by_tango_reads_in_numpy_and_back(tmp_path, dtype, shape):
    a = (np.arange(np.prod(shape)) % 100).astype(dtype).reshape(shape)
    tango.write_npy(tmp_path / "a.npy", a)
    assert np.array_equal(np.load(tmp_path / "a.npy"), a)
    b = tango.read_npy(tmp_path / "a.npy")
    assert b.dtype == a.dtype and b.shape == a.shape and np.array_equal(a, b)


def test_npy_saved_by_numpy_reads_in_tango(tmp_path):
    a = np.random.default_rng(3).random((4, 6)).astype(np.float32)
    np.save(tmp_path / "n.npy", a)
    assert np.array_equal(tango.read_npy(str(tmp_path / "n.npy")), a)


def test_numpy_bridge_shares_memory_both_ways():
    a = np.zeros((4, 6, 3), np.uint8)
    assert tango._tango._testing.mat_data_address(a) == a.ctypes.data  # input: no copy
    out = tango._tango._testing.mat_roundtrip(a)
    assert out.base is not None and not out.flags.owndata  # output: owned by a capsule
    assert np.array_equal(out, a)
    strided = np.arange(48, dtype=np.int32).reshape(6, 8)[:, ::2]  # not contiguous: copied
    assert np.array_equal(tango._tango._testing.mat_roundtrip(strided), strided)


def test_numpy_bridge_rejects_bad_arrays(tmp_path):
    with pytest.raises(tango.Error, match="dtype"):
        tango.write_npy(tmp_path / "c.npy", np.zeros((2, 2), np.complex64))
    with pytest.raises(tango.Error, match="dimensions"):
        tango.write_npy(tmp_path / "d.npy", np.zeros(5, np.float32))
    with pytest.raises(tango.Error, match="channels"):
        tango.write_npy(tmp_path / "e.npy", np.zeros((2, 2, 7), np.float32))
    with pytest.raises(tango.Error, match="empty"):
        tango.write_npy(tmp_path / "f.npy", np.zeros((0, 3), np.float32))
    with pytest.raises(tango.Error, match="missing.npy"):
        tango.read_npy(tmp_path / "missing.npy")


def test_nested_configs_are_references_and_nested_dicts():
    nested = tango._tango._testing.NestedConfig
    n = nested()
    n.camera.width = 640  # the nested config is a view into its parent
    assert n.camera.width == 640
    n.labels = ["chair"]
    assert n.to_dict() == {"steps": 500, "labels": ["chair"], "camera": tango.CameraConfig(width=640).to_dict()}
    n.camera = tango.CameraConfig(height=100)
    assert (n.camera.width, n.camera.height) == (320, 100)
    back = nested.from_dict({"camera": {"hfov_deg": 90.0}})
    assert back.camera.hfov_deg == 90.0 and back.camera.width == 320 and back.steps == 500
    assert nested.from_dict(n.to_dict()) == n
    assert "camera=CameraConfig(" in repr(n)
    with pytest.raises(ValueError, match="camera.widht"):
        nested.from_dict({"camera": {"widht": 1}})
    with pytest.raises(tango.Error, match="camera.hfov_deg"):
        nested.from_dict({"camera": {"hfov_deg": 0.0}})
    with pytest.raises(tango.Error, match="^steps = 0"):
        nested(steps=0)


def test_version_is_the_cli_version_and_commit(tango_exe):
    import re
    import subprocess
    assert re.fullmatch(r"[0-9]+\.[0-9]+\.[0-9]+\+([0-9a-f]{4,40}|unknown)", tango.__version__)
    assert tango.__version__.endswith("+" + tango.__git_commit__)
    from conftest import cli_env
    cli = subprocess.run([tango_exe, "--version"], capture_output=True, text=True, check=True,
                         env=cli_env()).stdout.strip()
    version, commit = tango.__version__.split("+")
    assert cli == f"tango {version} (commit {commit})"
