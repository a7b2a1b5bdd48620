"""Shared fixtures: one tiny generated house with one episode, built once per session."""
import os
import pathlib
from types import SimpleNamespace

import pytest

import tango

sim = getattr(tango, "sim", None)  # None in a robot build (TANGO_WITH_SIM=OFF)

HOUSE_SEED = 3


@pytest.fixture(scope="session")
def world():
    if sim is None:
        pytest.skip("needs tango.sim (a simulator build)")
    house = sim.HouseConfig(min_rooms=3, max_rooms=3)
    scene = sim.generate_house(HOUSE_SEED, house)
    navmesh = sim.NavMesh.build(scene)
    renderer = sim.Renderer(scene)
    ref = sim.SceneRef(house_seed=HOUSE_SEED)
    ref.house = house
    config = sim.EpisodeConfig(min_start_distance_m=3.0, max_start_distance_m=5.0, min_poses=5)
    episode = sim.generate_episodes(scene, navmesh, renderer, ref, "h3", 1, 7, config)[0]
    teach = sim.render_teach_run(renderer, episode)
    return SimpleNamespace(scene=scene, navmesh=navmesh, renderer=renderer, ref=ref, episode=episode, teach=teach)


@pytest.fixture(scope="session")
def tango_exe():
    """The `tango` CLI of the same build (ctest sets TANGO_EXE)."""
    exe = os.environ.get("TANGO_EXE") or str(pathlib.Path(tango.__file__).resolve().parents[2] / "bin" / "tango")
    if not pathlib.Path(exe).exists():
        pytest.skip(f"tango CLI not built at {exe}")
    return exe


def cli_env():
    """The environment for running the CLI: this interpreter's, less the ASan runtime that
    `make check-sanitize` preloads into it (the sanitized CLI carries its own, and two
    runtimes in one process abort)."""
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)
    return env
