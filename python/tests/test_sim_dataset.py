"""Dataset indexes from Python, and the reference archive read by tango against Python's pickle."""
import io
import math
import os
import pathlib
import pickle
import zipfile

import numpy as np
import pytest

import tango
from tango import sim


def test_dataset_index_round_trips(tmp_path):
    (tmp_path / "S_ep00_chair_3").mkdir()
    index = sim.DatasetIndex()
    index.kind = "scenes"
    index.seed = 4
    index.episodes_per_scene = 1
    index.scenes_root = "../scenes"
    scene = sim.DatasetScene()
    scene.name, scene.fingerprint, scene.episodes = "S", 2**64 - 1, 1
    index.scenes = [scene]
    skip = sim.DatasetSkip()
    skip.name, skip.reason = "T", "no goal object"
    index.skipped_scenes = [skip]
    index.episodes = ["S_ep00_chair_3"]
    sim.save_dataset_index(tmp_path, index)
    back = sim.load_dataset_index(tmp_path)
    assert back.kind == "scenes" and back.seed == 4
    assert back.scenes[0].fingerprint == 2**64 - 1
    assert back.skipped_scenes[0].reason == "no goal object"
    assert pathlib.Path(sim.dataset_scenes_root(tmp_path, back)) == (tmp_path.parent / "scenes")
    (tmp_path / "S_ep00_chair_3").rmdir()
    with pytest.raises(tango.Error, match="episode folder 'S_ep00_chair_3' is missing"):
        sim.load_dataset_index(tmp_path)


def reference_archive():
    if os.environ.get("TANGO_REFERENCE_EPISODES"):
        return pathlib.Path(os.environ["TANGO_REFERENCE_EPISODES"])
    root = pathlib.Path(__file__).resolve().parents[2]
    for up in (root.parent, root.parent.parent):
        p = up / "shared" / "data" / "reference" / "hm3d_iin_val.zip"
        if p.is_file():
            return p
    return None


class _AgentState:
    """Stand-in for habitat_sim.agent.agent.AgentState: pickle restores its __dict__."""


class _StandInUnpickler(pickle.Unpickler):
    """numpy as itself; habitat-sim and numpy-quaternion as stand-ins; nothing else."""

    def find_class(self, module, name):
        if (module, name) == ("habitat_sim.agent.agent", "AgentState"):
            return _AgentState
        if (module, name) == ("quaternion", "quaternion"):
            return lambda w, x, y, z: (w, x, y, z)
        if module.split(".")[0] == "numpy":
            return super().find_class(module, name)
        raise pickle.UnpicklingError(f"unexpected class {module}.{name}")


def python_agent_states(npy_bytes):
    f = io.BytesIO(npy_bytes)
    version = np.lib.format.read_magic(f)
    np.lib.format.read_array_header_1_0(f) if version == (1, 0) else np.lib.format.read_array_header_2_0(f)
    return _StandInUnpickler(f).load()


def test_reference_poses_equal_the_pickled_agent_states():
    """The Must-show check: all 108 episodes parse, poses equal the agent states (1e-6 m, 1e-6 rad)."""
    archive = reference_archive()
    if archive is None:
        pytest.skip("hm3d_iin_val.zip not found (set TANGO_REFERENCE_EPISODES)")
    ours = {e.name: e for e in sim.read_reference_episodes(archive)}
    checked = states = 0
    with zipfile.ZipFile(archive) as z:
        for member in z.namelist():
            if not member.endswith("/agent_states.npy"):
                continue
            name = member.split("/")[-2][:-1]  # trailing '_'
            theirs = python_agent_states(z.read(member))
            e = ours[name]
            assert len(e.poses) == len(theirs)
            for pose, state in zip(e.poses, theirs):
                position = np.asarray(state.position, dtype=np.float64)
                # Heading of the forward axis -z under the rotation (pure yaw: 2 atan2(y, w);
                # some states are tilted a few degrees, x and z != 0).
                w, x, y, zq = state.rotation
                fx, fz = -2.0 * (x * zq + w * y), -(1.0 - 2.0 * (x * x + y * y))
                yaw = math.atan2(-fx, -fz)
                assert np.abs(np.asarray(pose.position) - position).max() <= 1e-6
                assert abs(math.remainder(pose.yaw_rad - yaw, 2 * math.pi)) <= 1e-6
            checked += 1
            states += len(theirs)
    assert checked == 108 and len(ours) == 108
    assert states == 7104
