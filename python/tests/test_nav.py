"""tango.Navigator with numpy frames as robots give them (no simulator needed for most)."""
import math

import numpy as np
import pytest

import tango
from tango import nav

H, W = 24, 32


class OpenFloor:
    """gt-metric's geodesics in an empty room: straight lines on the floor plane y = 0."""

    def __init__(self, goal):
        self.goal = np.asarray(goal, float)

    def snap(self, p):
        return np.array([p[0], 0.0, p[2]])

    def geodesic_to_goal(self, p):
        return float(np.linalg.norm(np.asarray(p) - self.goal))


def frame():
    """A floor (instance 1) under a chair (instance 2), depth in whole millimetres."""
    rgb = np.zeros((H, W, 3), np.uint8)
    rgb[..., 0], rgb[..., 1] = 200, 50
    instances = np.ones((H, W), np.int32)
    instances[:12, 10:20] = 2
    depth = np.tile(np.linspace(4.0, 1.0, H, dtype=np.float32)[:, None], (1, W))
    depth[:12, 10:20] = 2.5
    return rgb, np.round(depth * 1000) / 1000, instances


def navigator(**overrides):
    config = tango.NavigatorConfig(goal_source="gt-metric", **overrides)
    config.perception = tango.perception.perception_preset("gt")
    config.camera = tango.CameraConfig(width=W, height=H)
    return tango.Navigator(config, None, tango.NavGoal.instance(2), categories={1: "floor", 2: "chair"},
                           geodesic=OpenFloor([0.0, 0.0, -3.0]))


def step(nv, depth, **kw):
    rgb, _, instances = frame()
    return nv.step(rgb, depth=depth, instances=instances, pose=tango.Pose(np.zeros(3), 0.0), **kw)


def test_every_depth_encoding_and_hole_pattern_gives_the_same_step():
    _, depth, _ = frame()
    reference = step(navigator(), depth.astype(np.float32))
    holes = depth.astype(np.float32).copy()
    holes[0, :] = np.nan          # a band of NaN (ROS "no reading")
    holes[1, 0], holes[1, 1] = np.inf, -np.inf
    zeros = depth.astype(np.float32).copy()
    zeros[0, :] = 0.0
    zeros[1, :2] = 0.0
    with_zeros = step(navigator(), zeros)
    variants = {
        "float64": depth.astype(np.float64),
        "uint16 mm": np.round(depth * 1000).astype(np.uint16),
        "big-endian float64": depth.astype(">f8"),
        "non-contiguous": np.asfortranarray(depth.astype(np.float32)),
        "(rows, cols, 1)": depth.astype(np.float32)[..., None],
    }
    for name, d in variants.items():
        s = step(navigator(), d)
        assert (s.displacement.v_m, s.displacement.yaw_rad) == (reference.displacement.v_m,
                                                                reference.displacement.yaw_rad), name
        np.testing.assert_allclose(s.depth, reference.depth, atol=1e-6, err_msg=name)
    s = step(navigator(), holes)
    np.testing.assert_array_equal(s.depth, with_zeros.depth)  # NaN / inf read as 0 = no reading
    assert (s.displacement.v_m, s.displacement.yaw_rad) == (with_zeros.displacement.v_m,
                                                            with_zeros.displacement.yaw_rad)
    assert step(navigator(), np.full((H, W), np.nan, np.float32)).depth.max() == 0.0


def test_bad_frames_name_numpy_shapes_and_dtypes():
    nv = navigator()
    rgb, depth, instances = frame()
    cases = [
        (dict(image=rgb.astype(np.float32)), "image: dtype float32: expected uint8"),
        (dict(image=rgb[..., :2]), "image: shape (24, 32, 2)"),
        (dict(depth=depth.astype(np.int32)), "depth: dtype int32: expected float32 or float64 metres, or uint16"),
        (dict(depth=depth[:, :5]), "depth: shape (24, 5): expected the image's (rows, cols) = (24, 32)"),
        (dict(depth=depth.ravel()), "depth: shape (768,): expected (rows, cols)"),
        (dict(depth=-depth), "expected >= 0 metres"),
        (dict(color="yuv"), "color order = 'yuv': expected one of rgb, bgr"),
        (dict(intrinsics=(1.0, 2.0)), "(fx, fy, cx, cy)"),
    ]
    for change, message in cases:
        kw = dict(image=rgb, depth=depth, instances=instances, pose=tango.Pose(np.zeros(3), 0.0))
        kw.update(change)
        with pytest.raises(tango.Error, match=None) as e:
            nv.step(**kw)
        assert message in str(e.value), (message, str(e.value))
    step(nv, depth)  # still usable


def test_velocity_from_timestamps_and_rep103_signs():
    nv = navigator()
    _, depth, _ = frame()
    first = step(nv, depth, timestamp=100.0)
    assert first.dt_s == pytest.approx(nv.config.tango.time_delta_s)
    s = step(nv, depth, timestamp=100.2)
    assert s.dt_s == pytest.approx(0.2)
    if not s.velocity.limited:
        assert s.velocity.linear_m_s == pytest.approx(s.displacement.v_m / 0.2)
        assert s.velocity.angular_rad_s == pytest.approx(-s.displacement.yaw_rad / 0.2)  # > 0 turns left
    with pytest.raises(tango.Error, match="not after the previous"):
        step(nv, depth, timestamp=100.1)
    d = s.to_dict()
    assert set(d) >= {"v_m", "yaw_rad", "linear_m_s", "angular_rad_s", "dt_s", "acting", "reason", "localization",
                      "confidence", "arrived"}
    assert d["acting"] in ("tango", "robohop", "none") and d["localization"] == s.localization
    assert s.confidence is None and d["confidence"] is None  # gt-metric: no localiser


def test_config_modes_are_names_through_one_table():
    c = tango.NavigatorConfig(controller="robohop", goal_source="topological")
    assert c.controller == "robohop" and c.goal_source == "no-gt"  # the alias reads back by its name
    assert tango.NavigatorConfig.from_dict(c.to_dict()) == c
    assert "controller: robohop" in c.to_yaml()
    with pytest.raises(tango.Error, match="expected one of robohop, tango-noswitch, tango"):
        c.controller = "pid"
    with pytest.raises(tango.Error, match="expected one of robohop, tango-noswitch, tango"):
        tango.NavigatorConfig(controller="pid")
    assert nav.CONTROLLERS == ["robohop", "tango-noswitch", "tango"]
    assert "no-gt" in nav.GOAL_SOURCES
    loaded = nav.load_navigator_config(overrides=["controller=tango-noswitch", "velocity.max_linear_m_s=0.3"])
    assert loaded.controller == "tango-noswitch" and loaded.velocity.max_linear_m_s == 0.3


def test_goals_parse_and_missing_needs_are_errors():
    assert tango.NavGoal.parse("image:3,pixel:10,20").describe() == "image:3,pixel:10,20"
    with pytest.raises(tango.Error):
        tango.NavGoal.parse("somewhere")
    with pytest.raises(tango.Error, match="needs a map"):
        tango.Navigator(tango.NavigatorConfig(), None, "map")
    with pytest.raises(tango.Error, match="geodesic"):
        tango.Navigator(tango.NavigatorConfig(goal_source="gt-metric"), None, "map", categories={1: "floor"})


@pytest.fixture(scope="module")
def world_map(world):
    config = tango.perception.perception_preset("gt")
    cam = world.episode.teach_camera
    meta = tango.topomap.MapMetadata()
    meta.camera, meta.perception = cam, config
    tmap = tango.topomap.build_map(world.teach, tango.perception.Segmenter(config, cam, world.scene),
                                   tango.perception.SegmentMatcher(config, cam, world.scene),
                                   tango.topomap.MapBuildConfig(), meta)
    return tango.NavMap(tmap)


def test_navigator_drives_a_simulated_episode(world, world_map):
    ep = world.episode
    config = tango.NavigatorConfig(goal_source="topological")
    config.camera, config.perception = ep.robot_camera, tango.perception.perception_preset("gt")
    last = world_map.map.image_count - 1
    goal = tango.NavGoal.image_mask(last, world.teach[last].instances == ep.goal_instance_id)
    start = ep.start(tango.sim.Difficulty.EASY)
    nv = tango.Navigator(config, world_map, goal, categories=world.scene, start_image=start.index)
    assert nv.resolved_goal[1] == last
    agent = tango.sim.Agent(world.navmesh, ep.teach_poses[start.index])
    steps = []
    for _ in range(30):
        obs = world.renderer.render(agent.pose, ep.robot_camera)
        s = nv.step(obs.rgb, depth=obs.depth, instances=obs.instances)
        steps.append(s)
        agent.apply(s.displacement)
    assert all(s.localization != "lost" for s in steps)
    assert all(0.5 < s.confidence <= 1.0 for s in steps)  # matched every step: sure of the estimate
    assert steps[-1].to_dict()["confidence"] == pytest.approx(steps[-1].confidence)
    assert steps[-1].goal.costs.shape == (ep.robot_camera.height, ep.robot_camera.width)
    assert steps[-1].path_length <= steps[0].path_length  # closer to the goal along the graph
    features = world_map.feature_count
    nv.set_goal(tango.NavGoal.node(0), start_image=0)  # a new goal: the map's features are reused
    nv.reset(start_image=None)
    assert world_map.feature_count == features == world_map.map.image_count
    assert math.isfinite(nv.step(obs.rgb, depth=obs.depth, instances=obs.instances).dt_s)
