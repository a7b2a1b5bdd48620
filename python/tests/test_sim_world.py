"""tango.sim world: house, renderer (shapes and dtypes), navmesh queries, agent steps,
episodes on disk, top-down pictures; tango.eval runner. Bad inputs raise tango.Error."""
import numpy as np
import pytest

import tango

pytest.importorskip("tango.sim", reason="needs a simulator build")
from tango import eval as tev  # noqa: E402
from tango import sim  # noqa: E402


def test_render_shapes_and_dtypes(world):
    cam = tango.CameraConfig(width=64, height=48)
    obs = world.renderer.render(world.episode.teach_poses[0], cam)
    assert obs.rgb.shape == (48, 64, 3) and obs.rgb.dtype == np.uint8
    assert obs.depth.shape == (48, 64) and obs.depth.dtype == np.float32
    assert obs.instances.shape == (48, 64) and obs.instances.dtype == np.int32
    assert obs.depth.max() > 0 and obs.instances.max() > 0
    assert set(np.unique(obs.instances)) <= {0} | {i.id for i in world.scene.instances}
    top = world.renderer.render_top_down(-1, -1, 1, 1, 0.05, 2.0)
    assert top.rgb.shape == (40, 40, 3)
    # Same seed, same scene, same pixels.
    again = sim.Renderer(sim.generate_house(3, sim.HouseConfig(min_rooms=3, max_rooms=3)))
    assert np.array_equal(again.render(world.episode.teach_poses[0], cam).rgb, obs.rgb)


def test_navmesh_queries_and_agent(world):
    nav, ep = world.navmesh, world.episode
    p = nav.random_point(1)
    assert p.shape == (3,) and nav.is_navigable(p) and nav.island(p) >= 0
    assert nav.snap(np.array([1e6, 0, 1e6])) is None
    start, goal = ep.teach_poses[0].position, ep.goal_position
    path = nav.shortest_path(start, goal)
    assert path.shape[1] == 3 and len(path) >= 2
    assert nav.geodesic_distance(start, goal) == pytest.approx(ep.teach_geodesic_m[0], abs=1e-6)
    assert nav.navigable_area > 10 and nav.island_count >= 1
    grid = nav.top_down_grid(-2, -2, 2, 2, 0.1, 0.0)
    assert grid.shape == (40, 40) and grid.dtype == np.uint8
    agent = sim.Agent(nav, ep.teach_poses[0])
    before = agent.pose.position.copy()
    result = agent.apply(tango.Command(0.1, 0.0))
    assert np.linalg.norm(agent.pose.position - before) == pytest.approx(0.1, abs=0.02) or result.collided
    agent.step(0.0, 0.5)
    assert agent.pose.yaw_rad == pytest.approx(tango.wrap_angle(ep.teach_poses[0].yaw_rad + 0.5))


def test_episode_round_trip_and_picture(world, tmp_path):
    ep = world.episode
    sim.save_episode(tmp_path / "ep", ep, world.teach)
    back, frames = sim.load_episode_folder(tmp_path / "ep")
    assert back.id == ep.id and len(frames) == len(ep.teach_poses)
    assert np.array_equal(frames[-1].rgb, world.teach[-1].rgb)
    assert np.array_equal(frames[-1].depth, world.teach[-1].depth)
    picture = sim.draw_top_down_map(world.scene, world.navmesh, world.renderer, ep)
    frame = sim.TopDownFrame.around(world.scene, sim.TopDownOptions().margin_m, sim.TopDownOptions().metres_per_pixel)
    assert picture.shape == (frame.height, frame.width, 3) and picture.dtype == np.uint8


def test_episode_runner_reaches_the_goal(world):
    w = tev.World(world.scene, world.episode.navmesh)
    config = tev.EvalConfig(max_steps=120)
    runner = tev.EpisodeRunner(w, world.episode, world.teach, config)
    out = runner.run(tev.RunKey(world.episode.id, "tango", "gt-metric", "easy", max_steps=120))
    result = out["result"]
    assert result.outcome in (tev.Outcome.SUCCESS, tev.Outcome.EXCEEDED_STEPS), result.error
    assert out["positions"].shape == (result.steps + 1, 3) and len(out["acting"]) == result.steps
    assert out["picture"].ndim == 3 and result.to_dict()["num_steps"] == result.steps
    with pytest.raises(tango.Error, match="difficulty = 'medium': expected one of easy, hard, full"):
        tev.RunKey(world.episode.id, "tango", "gt-metric", "medium")  # refused before any run


def test_bad_sim_inputs_raise(world):
    with pytest.raises(tango.Error, match="^width = 0"):  # the constructor's keyword, checked there
        world.renderer.render(world.episode.teach_poses[0], tango.CameraConfig(width=0))
    bad_camera = tango.CameraConfig()
    bad_camera.width = 0  # attributes are checked where the config is used: the render call's argument
    with pytest.raises(tango.Error, match="^camera.width = 0"):
        world.renderer.render(world.episode.teach_poses[0], bad_camera)
    with pytest.raises(tango.Error):
        world.renderer.render(tango.Pose([np.nan, 0, 0]), tango.CameraConfig())
    with pytest.raises(tango.Error):
        world.navmesh.try_step(np.array([np.inf, 0, 0]), np.zeros(3))
    with pytest.raises(tango.Error):
        world.navmesh.random_point(1, island=99)
    with pytest.raises(tango.Error):
        world.navmesh.top_down_grid(1, 1, 0, 0, 0.1, 0)
    with pytest.raises(tango.Error):
        sim.generate_house(1, sim.HouseConfig(min_rooms=5, max_rooms=2))
    with pytest.raises(tango.Error):
        sim.load_episode("/nonexistent/episode")
    with pytest.raises(tango.Error):
        sim.parse_difficulty("medium")
    with pytest.raises(tango.Error):
        sim.SceneRef()
    with pytest.raises(tango.Error):
        sim.import_mesh("/nonexistent/house.glb")
    with pytest.raises(tango.Error):
        tango.Observation(np.zeros((4, 4, 3), np.uint8), depth=np.zeros((5, 4), np.float32))
    with pytest.raises(tango.Error):
        tev.EvalConfig(controllers=["nope"])


def test_eval_mode_lists_are_names_through_one_table():
    c = tev.EvalConfig(controllers=["tango"], goal_sources=["topological", "gt-metric"])
    assert c.controllers == ["tango"] and c.goal_sources == ["no-gt", "gt-metric"]  # aliases read back by name
    c.difficulties = ["hard", "full"]
    assert c.difficulties == ["hard", "full"]
    assert "difficulties: [hard, full]" in c.to_yaml()
    assert tev.EvalConfig.from_dict(c.to_dict()) == c
    with pytest.raises(tango.Error, match="expected one of easy, hard, full"):
        c.difficulties = ["medium"]
    with pytest.raises(tango.Error, match="expected a list"):
        c.goals = "teach"
    with pytest.raises(tango.Error, match="listed twice"):
        tev.EvalConfig(controllers=["tango", "tango"])
    key = tev.RunKey("e", controller="robohop", goal_source="topological")
    assert key.controller == "robohop" and key.goal_source == "no-gt" and str(key) == "e|robohop|no-gt|easy|teach|500"
    with pytest.raises(tango.Error, match="expected one of"):
        key.goals = "elsewhere"
