"""tango.topomap + tango.perception: build a map, save/load round trip, goal node, planner
distances, localisation; bad inputs raise tango.Error."""
import numpy as np
import pytest

import tango
from tango import perception, topomap


@pytest.fixture(scope="module")
def gt_map(world):
    config = perception.perception_preset("gt")
    cam = world.episode.teach_camera
    meta = topomap.MapMetadata()
    meta.camera, meta.perception, meta.source = cam, config, world.episode.id
    seg = perception.Segmenter(config, cam, world.scene)
    match = perception.SegmentMatcher(config, cam, world.scene)
    return topomap.build_map(world.teach, seg, match, topomap.MapBuildConfig(), meta), match


def test_map_round_trip(gt_map, tmp_path):
    tmap, _ = gt_map
    assert tmap.image_count == len(tmap.segments) == len(tmap.images)
    tmap.save(tmp_path / "map")
    back = topomap.TopoMap.load(tmp_path / "map")
    assert back.image_count == tmap.image_count
    assert back.graph.node_count == tmap.graph.node_count
    assert [(e.a, e.b, e.kind) for e in back.graph.edges] == [(e.a, e.b, e.kind) for e in tmap.graph.edges]
    assert back.meta.source == tmap.meta.source and back.meta.camera == tmap.meta.camera
    for a, b in zip(back.images, tmap.images):
        assert np.array_equal(a, b) and a.dtype == np.uint8 and a.shape[2] == 3
    for a, b in zip(back.segments, tmap.segments):
        assert len(a) == len(b) and all(np.array_equal(a.full_mask(i), b.full_mask(i)) for i in range(len(a)))


def test_goal_node_and_distances(world, gt_map):
    tmap, _ = gt_map
    last = tmap.image_count - 1
    goal = topomap.select_goal_node(tmap, last, world.teach[last].instances == world.episode.goal_instance_id)
    assert goal is not None and goal.iou > 0.5
    assert tmap.graph.node(goal.node).instance_id == world.episode.goal_instance_id
    assert topomap.select_goal_node(tmap, last, np.zeros((240, 320), bool)) is None
    planner = topomap.GlobalPlanner(tmap.graph, topomap.goal_targets(tmap.graph, goal.node))
    d = planner.distances
    assert d.shape == (tmap.graph.node_count,) and d[goal.node] == 0 and planner.distance(goal.node) == 0
    assert np.array_equal(d, topomap.graph_distances(tmap.graph, planner.targets))
    # A neighbour's distance is at most the node's plus the edge weight.
    for node in range(0, tmap.graph.node_count, 37):
        for nb, w in tmap.graph.neighbours(node):
            assert d[nb] <= d[node] + w or d[node] == topomap.UNREACHABLE


def test_localiser_and_goal_source_on_a_teach_frame(world, gt_map):
    tmap, match = gt_map
    last = tmap.image_count - 1
    goal = topomap.select_goal_node(tmap, last, world.teach[last].instances == world.episode.goal_instance_id)
    seg = perception.Segmenter(perception.perception_preset("gt"), world.episode.teach_camera, world.scene)
    frame = world.teach[last - 1]
    segments = seg.segment(frame)
    result = topomap.Localizer(tmap, match, last, start_image=last - 2).localize(frame, segments)
    assert result.status == topomap.LocalizeStatus.LOCALIZED and result.matches
    assert result.window[0] <= result.image < result.window[1] and result.window[1] <= last + 1
    mask = topomap.TopologicalGoalSource(tmap, match, goal.node).step(frame, segments)
    assert mask.costs.shape == frame.depth.shape and mask.costs.dtype == np.float32
    assert not mask.lost and mask.segment_array().shape == (len(mask.pairs), 3)
    assert mask.costs.min() < topomap.UNKNOWN_COST


def test_map_from_own_segments_and_correspondences():
    h, w = 40, 60
    masks = []
    for x in (0, 20, 40):
        m = np.zeros((h, w), bool)
        m[:, x:x + 20] = True
        masks.append(m)
    segs = [perception.Segments(masks), perception.Segments(masks[:2])]
    images = [np.zeros((h, w, 3), np.uint8)] * 2
    meta = topomap.MapMetadata()
    meta.camera = tango.CameraConfig(width=w, height=h)
    tmap = topomap.build_map_from_segments(images, segs, {(0, 1): [(0, 0), (1, 1)]}, meta)
    assert tmap.graph.node_count == 5 and tmap.image_count == 2
    kinds = {(e.a, e.b): e.kind for e in tmap.graph.edges}
    assert kinds[(0, 3)] == topomap.EdgeKind.INTER and kinds[(0, 1)] == topomap.EdgeKind.INTRA
    planner = topomap.GlobalPlanner(tmap.graph, [4])
    assert planner.distance(1) == 0 and planner.distance(3) == 1
    # No correspondence joins the images: sequence edges do, unless turned off.
    bridged = topomap.build_map_from_segments(images, segs, {}, meta)
    sequence = [(e.a, e.b) for e in bridged.graph.edges if e.kind == topomap.EdgeKind.SEQUENCE]
    assert sequence and all(a < 3 <= b for a, b in sequence)
    assert topomap.GlobalPlanner(bridged.graph, [4]).distance(0) < 1000
    apart = topomap.build_map_from_segments(images, segs, {}, meta, bridge_gaps=False)
    assert all(e.kind == topomap.EdgeKind.INTRA for e in apart.graph.edges)
    with pytest.raises(tango.Error, match="segment out of range"):
        topomap.build_map_from_segments(images, segs, {(0, 1): [(0, 7)]}, meta)
    with pytest.raises(tango.Error, match="images"):
        topomap.build_map_from_segments(images, segs, {(0, 5): [(0, 0)]}, meta)
    with pytest.raises(tango.Error, match="empty"):
        perception.Segments([np.zeros((h, w), bool)])
    with pytest.raises(tango.Error, match="size"):
        perception.Segments([masks[0], masks[1][:10]])


def test_bad_map_inputs_raise(gt_map, tmp_path):
    tmap, match = gt_map
    with pytest.raises(tango.Error):
        topomap.TopoMap.load(tmp_path / "missing")
    (tmp_path / "broken").mkdir()
    (tmp_path / "broken" / "map.json").write_text("{not json")
    with pytest.raises(tango.Error):
        topomap.load_map(tmp_path / "broken")
    with pytest.raises(tango.Error, match="goal_image"):
        topomap.Localizer(tmap, match, tmap.image_count + 3)
    with pytest.raises(tango.Error, match="goal_node"):
        topomap.TopologicalGoalSource(tmap, match, -1)
    with pytest.raises(tango.Error, match="node"):
        tmap.graph.neighbours(10 ** 6)
    with pytest.raises(tango.Error):
        topomap.select_goal_node(tmap, 999, np.ones((240, 320), bool))
    with pytest.raises(tango.Error, match="segmenter|unknown|expected"):
        perception.Segmenter(perception.PerceptionConfig(segmenter="magic"))
    with pytest.raises(tango.Error):
        perception.Segmenter(perception.perception_preset("dnn"))  # no ONNX models here
