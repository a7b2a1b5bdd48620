"""tango.sim bindings: scenes from generated mesh files."""
import json

import numpy as np
import pytest

import tango

pytest.importorskip("tango.sim", reason="needs a simulator build")
from tango.sim import MeshImportOptions, import_hm3d_semantic, import_mesh  # noqa: E402


def box_obj(name, lo, hi, first_index):
    """OBJ text of one named axis-aligned box (8 corners, 12 triangles)."""
    corners = [[hi[k] if (i >> k) & 1 else lo[k] for k in range(3)] for i in range(8)]
    faces = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
             (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
    text = f"o {name}\n" + "".join(f"v {x} {y} {z}\n" for x, y, z in corners)
    return text + "".join(f"f {a + first_index} {b + first_index} {c + first_index}\n" for a, b, c in faces)


@pytest.fixture
def room_obj(tmp_path):
    path = tmp_path / "room.obj"
    path.write_text(box_obj("Chair_2", [0, 0, 0], [0.5, 1, 0.5], 1) + box_obj("sofa.001", [2, 0, 2], [4, 0.8, 3], 9))
    return path


def test_import_obj_instances_categories_bounds(room_obj):
    scene = import_mesh(room_obj)
    assert (scene.num_instances, scene.num_triangles, scene.num_vertices) == (2, 24, 16)
    chair, sofa = scene.instances
    assert (chair.id, chair.name, chair.category) == (1, "Chair_2", "chair")
    assert (sofa.id, sofa.category) == (2, "sofa")
    lo, hi = sofa.bounds
    assert lo == pytest.approx([2, 0, 2]) and hi == pytest.approx([4, 0.8, 3])
    assert scene.instance(2).name == "sofa.001" and scene.instance(3) is None
    assert scene.instances_of_categories(["chair"]) == [1]
    assert scene.vertices.shape == (16, 3) and scene.vertices.dtype == np.float32
    assert scene.triangles.shape == (24, 3) and scene.triangles.max() < 16
    assert list(np.unique(scene.triangle_instance)) == [1, 2]
    assert scene.vertex_colors.shape == (16, 3)  # material colour written to the vertices
    assert chair.texture.kind == tango.sim.TextureKind.VERTEX_COLOR
    scene.validate()


def test_import_options_and_side_file(room_obj, tmp_path):
    side = tmp_path / "cats.json"
    side.write_text(json.dumps({"Chair_2": "stool"}))
    options = MeshImportOptions(unit_scale=2.0, category_file=str(side))
    scene = import_mesh(str(room_obj), options)
    assert scene.instances[0].category == "stool"
    assert scene.instances[1].bounds[1] == pytest.approx([8, 1.6, 6])
    assert MeshImportOptions.from_dict(options.to_dict()) == options


def test_import_errors_raise_tango_error(room_obj, tmp_path):
    with pytest.raises(tango.Error, match="does not exist"):
        import_mesh(tmp_path / "absent.obj")
    (tmp_path / "x.stl").write_text("solid\n")
    with pytest.raises(tango.Error, match="not supported"):
        import_mesh(tmp_path / "x.stl")
    (tmp_path / "bad.glb").write_bytes(b"\x00" * 64)
    with pytest.raises(tango.Error, match="bad.glb"):
        import_mesh(tmp_path / "bad.glb")
    with pytest.raises(tango.Error, match="up_axis"):
        MeshImportOptions(up_axis="x")


def test_import_hm3d_semantic_pair(tmp_path):
    # Two boxes in one PLY, coloured by the table's colours.
    verts, faces = [], []
    for b, (color, lo, hi) in enumerate([((0xD5, 0xC4, 0xB6), (0, 0, 0), (2, 0.1, 2)),
                                         ((0x12, 0x34, 0x56), (1, 0.1, 1), (1.5, 1, 1.5))]):
        for i in range(8):
            verts.append([hi[k] if (i >> k) & 1 else lo[k] for k in range(3)] + list(color))
        faces += [(b * 8 + 0, b * 8 + 1, b * 8 + 2), (b * 8 + 1, b * 8 + 3, b * 8 + 2)]
    header = ("ply\nformat ascii 1.0\nelement vertex 16\nproperty float x\nproperty float y\nproperty float z\n"
              "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 4\n"
              "property list uchar int vertex_indices\nend_header\n")
    body = "".join(" ".join(str(x) for x in v) + "\n" for v in verts) + "".join(f"3 {a} {b} {c}\n" for a, b, c in faces)
    (tmp_path / "s.semantic.ply").write_text(header + body)
    (tmp_path / "s.semantic.txt").write_text('HM3D Semantic Annotations\n3,D5C4B6,"floor",0\n5,123456,"tv",1\n')
    scene = import_hm3d_semantic(tmp_path / "s.semantic.ply", tmp_path / "s.semantic.txt")
    assert [(i.id, i.category) for i in scene.instances] == [(3, "floor"), (5, "tv_monitor")]
    table = tango.sim.read_hm3d_semantic_table(tmp_path / "s.semantic.txt")
    assert [(o.id, o.color, o.region_id) for o in table] == [(3, [0xD5, 0xC4, 0xB6], 0), (5, [0x12, 0x34, 0x56], 1)]
    (tmp_path / "bad.txt").write_text('HM3D Semantic Annotations\n3,D5C4B6,"floor"\n')
    with pytest.raises(tango.Error, match="line 2"):
        import_hm3d_semantic(tmp_path / "s.semantic.ply", tmp_path / "bad.txt")
