"""Hostile and careless inputs through the Python API (issue 15): never a segfault, a silent
conversion or an unexplained RuntimeError; tango.Error (a ValueError) or TypeError instead."""
import os

import numpy as np
import pytest

import tango
from tango import control, perception, topomap


def test_zero_stride_broadcast_view_is_refused_not_copied():
    # Before: a contiguous copy of 10^10 floats was attempted, failed, and was used anyway (segfault).
    huge = np.broadcast_to(np.float32(5), (100000, 100000))
    with pytest.raises(tango.Error, match="100000 x 100000 pixels"):
        control.segments_from_goal_mask(huge)
    # A small broadcast view is fine: it is copied.
    small = np.broadcast_to(np.float32(5), (4, 6))
    assert len(control.segments_from_goal_mask(small)) == 1


def test_big_endian_arrays_are_converted_not_reinterpreted(tmp_path):
    # Before: '>f4' bytes were read as little-endian floats (a steering command of the opposite sign).
    goal = np.tile(np.linspace(1, 10, 32, dtype=np.float32), (24, 1))
    native = control.segments_from_goal_mask(goal)
    swapped = control.segments_from_goal_mask(goal.astype(">f4"))
    assert [(s.cost, s.x, s.y) for s in swapped] == [(s.cost, s.x, s.y) for s in native]
    tango.write_npy(tmp_path / "b.npy", goal.astype(">f4"))
    assert np.array_equal(tango.read_npy(tmp_path / "b.npy"), goal)
    np.save(tmp_path / "numpy_big.npy", goal.astype(">f4"))
    with pytest.raises(tango.Error, match="big-endian"):
        tango.read_npy(tmp_path / "numpy_big.npy")


def test_write_image_refuses_what_the_format_cannot_hold(tmp_path):
    # Before: a float64 image was rounded to uint8 without a word.
    with pytest.raises(tango.Error, match="float64"):
        tango.write_image(tmp_path / "x.png", np.full((4, 4), 0.5))
    with pytest.raises(tango.Error, match="expected .png"):
        tango.write_image(tmp_path / "x.gif", np.zeros((4, 4), np.uint8))
    assert not any(tmp_path.iterdir())
    tango.write_image(tmp_path / "x.tiff", np.full((4, 4), 0.5))
    assert np.array_equal(tango.read_image(tmp_path / "x.tiff"), np.full((4, 4), 0.5))


def test_topomap_save_refuses_a_file_or_a_foreign_folder(world, tmp_path):
    # Before: TopoMap.save onto an existing regular file replaced it.
    config = perception.perception_preset("gt")
    cam = world.episode.teach_camera
    meta = topomap.MapMetadata()
    meta.camera, meta.perception = cam, config
    seg = perception.Segmenter(config, cam, world.scene)
    match = perception.SegmentMatcher(config, cam, world.scene)
    tmap = topomap.build_map(world.teach[:3], seg, match, topomap.MapBuildConfig(), meta)
    tmap.save(tmp_path / "map")
    tmap.save(tmp_path / "map")  # its own earlier map is replaced
    (tmp_path / "notes.txt").write_text("mine")
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "a.txt").write_text("mine")
    for target in (tmp_path / "notes.txt", tmp_path / "mine"):
        with pytest.raises(tango.Error):
            tmap.save(target)
    assert (tmp_path / "notes.txt").read_text() == "mine"
    assert (tmp_path / "mine" / "a.txt").read_text() == "mine"
    assert topomap.TopoMap.load(tmp_path / "map").image_count == 3


def test_paths_the_system_refuses_raise_tango_error(tmp_path):
    # Before: std::filesystem errors surfaced as RuntimeError.
    os.symlink(tmp_path / "loop", tmp_path / "loop")
    for bad in (tmp_path / "loop", "/dev/zero", tmp_path, tmp_path / ("x" * 5000), tmp_path / "missing"):
        with pytest.raises(tango.Error):
            topomap.TopoMap.load(bad / "map" if bad == tmp_path / "loop" else bad)
        with pytest.raises(tango.Error):
            tango.read_npy(bad)
        with pytest.raises(tango.Error):
            tango.read_image(bad)


def test_wrong_argument_types_raise_type_error():
    ctl = control.TangoController(control.TangoControllerConfig(), tango.CameraConfig())
    goal = np.zeros((240, 320), np.float32)
    with pytest.raises(TypeError):
        ctl.step([[1.0]], np.zeros((240, 320), np.uint8), goal)
    with pytest.raises(TypeError):
        control.segments_from_goal_mask("not an array")
    with pytest.raises(TypeError):
        tango.read_npy(42)
