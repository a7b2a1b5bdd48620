#!/usr/bin/python3
"""Bad-input sweep of the `tango` CLI.

Generates several hundred damaged inputs across every command (npy, PNG/TIFF, map folders,
episode.json/dataset.json, YAML configs, --set overrides, segment text files, mesh files,
numeric options, paths such as /dev/zero, symlink loops, files used as folders, huge
arguments, output folders that are not tango's), runs each with a time and a memory limit
and classifies the outcome:

  clean      exit 1 and exactly one 'tango: error:' line on stderr (and nothing damaged)
  ok         a positive control that must succeed did (exit 0)
  crash      killed by a signal, or another exit status (70 = tango's internal error)
  hang       still running at the time limit
  accepted   exit 0 although the input is bad (silent acceptance)
  damaged    the command left a temporary behind or changed a file or folder of the user's
  unbounded  'out of memory': the memory limit was reached
  sweep-bug  the case could not be started (a bug of this script)

Exit status 0 only when every case is clean (or ok, for the controls).

  bad_input_sweep.py --tango BUILD/bin/tango [--quick] [--jobs 2] [--work DIR] [--keep]

--quick (what CTest runs) skips the slow cases (eval runs, meshes that stall the parser
until its timeout) and, in families of more than 30 cases, every second case.
"""
import argparse
import concurrent.futures
import dataclasses
import gzip
import io
import json
import os
import pathlib
import re
import resource
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zipfile
from typing import Callable, List, Optional

import numpy as np

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[1]
HUGE = "x" * 120000  # the longest single argument Linux passes is 128 KiB (MAX_ARG_STRLEN)


def fnv1a64(data: bytes) -> str:
    h = 14695981039346656037
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


@dataclasses.dataclass
class Case:
    family: str
    name: str
    args: List[str]                                   # '{d}' = the case folder, '{fx}' = fixtures
    setup: Optional[Callable[[pathlib.Path], None]] = None
    check: Optional[Callable[[pathlib.Path], Optional[str]]] = None  # returns a damage message
    expect_ok: bool = False
    slow: bool = False
    timeout_s: float = 60.0


@dataclasses.dataclass
class Outcome:
    case: Case
    klass: str
    rc: Optional[int]
    seconds: float
    detail: str


# ---------------------------------------------------------------------------- fixtures

def run_tango(tango, args, cwd):
    r = subprocess.run([tango] + args, cwd=cwd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"fixture command failed: tango {' '.join(args)}\n{r.stdout}\n{r.stderr}")


def write_npy_raw(path, header_dict: str, data: bytes, version=1):
    header = header_dict + "\n"
    if version == 1:
        head = b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header))
    else:
        head = b"\x93NUMPY" + bytes([version, 0]) + struct.pack("<I", len(header))
    pathlib.Path(path).write_bytes(head + header.encode("latin1") + data)


def make_fixtures(tango, fx: pathlib.Path):
    fx.mkdir(parents=True, exist_ok=True)
    # A one-episode dataset with short teach runs, and its map.
    run_tango(tango, ["dataset", "make", "--out", str(fx / "ds"), "--houses", "1", "--episodes-per-house", "1",
                      "--set", "episode.max_poses=40", "-q"], fx)
    index = json.loads((fx / "ds" / "dataset.json").read_text())
    episode = fx / "ds" / index["episodes"][0]
    (fx / "episode_name").write_text(index["episodes"][0])
    run_tango(tango, ["map", "build", "--episode", str(episode), "--out", str(fx / "map"), "--quiet"], fx)
    # Controller inputs (320 x 240): floor below the horizon, goal costs rising to the left.
    depth = np.full((240, 320), 2.5, np.float32)
    trav = np.zeros((240, 320), np.uint8)
    trav[150:, :] = 1
    goal = np.tile(np.linspace(5, 1, 320, dtype=np.float32), (240, 1))
    np.save(fx / "depth.npy", depth)
    np.save(fx / "trav.npy", trav)
    np.save(fx / "goal.npy", goal)
    (fx / "segments.txt").write_text("# cost x y\n1.0 100 120\n2.0 200 130\n")
    # A small valid mesh: a floor and a box.
    (fx / "room.obj").write_text(
        "o floor\nv 0 0 0\nv 6 0 0\nv 6 0 6\nv 0 0 6\nf 1 3 2\nf 1 4 3\n"
        "o box_1\nv 2 0 2\nv 3 0 2\nv 3 1 2\nv 2 1 2\nf 5 6 7\nf 5 7 8\n")
    (fx / "user_folder").mkdir()
    (fx / "a_file.txt").write_text("user data\n")


# ---------------------------------------------------------------------------- helpers

def control(fx="{fx}", depth="{fx}/depth.npy", trav="{fx}/trav.npy", goal="{fx}/goal.npy", extra=()):
    return ["control", "step", "--depth", depth, "--traversable", trav, "--goal-mask", goal] + list(extra)


def write(rel: str, data):
    def setup(d: pathlib.Path):
        p = d / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(data, bytes):
            p.write_bytes(data)
        else:
            p.write_text(data)
    return setup


def symlink(rel: str, target: str):
    def setup(d: pathlib.Path):
        p = d / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        t = target.replace("{d}", str(d))
        os.symlink(t, p)
    return setup


def fifo(rel: str):
    def setup(d: pathlib.Path):
        os.mkfifo(d / rel)
    return setup


def chain(*setups):
    def setup(d):
        for s in setups:
            if s:
                s(d)
    return setup


def unchanged(rel_or_abs: str, content: Optional[str] = None):
    """The file (or folder listing) at `rel_or_abs` is still what it was."""
    def check(d: pathlib.Path):
        p = pathlib.Path(rel_or_abs.replace("{d}", str(d)))
        if not p.exists():
            return f"{p} was deleted"
        if p.is_dir():
            names = sorted(x.name for x in p.iterdir())
            if names != ["keep.txt"]:
                return f"{p} now holds {names[:5]}"
            if (p / "keep.txt").read_text() != "mine\n":
                return f"{p}/keep.txt changed"
        elif content is not None and p.read_text() != content:
            return f"{p} was overwritten"
        return None
    return check


def user_folder(rel: str):
    def setup(d):
        (d / rel).mkdir(parents=True)
        (d / rel / "keep.txt").write_text("mine\n")
    return setup


# Path values that must be refused wherever a file or folder is read (`ext`: the name's ending).
def bad_paths(ext=".npy"):
    return [
        ("missing", "{d}/missing" + ext, None),
        ("dev_zero", "/dev/zero", None),
        ("symlink_to_dev_zero", "{d}/zero" + ext, symlink("zero" + ext, "/dev/zero")),
        ("folder", "{d}/folder" + ext, lambda d: (d / ("folder" + ext)).mkdir()),
        ("fifo", "{d}/fifo" + ext, fifo("fifo" + ext)),
        ("symlink_loop", "{d}/loop" + ext,
         chain(symlink("loop" + ext, "{d}/loop2" + ext), symlink("loop2" + ext, "{d}/loop" + ext))),
        ("file_as_folder", "{fx}/a_file.txt/x" + ext, None),
        ("huge_name", "{d}/" + HUGE + ext, None),
        ("empty", "", None),
    ]


# ---------------------------------------------------------------------------- families

def npy_cases():
    ok_header = "{'descr': '<f4', 'fortran_order': False, 'shape': (240, 320), }"
    data = np.full((240, 320), 2.0, np.float32).tobytes()
    variants = [
        ("long_spaces", "{'descr': '<f4', 'fortran_order': False, 'shape': (240, 320)," + " " * 60000 + "}", data),
        ("long_descr", "{'descr': '" + "f" * 30000 + "', 'fortran_order': False, 'shape': (240, 320), }", data),
        ("long_shape", "{'descr': '<f4', 'fortran_order': False, 'shape': (" + "1, " * 10000 + "), }", data),
        ("negative_shape", "{'descr': '<f4', 'fortran_order': False, 'shape': (-240, -320), }", data),
        ("huge_shape_small_file", "{'descr': '<f8', 'fortran_order': False, 'shape': (1048575, 1048575, 4), }", b""),
        ("zero_dim", "{'descr': '<f4', 'fortran_order': False, 'shape': (0, 320), }", b""),
        ("one_dim", "{'descr': '<f4', 'fortran_order': False, 'shape': (76800,), }", data),
        ("four_dims", "{'descr': '<f4', 'fortran_order': False, 'shape': (1, 1, 240, 320), }", data),
        ("five_channels", "{'descr': '<f4', 'fortran_order': False, 'shape': (240, 64, 5), }", data),
        ("big_endian", "{'descr': '>f4', 'fortran_order': False, 'shape': (240, 320), }", data),
        ("fortran", "{'descr': '<f4', 'fortran_order': True, 'shape': (240, 320), }", data),
        ("complex", "{'descr': '<c8', 'fortran_order': False, 'shape': (240, 160), }", data),
        ("structured", "{'descr': [('a', '<f4')], 'fortran_order': False, 'shape': (240, 320), }", data),
        ("truncated_data", ok_header, data[:1000]),
        ("extra_data", ok_header, data + b"\0" * 64),
        ("no_descr", "{'fortran_order': False, 'shape': (240, 320), }", data),
        ("unknown_key", "{'descr': '<f4', 'fortran_order': False, 'shape': (240, 320), 'x': 1}", data),
        ("unclosed", "{'descr': '<f4', 'fortran_order': False, 'shape': (240, 320", data),
        ("not_a_dict", "[1, 2, 3]", data),
        ("huge_number", "{'descr': '<f4', 'fortran_order': False, 'shape': (99999999999999999999999, 320), }", data),
    ]
    cases = []
    for opt in ("depth", "goal", "trav"):
        for name, header, payload in variants:
            if opt == "trav":  # the traversable mask is uint8: a quarter of the bytes
                header = header.replace("<f4", "|u1")
                payload = payload[:len(payload) // 4] if len(payload) == len(data) else payload
            def setup(d, header=header, payload=payload):
                write_npy_raw(d / "x.npy", header, payload)
            args = control(**{opt: "{d}/x.npy"})
            # Padding a valid header with spaces is allowed (it crashed the regex parser).
            cases.append(Case("npy", f"{opt}_{name}", args, setup, expect_ok=name == "long_spaces"))
        for vname, version, header in [("v2_huge_header_len", 2, None), ("v9", 9, None)]:
            def setup(d, version=version):
                if version == 2:
                    (d / "x.npy").write_bytes(b"\x93NUMPY\x02\x00" + struct.pack("<I", 0xFFFFFFF0) + b"{")
                else:
                    write_npy_raw(d / "x.npy", ok_header, data, version=9)
            cases.append(Case("npy", f"{opt}_{vname}", control(**{opt: "{d}/x.npy"}), setup))
        cases.append(Case("npy", f"{opt}_bad_magic", control(**{opt: "{d}/x.npy"}), write("x.npy", b"NOTNUMPY" * 8)))
        cases.append(Case("npy", f"{opt}_empty", control(**{opt: "{d}/x.npy"}), write("x.npy", b"")))
    # NaN / negative depth values are bad data of a valid file.
    def nan_depth(d):
        a = np.full((240, 320), 2.0, np.float32)
        a[10, 10] = np.nan
        np.save(d / "x.npy", a)
    cases.append(Case("npy", "depth_nan_value", control(depth="{d}/x.npy"), nan_depth))
    def neg_depth(d):
        np.save(d / "x.npy", np.full((240, 320), -1.0, np.float32))
    cases.append(Case("npy", "depth_negative_value", control(depth="{d}/x.npy"), neg_depth))
    def wrong_size(d):
        np.save(d / "x.npy", np.full((120, 160), 1.0, np.float32))
    cases.append(Case("npy", "goal_wrong_size", control(goal="{d}/x.npy"), wrong_size))
    return cases


def image_cases():
    import zlib

    def png(width, height, bitdepth=8, colour=0, body=None):
        def chunk(t, payload):
            c = struct.pack(">I", len(payload)) + t + payload
            return c + struct.pack(">I", zlib.crc32(t + payload) & 0xFFFFFFFF)
        ihdr = struct.pack(">IIBBBBB", width, height, bitdepth, colour, 0, 0, 0)
        raw = body if body is not None else zlib.compress(b"\0" * 10)
        return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", raw) + chunk(b"IEND", b"")

    def tiff_header(width, height):
        entries = [(256, 4, 1, width), (257, 4, 1, height), (258, 3, 1, 32), (277, 3, 1, 1), (273, 4, 1, 8),
                   (279, 4, 1, 4)]
        ifd = struct.pack("<H", len(entries)) + b"".join(struct.pack("<HHII", *e) for e in entries) + b"\0\0\0\0"
        return b"II*\0" + struct.pack("<I", 12) + b"\0\0\0\0" + ifd

    rgb = np.zeros((240, 320, 3), np.uint8)
    variants = [
        ("random_bytes.png", bytes(range(256)) * 8),
        ("truncated.png", png(320, 240)[:40]),
        ("huge_dims.png", png(100000, 100000)),
        ("huge_width.png", png(0xFFFFFFFF, 1)),
        ("zero_dims.png", png(0, 0)),
        ("bad_zlib.png", png(320, 240, body=b"not zlib at all")),
        ("huge_dims.tif", tiff_header(60000, 60000)),
        ("truncated.tif", tiff_header(320, 240)[:20]),
        ("gif_disguised.png", b"GIF89a" + b"\0" * 100),
        ("bmp_disguised.tif", b"BM" + b"\0" * 100),
        ("empty.png", b""),
    ]
    cases = []
    for opt in ("depth", "goal", "trav"):
        for name, data in variants:
            cases.append(Case("image", f"{opt}_{name}", control(**{opt: "{d}/" + name}), write(name, data)))
    return cases


def segment_cases():
    texts = [
        ("garbage_line", "1.0 100 120\nhello world\n"),
        ("nan", "nan 100 120\n1 2 3\n"),
        ("inf_cost", "inf 100 120\n1 2 3\n"),
        ("far_centroid", "0.5 1e22 120\n1.5 10 20\n"),
        ("negative_x", "0.5 -100 120\n1.5 10 20\n"),
        ("x_past_width", "0.5 320.5 120\n1.5 10 20\n"),
        ("negative_y", "0.5 100 -1\n1.5 10 20\n"),
        ("four_columns", "0.5 100 120 7\n"),
        ("two_columns", "0.5 100\n"),
        ("cost_only", "0.5\n"),
        ("binary", "\x00\x01\x02\xff\xfe"),
        ("huge_number", "1e400 100 120\n1 2 3\n"),
    ]
    cases = [Case("segments", name, control(extra=["--segments", "{d}/s.txt"]), write("s.txt", text))
             for name, text in texts]
    def far_npy(d):
        np.save(d / "s.npy", np.array([[0.5, 1e22, 10.0], [1.5, 10.0, 20.0]], np.float32))
    cases.append(Case("segments", "npy_far_centroid", control(extra=["--segments", "{d}/s.npy"]), far_npy))
    for name, value, setup in bad_paths(".txt"):
        cases.append(Case("segments", "path_" + name, control(extra=["--segments", value]), setup))
    return cases


def path_cases(ep, quick):
    """Every option or positional that reads a path, with each bad path value."""
    readers = [
        ("control_depth", lambda v: control(depth=v)),
        ("control_traversable", lambda v: control(trav=v)),
        ("control_goal", lambda v: control(goal=v)),
        ("control_config", lambda v: control(extra=["--config", v])),
        ("config_show", lambda v: ["config", "show", "--config", v]),
        ("dataset_make_config", lambda v: ["dataset", "make", "--out", "{d}/out", "--config", v]),
        ("dataset_check", lambda v: ["dataset", "check", v]),
        ("eval_dataset", lambda v: ["eval", "--dataset", v, "--out", "{d}/out"]),
        ("eval_config", lambda v: ["eval", "--dataset", "{fx}/ds", "--out", "{d}/out", "--config", v]),
        ("eval_report", lambda v: ["eval", "report", v]),
        ("map_build_episode", lambda v: ["map", "build", "--episode", v, "--out", "{d}/map"]),
        ("map_show", lambda v: ["map", "show", v, "--out", "{d}/m.png"]),
        ("perception_dataset", lambda v: ["perception", "check", "--dataset", v, "-q"]),
        ("perception_config", lambda v: ["perception", "check", "--dataset", "{fx}/ds", "--config", v, "-q"]),
        ("scene_mesh", lambda v: ["scene", "show", "--mesh", v, "--out", "{d}/s.png"]),
        ("scene_episode", lambda v: ["scene", "show", "--episode", v, "--out", "{d}/s.png"]),
    ]
    cases = []
    for rname, make in readers:
        ext = ".npy" if rname.startswith("control_") and "config" not in rname else \
            ".yaml" if "config" in rname else ".obj" if rname == "scene_mesh" else ""
        for pname, value, setup in bad_paths(ext):
            cases.append(Case("paths", f"{rname}_{pname}", make(value), setup))
    return cases


def numeric_cases():
    opts = [
        (control, "--hfov", ["0", "-5", "nan", "inf", "1e400", "720"]),
        (control, "--depth-scale", ["0", "-1", "nan"]),
        (lambda extra: ["dataset", "make", "--out", "{d}/out"] + extra, "--houses", ["0", "-1", "010", "0x10", "1000000000000"]),
        (lambda extra: ["dataset", "make", "--out", "{d}/out", "--houses", "1"] + extra, "--seed", ["-1", "1.5", "18446744073709551616"]),
        (lambda extra: ["dataset", "make", "--out", "{d}/out", "--houses", "1"] + extra, "--episodes-per-house", ["0", "-3"]),
        (lambda extra: ["dataset", "make", "--out", "{d}/out", "--houses", "1"] + extra, "--threads", ["-1"]),
        (lambda extra: ["render", "--house", "1", "--out", "{d}/r.png"] + extra, "--width", ["0", "-5", "100000"]),
        (lambda extra: ["render", "--house", "1", "--out", "{d}/r.png"] + extra, "--height", ["0", "99999999999"]),
        (lambda extra: ["render", "--house", "1", "--out", "{d}/r.png"] + extra, "--hfov", ["0", "nan", "180"]),
        (lambda extra: ["render", "--house", "1", "--out", "{d}/r.png", "--z", "1"] + extra, "--x", ["nan", "inf"]),
        (lambda extra: ["render", "--house", "1", "--out", "{d}/r.png"] + extra, "--yaw", ["inf"]),
        (lambda extra: ["render", "--house", "1", "--out", "{d}/r.png", "--topdown"] + extra, "--resolution", ["0", "-1", "nan"]),
        (lambda extra: ["render", "--house", "1", "--out", "{d}/r.png"] + extra, "--max-depth", ["-1", "0"]),
        (lambda extra: ["render", "--out", "{d}/r.png"] + extra, "--house", ["-1", "abc"]),
        (lambda extra: ["render", "--house", "1", "--out", "{d}/r.png"] + extra, "--camera-height", ["nan", "-1"]),
        (lambda extra: ["eval", "--dataset", "{fx}/ds", "--out", "{d}/out"] + extra, "--max-steps", ["-1", "0"]),
        (lambda extra: ["eval", "--dataset", "{fx}/ds", "--out", "{d}/out"] + extra, "--success-distance", ["-1", "nan", "0"]),
        (lambda extra: ["eval", "--dataset", "{fx}/ds", "--out", "{d}/out"] + extra, "--threads", ["-1"]),
        (lambda extra: ["eval", "--dataset", "{fx}/ds", "--out", "{d}/out"] + extra, "--record", ["-1"]),
        (lambda extra: ["eval", "--out", "{d}/out"] + extra, "--generate", ["0", "-2"]),
        (lambda extra: ["eval", "--generate", "1", "--out", "{d}/out"] + extra, "--seed", ["-1"]),
        (lambda extra: ["eval", "--generate", "1", "--out", "{d}/out"] + extra, "--episodes-per-house", ["0"]),
        (lambda extra: ["perception", "check", "--dataset", "{fx}/ds", "-q"] + extra, "--episodes", ["-1"]),
        (lambda extra: ["perception", "check", "--dataset", "{fx}/ds", "-q"] + extra, "--robot-stride", ["0"]),
        (lambda extra: ["perception", "check", "--dataset", "{fx}/ds", "-q"] + extra, "--views-per-pose", ["0"]),
        (lambda extra: ["perception", "check", "--dataset", "{fx}/ds", "-q"] + extra, "--tolerance", ["-1"]),
        (lambda extra: ["map", "build", "--episode", "{ep}", "--out", "{d}/map", "--quiet"] + extra, "--window", ["0", "-1", "100000"]),
        (lambda extra: ["map", "show", "{fx}/map", "--out", "{d}/m.png"] + extra, "--columns", ["0", "-1"]),
        (lambda extra: ["map", "show", "{fx}/map", "--out", "{d}/m.png"] + extra, "--scale", ["0", "nan", "-2"]),
        (lambda extra: ["map", "show", "{fx}/map", "--out", "{d}/m.png"] + extra, "--first", ["-1", "100000"]),
        (lambda extra: ["map", "show", "{fx}/map", "--out", "{d}/m.png"] + extra, "--max-images", ["0", "-1"]),
        (lambda extra: ["scene", "show", "--out", "{d}/s.png"] + extra, "--house", ["-1"]),
        (lambda extra: ["demo", "--out", "{d}/demo"] + extra, "--houses", ["0", "-1"]),
        (lambda extra: ["demo", "--out", "{d}/demo"] + extra, "--seed", ["-1"]),
        (lambda extra: ["demo", "--out", "{d}/demo"] + extra, "--threads", ["-3"]),
        (lambda extra: ["demo", "--out", "{d}/demo"] + extra, "--episodes-per-house", ["0"]),
    ]
    cases = []
    for make, opt, values in opts:
        for v in values:
            args = make([opt, v]) if make is not control else control(extra=[opt, v])
            command = args[0] + ("" if args[1].startswith("-") else "_" + args[1])
            cases.append(Case("numbers", f"{command}_{opt[2:]}={v}", args))
    return cases


CONFIG_COMMANDS = [
    ("control", lambda cfg: control(extra=["--config", cfg])),
    ("config_show", lambda cfg: ["config", "show", "--config", cfg]),
    ("dataset_make", lambda cfg: ["dataset", "make", "--out", "{d}/out", "--houses", "1", "--config", cfg]),
    ("eval", lambda cfg: ["eval", "--dataset", "{fx}/ds", "--out", "{d}/out", "--config", cfg]),
    ("perception", lambda cfg: ["perception", "check", "--dataset", "{fx}/ds", "-q", "--config", cfg]),
]


def yaml_cases():
    # Keys valid for each command's config (a list where a scalar is expected etc.).
    keys = {"control": ("v_m", "bev", "bev.cell_size_m"), "config_show": ("max_steps", "tango", "tango.kp"),
            "dataset_make": ("houses", "house", "house.min_rooms"), "eval": ("max_steps", "tango", "tango.kp"),
            "perception": ("max_steps", "tango", "tango.kp")}
    cases = []
    for cname, make in CONFIG_COMMANDS:
        scalar, group, nested = keys[cname]
        outer, inner = nested.split(".")
        texts = [
            ("unknown_key", "no_such_key: 1\n"),
            ("list_for_scalar", f"{scalar}: [1, 2]\n"),
            ("map_for_scalar", f"{scalar}: {{a: 1}}\n"),
            ("scalar_for_group", f"{group}: 5\n"),
            ("list_for_nested_scalar", f"{outer}:\n  {inner}: [0.1]\n"),
            ("map_key", "? [a, b]\n: 1\n"),
            ("not_yaml", "a: [unclosed\n"),
            ("deep_nesting", "a: " + "[" * 5000 + "]" * 5000 + "\n"),
            ("binary", "\x00\x01\xff: \x02\n"),
            ("string_for_number", f"{scalar}: many\n"),
            ("negative", f"{scalar}: -5\n"),
            ("huge_number", f"{scalar}: 1e400\n"),
            ("root_list", "- 1\n- 2\n"),
            ("alias_bomb", "a: &a [x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a]\n"
                           "c: [*b, *b, *b, *b, *b, *b, *b, *b]\n"),
        ]
        for tname, text in texts:
            cases.append(Case("yaml", f"{cname}_{tname}", make("{d}/c.yaml"), write("c.yaml", text)))
        cases.append(Case("yaml", f"{cname}_config_is_folder", make("{d}"), None))
    return cases


SET_COMMANDS = [
    ("config_show", lambda s: ["config", "show"] + s, "max_steps", "tango", "tango.kp", "controllers"),
    ("control", lambda s: control(extra=s), "v_m", "bev", "bev.cell_size_m", None),
    ("dataset_make", lambda s: ["dataset", "make", "--out", "{d}/out", "--houses", "1"] + s, "houses", "house",
     "house.min_rooms", None),
    ("scene_show", lambda s: ["scene", "show", "--house", "1", "--out", "{d}/s.png"] + s, "navmesh.agent_radius_m",
     "navmesh", "top_down.metres_per_pixel", None),
]


def set_cases():
    cases = []
    for cname, make, scalar, group, nested, listkey in SET_COMMANDS:
        values = [
            ("newline_injection", f"{scalar}=1\nthreads: 5"),
            ("newline_injection_nested", f"{nested}=1\n{group}: {{}}"),
            ("unknown_key", "no_such_key=1"),
            ("unknown_nested_key", f"{group}.no_such_key=1"),
            ("no_equals", scalar),
            ("empty_key", "=1"),
            ("empty_component", f"{group}..x=1"),
            ("through_a_scalar", f"{scalar}.x=1"),
            ("map_value", f"{scalar}={{a: 1}}"),
            ("list_value", f"{scalar}=[1, 2]"),
            ("scalar_for_group", f"{group}=5"),
            ("not_yaml", f"{scalar}=[unclosed"),
            ("wrong_type", f"{scalar}=abc"),
            ("nan", f"{nested}=.nan"),
            ("huge_value", f"{scalar}=" + HUGE),
            ("huge_key", HUGE + "=1"),
            ("yaml_document_marker", f"{scalar}=1\n---\n{scalar}: 2"),
        ]
        if listkey:
            values.append(("list_wrong_member", f"{listkey}=[robohop, magic]"))
            values.append(("list_nested", f"{listkey}=[[robohop]]"))
        for vname, v in values:
            cases.append(Case("set", f"{cname}_{vname}", make(["--set", v])))
    return cases


def map_json_edit(path_in_map: str, edit: Callable):
    """Copies the fixture map, edits one JSON file, refreshes its size and checksum in map.json."""
    def setup(d: pathlib.Path):
        m = d / "map"
        shutil.copytree(FX / "map", m)
        f = m / path_in_map
        doc = json.loads(f.read_text())
        edit(doc)
        f.write_text(json.dumps(doc))
        if path_in_map != "map.json":
            meta = json.loads((m / "map.json").read_text())
            data = f.read_bytes()
            meta["files"][path_in_map] = {"bytes": len(data), "fnv1a64": fnv1a64(data)}
            (m / "map.json").write_text(json.dumps(meta))
    return setup


def map_raw(edit: Callable):
    def setup(d):
        shutil.copytree(FX / "map", d / "map")
        edit(d / "map")
    return setup


def set_key(*path_and_value):
    *path, value = path_and_value
    def edit(doc):
        node = doc
        for k in path[:-1]:
            node = node[k]
        if value is DELETE:
            del node[path[-1]]
        else:
            node[path[-1]] = value
    return edit


DELETE = object()


def map_cases():
    show = ["map", "show", "{d}/map", "--out", "{d}/m.png"]
    meta_edits = [
        ("window_negative", ("window", -1)), ("window_bool", ("window", True)), ("version_true", ("version", True)),
        ("version_2", ("version", 2)), ("goal_instance_negative", ("goal_instance_id", -1)),
        ("goal_instance_float", ("goal_instance_id", 1.5)), ("goal_node_negative", ("goal_node", -3)),
        ("goal_node_huge", ("goal_node", 10 ** 9)), ("camera_empty", ("camera", {})),
        ("camera_width_string", ("camera", "width", "320")), ("camera_width_zero", ("camera", "width", 0)),
        ("camera_unknown_key", ("camera", "lens", 1)), ("perception_unknown", ("perception", "magic", 1)),
        ("image_count_zero", ("image_count", 0)), ("image_count_huge", ("image_count", 10 ** 7)),
        ("image_count_string", ("image_count", "3")), ("has_images_string", ("has_images", "yes")),
        ("node_count_wrong", ("node_count", 1)), ("edge_count_negative", ("edge_count", -1)),
        ("files_not_object", ("files", [])), ("files_entry_string", ("files", "graph.json", "x")),
        ("files_bytes_negative", ("files", "graph.json", "bytes", -1)), ("source_number", ("source", 5)),
        ("magic_wrong", ("magic", "tango-topomaq")), ("no_window", ("window", DELETE)),
    ]
    cases = [Case("map", "meta_" + n, show, map_json_edit("map.json", set_key(*e))) for n, e in meta_edits]
    seg_edits = [
        ("bbox_overflow", ("segments", 0, "bbox", [2147483647, 0, 2147483647, 1])),
        ("bbox_negative", ("segments", 0, "bbox", [-5, 0, 10, 10])),
        ("bbox_float", ("segments", 0, "bbox", [0.5, 0, 10, 10])),
        ("bbox_three", ("segments", 0, "bbox", [0, 0, 10])),
        ("area_wrong", ("segments", 0, "area", 1)),
        ("area_negative", ("segments", 0, "area", -1)),
        ("rle_short", ("segments", 0, "rle", [1, 2])),
        ("rle_negative", ("segments", 0, "rle", [-1, 2])),
        ("rle_huge", ("segments", 0, "rle", [4294967295, 4294967295])),
        ("centroid_string", ("segments", 0, "centroid", ["a", 1])),
        ("centroid_huge", ("segments", 0, "centroid", [1e300, 1])),
        ("instance_negative", ("segments", 0, "instance_id", -1)),
        ("descriptor_strings", ("segments", 0, "descriptor", ["a"])),
        ("width_huge", ("width", 2 ** 31)),
        ("segments_not_list", ("segments", {"a": 1})),
        ("segment_not_object", ("segments", 0, 5)),
    ]
    cases += [Case("map", "segments_" + n, show, map_json_edit("segments/00000.json", set_key(*e)))
              for n, e in seg_edits]
    graph_edits = [
        ("node_image_out_of_range", ("nodes", 0, 0, 999)), ("node_image_string", ("nodes", 0, 0, "0")),
        ("node_short", ("nodes", 0, [0, 0])), ("edge_out_of_range", ("edges", 0, [0, 10 ** 6, 0])),
        ("edge_kind_2", ("edges", 0, 2, 2)), ("edge_self", ("edges", 0, [0, 0, 0])),
        ("nodes_not_list", ("nodes", 5)), ("node_instance_negative", ("nodes", 0, 9, -1)),
        ("node_centroid_bool", ("nodes", 0, 3, True)),
    ]
    cases += [Case("map", "graph_" + n, show, map_json_edit("graph.json", set_key(*e))) for n, e in graph_edits]

    def replace_with(rel, make):
        def edit(m):
            p = m / rel
            p.unlink()
            make(p)
        return edit
    raws = [
        ("segments_symlink_loop", replace_with("segments/00000.json", lambda p: os.symlink(p, p))),
        ("segments_dev_zero", replace_with("segments/00000.json", lambda p: os.symlink("/dev/zero", p))),
        ("segments_folder", replace_with("segments/00000.json", lambda p: p.mkdir())),
        ("graph_fifo", replace_with("graph.json", lambda p: os.mkfifo(p))),
        ("map_json_dev_zero", replace_with("map.json", lambda p: os.symlink("/dev/zero", p))),
        ("map_json_symlink_loop", replace_with("map.json", lambda p: os.symlink(p, p))),
        ("map_json_garbage", replace_with("map.json", lambda p: p.write_bytes(b"\xff\xfe{{{"))),
        ("map_json_deep", replace_with("map.json", lambda p: p.write_text("[" * 100000 + "]" * 100000))),
        ("graph_truncated", lambda m: (m / "graph.json").write_bytes((m / "graph.json").read_bytes()[:20])),
        ("segments_missing", lambda m: (m / "segments/00000.json").unlink()),
        ("image_corrupt", lambda m: (m / "images/00000.png").write_bytes(b"\x89PNG" + b"\0" * 200)),
    ]
    cases += [Case("map", n, show, map_raw(e)) for n, e in raws]
    cases.append(Case("map", "map_is_a_file", ["map", "show", "{fx}/a_file.txt", "--out", "{d}/m.png"]))
    cases.append(Case("map", "empty_folder", ["map", "show", "{d}/e", "--out", "{d}/m.png"], lambda d: (d / "e").mkdir()))
    return cases


def episode_edit(edit: Callable, file="episode.json"):
    def setup(d):
        shutil.copytree(FX / "ds", d / "ds", symlinks=True)
        target = d / "ds" / (EPISODE if file == "episode.json" else "") / file
        doc = json.loads(target.read_text())
        edit(doc)
        target.write_text(json.dumps(doc))
    return setup


def episode_raw(edit: Callable):
    def setup(d):
        shutil.copytree(FX / "ds", d / "ds", symlinks=True)
        edit(d / "ds" / EPISODE)
    return setup


def episode_cases(quick):
    consumers = [("dataset_check", ["dataset", "check", "{d}/ds"]),
                 ("map_build", ["map", "build", "--episode", "{d}/ds/{epn}", "--out", "{d}/map", "--quiet"])]
    if not quick:
        consumers += [("eval", ["eval", "--dataset", "{d}/ds", "--out", "{d}/out", "--max-steps", "3",
                                "--controllers", "robohop", "--difficulty", "easy", "--no-pictures", "-q"]),
                      ("scene_show", ["scene", "show", "--episode", "{d}/ds/{epn}", "--out", "{d}/s.png"])]
    edits = [
        ("id_traversal", set_key("id", "../../../escaped")), ("id_empty", set_key("id", "")),
        ("id_slash", set_key("id", "a/b")), ("version_true", set_key("version", True)),
        ("format_wrong", set_key("format", "tango-map")), ("teach_camera_empty", set_key("teach", "camera", {})),
        ("robot_camera_width_zero", set_key("robot_camera", "width", 0)),
        ("robot_camera_missing_key", set_key("robot_camera", "hfov_deg", DELETE)),
        ("poses_empty", set_key("teach", "poses", [])), ("poses_string", set_key("teach", "poses", "x")),
        ("geodesic_short", set_key("teach", "geodesic_to_goal_m", [1.0])),
        ("start_index_huge", set_key("starts", "easy", "index", 10 ** 6)),
        ("start_index_float", set_key("starts", "easy", "index", 1.5)),
        ("goal_instance_negative", set_key("goal", "instance_id", -1)),
        ("goal_instance_huge", set_key("goal", "instance_id", 2 ** 40)),
        ("goal_position_nan_string", set_key("goal", "position", ["nan", 0, 0])),
        ("max_steps_negative", set_key("success", "max_steps", -1)),
        ("alt_goal_wrong", set_key("alt_goal", 5)), ("fingerprint_bad", set_key("scene", "fingerprint", "xyz")),
        ("scene_kind_wrong", set_key("scene", "kind", "castle")), ("house_seed_negative", set_key("scene", "house_seed", -1)),
        ("navmesh_unknown_key", set_key("navmesh", "magic", 1)), ("house_bad_value", set_key("scene", "house", "min_rooms", -3)),
    ]
    cases = []
    for cname, args in consumers:
        for ename, edit in edits:
            cases.append(Case("episode", f"{cname}_{ename}", args, episode_edit(edit), slow=cname == "eval"))
    raw = [
        ("teach_image_missing", lambda e: (e / "images/00003.png").unlink()),
        ("teach_image_corrupt", lambda e: (e / "images/00003.png").write_bytes(b"\x89PNG\r\n\x1a\n" + b"\0" * 50)),
        ("teach_image_wrong_size", lambda e: shutil.copy(SOURCE_DIR / "docs/img/nogt_step_panel.png", e / "images/00003.png")),
        ("depth_dev_zero", lambda e: ((e / "depth/00002.png").unlink(), os.symlink("/dev/zero", e / "depth/00002.png"))),
        ("instances_loop", lambda e: ((e / "instances/00001.png").unlink(),
                                      os.symlink(e / "instances/00001.png", e / "instances/00001.png"))),
        ("episode_json_dev_zero", lambda e: ((e / "episode.json").unlink(), os.symlink("/dev/zero", e / "episode.json"))),
        ("episode_json_garbage", lambda e: (e / "episode.json").write_text("{\"format\": ")),
        ("episode_json_deep", lambda e: (e / "episode.json").write_text("[" * 100000 + "]" * 100000)),
    ]
    eval_consumer = ("eval", ["eval", "--dataset", "{d}/ds", "--out", "{d}/out", "--max-steps", "3",
                              "--controllers", "robohop", "--difficulty", "easy", "--no-pictures", "-q"])
    for cname, args in consumers[:2] + [eval_consumer]:
        for rname, edit in raw:
            cases.append(Case("episode", f"{cname}_{rname}", args, episode_raw(edit)))
    ds_edits = [
        ("episodes_traversal", set_key("episodes", ["../../x"])), ("episodes_not_list", set_key("episodes", "x")),
        ("episodes_numbers", set_key("episodes", [1])), ("version_wrong", set_key("version", 99)),
        ("seed_negative", set_key("seed", -1)), ("houses_string", set_key("houses", "1")),
        ("config_list", set_key("config", [])), ("no_format", set_key("format", DELETE)),
    ]
    for ename, edit in ds_edits:
        for cname, args in [("dataset_check", ["dataset", "check", "{d}/ds"]), eval_consumer]:
            cases.append(Case("dataset", f"{cname}_{ename}", args, episode_edit(edit, "dataset.json")))
    return cases


def mesh_cases(quick):
    dae = sorted((SOURCE_DIR / "tests/fuzz/seeds/mesh").glob("*.dae"))
    show = lambda name: ["scene", "show", "--mesh", "{d}/" + name, "--out", "{d}/s.png"]
    room = (FX / "room.obj").read_text()
    cases = [Case("mesh", "seed_" + p.stem, show(p.name), write(p.name, p.read_bytes()), slow=True) for p in dae]
    variants = [
        ("random.obj", bytes(range(256)) * 20),
        ("random.ply", bytes(range(256)) * 20), ("random.glb", b"glTF" + bytes(range(256)) * 4),
        ("random.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [" + "{" * 100 + "]}"),
        ("empty.obj", b""), ("empty.dae", b""),
        ("huge_count.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"),
        ("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999\n"),
        ("nan_vertex.obj", "o a\nv nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
        ("huge_vertex.obj", "o a\nv 1e38 0 0\nv -1e38 0 0\nv 0 1e38 0\nf 1 2 3\n"),
        ("only_points.obj", "v 0 0 0\nv 1 0 0\n"),
        ("gltf_uri_dev_zero.gltf", json.dumps({"asset": {"version": "2.0"}, "buffers": [{"uri": "/dev/zero", "byteLength": 1 << 30}]})),
        ("gltf_uri_parent.gltf", json.dumps({"asset": {"version": "2.0"}, "buffers": [{"uri": "../../../etc/passwd", "byteLength": 12}]})),
        ("mtl_dev_zero.obj", "mtllib /dev/zero\no a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
        ("unsupported.fbx", b"Kaydara FBX Binary"),
        ("no_extension", b"o a\nv 0 0 0\n"),
    ]
    for name, data in variants:
        cases.append(Case("mesh", name.replace(".", "_"), show(name), write(name, data)))
    # A texture that is /dev/zero and a category side file that is a folder: loaded beside the mesh.
    cases.append(Case("mesh", "category_file_is_folder", show("room.obj"),
                      chain(write("room.obj", room), lambda d: (d / "room.obj.categories.json").mkdir())))
    cases.append(Case("mesh", "category_file_dev_zero", show("room.obj"),
                      chain(write("room.obj", room), symlink("room.obj.categories.json", "/dev/zero"))))
    return cases


def zip_bytes(members) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for name, data in members:
            z.writestr(name, data)
    return buf.getvalue()


def import_cases():
    """dataset import-reference: the reference's episode zip (npy + restricted pickle) and
    habitat-lab episode files (plain or gzipped JSON); the file is read before any scene."""
    imp = lambda name: ["dataset", "import-reference", "--episodes", name, "--scenes", "{fx}", "--out", "{d}/o", "-q"]
    member = "hm3d_iin_val/00800-TEEsavR23oF_1_chair_12_/agent_states.npy"
    npy_head = lambda d: (b"\x93NUMPY\x01\x00" + struct.pack("<H", len(d) + 1) + d.encode() + b"\n")
    obj_array = "{'descr': '|O', 'fortran_order': False, 'shape': (2,), }"
    episode = {"episode_id": 1, "scene_id": "a/S.glb", "start_position": [0, 0, 0], "start_rotation": [0, 0, 0, 1]}
    goal = lambda **kw: dict(episode, goals=[dict({"position": [1, 0, 1]}, **kw)])
    cases = [Case("import", "episodes_" + name, imp(path), setup) for name, path, setup in bad_paths(".json.gz")]
    zips = [
        ("not_a_zip", bytes(range(256)) * 8),
        ("empty_zip", zip_bytes([])),
        ("no_agent_states", zip_bytes([("x/readme.txt", b"hello")])),
        ("member_not_npy", zip_bytes([(member, b"garbage")])),
        ("npy_not_object", zip_bytes([(member, npy_head("{'descr': '<f4', 'fortran_order': False, 'shape': (2,), }")
                                      + b"\0" * 8)])),
        ("pickle_garbage", zip_bytes([(member, npy_head(obj_array) + bytes(range(256)))])),
        ("pickle_truncated", zip_bytes([(member, npy_head(obj_array) + b"\x80\x03cnumpy.core.multiarray\n_reconstruct\n")])),
        ("pickle_forbidden_global", zip_bytes([(member, npy_head(obj_array) + b"\x80\x03cos\nsystem\nq\x00.")])),
        ("pickle_huge_count", zip_bytes([(member, npy_head("{'descr': '|O', 'fortran_order': False, 'shape': (99999999999,), }")
                                          + b"\x80\x03N.")])),
        ("bad_folder_name", zip_bytes([("x/not-an-episode/agent_states.npy", npy_head(obj_array) + b"\x80\x03N.")])),
        ("zip_slip_name", zip_bytes([("../../../../tmp/x_1_chair_1_/agent_states.npy", npy_head(obj_array) + b"\x80\x03N.")])),
    ]
    for name, data in zips:
        cases.append(Case("import", "zip_" + name, imp("{d}/e.zip"), write("e.zip", data)))
    texts = [
        ("not_json", b"{not json"), ("no_episodes", b'{"episodes": []}'), ("episodes_not_list", b'{"episodes": 3}'),
        ("deep_nesting", b"[" * 200000 + b"]" * 200000),
        ("no_goal", json.dumps({"episodes": [episode]}).encode()),
        ("rotation_not_unit", json.dumps({"episodes": [dict(goal(), start_rotation=[0, 0, 0, 3])]}).encode()),
        ("rotation_three", json.dumps({"episodes": [dict(goal(), start_rotation=[0, 0, 1])]}).encode()),
        ("position_nan", json.dumps({"episodes": [dict(goal(), start_position=[0, "nan", 0])]}).encode()),
        ("object_id_past_2_64", json.dumps({"episodes": [goal(object_id="9" * 30)]}).encode()),
        ("object_id_past_2_32", json.dumps({"episodes": [goal(object_id=4294967296)]}).encode()),
        ("scene_id_empty", json.dumps({"episodes": [dict(goal(), scene_id="")]}).encode()),
        ("episode_id_escape", json.dumps({"episodes": [dict(goal(), episode_id="../../x")]}).encode()),
    ]
    for name, data in texts:
        cases.append(Case("import", "json_" + name, imp("{d}/e.json"), write("e.json", data)))
        cases.append(Case("import", "gz_" + name, imp("{d}/e.json.gz"), write("e.json.gz", gzip.compress(data))))
    cases.append(Case("import", "gz_truncated", imp("{d}/e.json.gz"),
                      write("e.json.gz", gzip.compress(json.dumps({"episodes": [goal()]}).encode())[:30])))
    cases.append(Case("import", "gz_bomb", imp("{d}/e.json.gz"), write("e.json.gz", gzip.compress(b" " * (300 << 20))),
                      slow=True, timeout_s=120))
    # dataset make / eval from mesh scenes: the scene paths.
    scenes = lambda p: ["dataset", "make", "--scenes", p, "--out", "{d}/o", "-q"]
    cases += [Case("import", "scenes_" + name, scenes(path), setup) for name, path, setup in bad_paths(".glb")]
    cases.append(Case("import", "scenes_empty_folder", scenes("{d}/empty"), lambda d: (d / "empty").mkdir()))
    cases.append(Case("import", "eval_scenes_dev_zero", ["eval", "--scenes", "/dev/zero", "--out", "{d}/o", "-q"]))
    return cases


def output_cases():
    ep = "{fx}/ds/{epn}"
    cases = [
        Case("outputs", "map_build_into_user_folder", ["map", "build", "--episode", ep, "--out", "{d}/mine", "--quiet"],
             user_folder("mine"), unchanged("{d}/mine")),
        Case("outputs", "map_build_onto_file", ["map", "build", "--episode", ep, "--out", "{d}/f.txt", "--quiet"],
             write("f.txt", "mine\n"), unchanged("{d}/f.txt", "mine\n")),
        Case("outputs", "map_build_under_file", ["map", "build", "--episode", ep, "--out", "{fx}/a_file.txt/map", "--quiet"]),
        Case("outputs", "map_build_onto_dataset", ["map", "build", "--episode", ep, "--out", "{d}/ds", "--quiet"],
             lambda d: shutil.copytree(FX / "ds", d / "ds"),
             lambda d: None if (d / "ds" / "dataset.json").exists() else "the dataset was replaced by a map"),
        Case("outputs", "dataset_make_into_user_folder", ["dataset", "make", "--out", "{d}/mine", "--houses", "1"],
             user_folder("mine"), unchanged("{d}/mine")),
        Case("outputs", "dataset_make_onto_file", ["dataset", "make", "--out", "{d}/f.txt", "--houses", "1"],
             write("f.txt", "mine\n"), unchanged("{d}/f.txt", "mine\n")),
        Case("outputs", "dataset_make_onto_map", ["dataset", "make", "--out", "{d}/map", "--houses", "1"],
             lambda d: shutil.copytree(FX / "map", d / "map"),
             lambda d: None if (d / "map" / "map.json").exists() else "the map was replaced"),
        Case("outputs", "eval_out_file", ["eval", "--dataset", "{fx}/ds", "--out", "{d}/f.txt"], write("f.txt", "mine\n"),
             unchanged("{d}/f.txt", "mine\n")),
        Case("outputs", "eval_out_user_folder", ["eval", "--dataset", "{fx}/ds", "--out", "{d}/mine"], user_folder("mine"),
             unchanged("{d}/mine")),
        Case("outputs", "eval_generate_out_file", ["eval", "--generate", "1", "--out", "{d}/f.txt"], write("f.txt", "mine\n"),
             unchanged("{d}/f.txt", "mine\n")),
        Case("outputs", "demo_out_file", ["demo", "--out", "{d}/f.txt"], write("f.txt", "mine\n"), unchanged("{d}/f.txt", "mine\n")),
        Case("outputs", "demo_out_user_eval", ["demo", "--out", "{d}/demo"], user_folder("demo/eval"), unchanged("{d}/demo/eval")),
        Case("outputs", "render_out_folder", ["render", "--house", "1", "--out", "{d}/r.png"], lambda d: (d / "r.png").mkdir()),
        Case("outputs", "render_out_not_png", ["render", "--house", "1", "--out", "{d}/r.jpg"]),
        Case("outputs", "render_out_dev_zero", ["render", "--house", "1", "--out", "/dev/zero"]),
        Case("outputs", "render_out_under_file", ["render", "--house", "1", "--out", "{fx}/a_file.txt/r.png"]),
        Case("outputs", "map_show_out_folder", ["map", "show", "{fx}/map", "--out", "{d}/m.png"], lambda d: (d / "m.png").mkdir()),
        Case("outputs", "map_show_out_txt", ["map", "show", "{fx}/map", "--out", "{d}/m.txt"]),
        Case("outputs", "scene_out_folder", ["scene", "show", "--house", "1", "--out", "{d}/s.png"], lambda d: (d / "s.png").mkdir()),
        Case("outputs", "control_picture_folder", control(extra=["--picture", "{d}/p.png"]), lambda d: (d / "p.png").mkdir()),
        Case("outputs", "control_picture_huge", control(extra=["--picture", "{d}/" + HUGE + ".png"])),
    ]
    return cases


def eval_cases():
    def results(lines):
        def setup(d):
            (d / "out").mkdir()
            (d / "out" / ".tango-output").write_text("tango-eval\n")
            (d / "out" / "results.jsonl").write_text(lines)
        return setup
    line = json.dumps({"episode": "e", "controller": "robohop"})
    cases = [
        Case("eval", "both_dataset_and_generate", ["eval", "--dataset", "{fx}/ds", "--generate", "1", "--out", "{d}/o"]),
        Case("eval", "no_out", ["eval", "--dataset", "{fx}/ds"]),
        Case("eval", "unknown_controller", ["eval", "--dataset", "{fx}/ds", "--out", "{d}/o", "--controllers", "magic"]),
        Case("eval", "unknown_goal_source", ["eval", "--dataset", "{fx}/ds", "--out", "{d}/o", "--goal-source", "oracle"]),
        Case("eval", "unknown_difficulty", ["eval", "--dataset", "{fx}/ds", "--out", "{d}/o", "--difficulty", "medium"]),
        Case("eval", "unknown_perception", ["eval", "--dataset", "{fx}/ds", "--out", "{d}/o", "--perception", "magic"]),
        Case("eval", "report_garbage_results", ["eval", "report", "{d}/out"], results("not json\n")),
        Case("eval", "report_partial_result", ["eval", "report", "{d}/out"], results(line + "\n")),
        Case("eval", "report_no_results", ["eval", "report", "{d}"]),
        Case("eval", "generate_other_settings", ["eval", "--generate", "2", "--out", "{d}/o", "--max-steps", "2", "-q"],
             chain(lambda d: shutil.copytree(FX / "ds", d / "o" / "dataset"),
                   write("o/.tango-output", "tango-eval\n"))),
    ]
    return cases


def misc_cases():
    return [
        Case("misc", "no_command", []),
        Case("misc", "unknown_command", ["fly"]),
        Case("misc", "unknown_option", ["render", "--house", "1", "--out", "{d}/r.png", "--colour", "red"]),
        Case("misc", "huge_positional", ["dataset", "check", HUGE]),
        Case("misc", "huge_option_value", ["render", "--house", HUGE, "--out", "{d}/r.png"]),
        Case("misc", "many_args", ["config", "show"] + ["--set", "max_steps=5"] * 20000, expect_ok=True),
        Case("misc", "perception_unknown_preset", ["perception", "check", "--dataset", "{fx}/ds", "--perception", "x"]),
        Case("misc", "scene_both_sources", ["scene", "show", "--house", "1", "--mesh", "{fx}/room.obj", "--out", "{d}/s.png"]),
        Case("misc", "scene_no_source", ["scene", "show", "--out", "{d}/s.png"]),
        Case("misc", "render_x_without_z", ["render", "--house", "1", "--x", "1", "--out", "{d}/r.png"]),
    ]


def control_cases():
    """Positive controls: the fixtures are valid, so the damaged cases fail for their damage."""
    return [
        Case("controls", "control_step", control(), expect_ok=True),
        Case("controls", "control_segments", control(extra=["--segments", "{fx}/segments.txt"]), expect_ok=True),
        Case("controls", "map_show", ["map", "show", "{fx}/map", "--out", "{d}/m.png"], expect_ok=True),
        Case("controls", "dataset_check", ["dataset", "check", "{fx}/ds"], expect_ok=True),
        Case("controls", "config_show", ["config", "show", "--set", "max_steps=7"], expect_ok=True),
        Case("controls", "scene_mesh", ["scene", "show", "--mesh", "{fx}/room.obj", "--out", "{d}/s.png"], expect_ok=True),
        Case("controls", "map_build", ["map", "build", "--episode", "{fx}/ds/{epn}", "--out", "{d}/map", "--quiet"],
             expect_ok=True),
    ]


# ---------------------------------------------------------------------------- running

def without_child_reports(stderr: str, pid: int) -> str:
    """stderr less the AddressSanitizer reports of other processes than tango itself: under
    make check-sanitize, the mesh parser child (a fork) that reaches its memory limit dies
    with an ASan out-of-memory report, which tango turns into a clean error. A report runs
    from '==<pid>==ERROR: AddressSanitizer' to its 'SUMMARY: AddressSanitizer' line."""
    out, in_child_report = [], False
    for line in stderr.splitlines(keepends=True):
        m = re.match(r"==(\d+)==", line)
        other = m is not None and int(m.group(1)) != pid
        if other and "ERROR: AddressSanitizer" in line:
            in_child_report = True
        if not (in_child_report or other):
            out.append(line)
        if in_child_report and line.startswith("SUMMARY: AddressSanitizer"):
            in_child_report = False
    return "".join(out)


def classify(case: Case, rc, stderr: str, timed_out: bool, damage: Optional[str]):
    if timed_out:
        return "hang", "no answer within the time limit"
    if rc is not None and rc < 0:
        return "crash", f"signal {-rc}"
    markers = ("AddressSanitizer", "runtime error:", "terminate called", "Segmentation fault", "internal error")
    # Not in tango's own error line: "the parser crashed (signal 11: Segmentation fault)"
    # is the isolated mesh parser child crashing, reported cleanly.
    others = "\n".join(l for l in stderr.splitlines() if not l.startswith("tango: error:"))
    if any(m in others for m in markers) or rc not in (0, 1):
        return "crash", f"exit {rc}"
    if "out of memory" in stderr:
        return "unbounded", "out of memory"
    if damage:
        return "damaged", damage
    if case.expect_ok:
        return ("ok", "") if rc == 0 else ("accepted", "a valid input was refused: " + stderr.strip()[-300:])
    if rc == 0:
        return "accepted", "exit 0"
    lines = [l for l in stderr.splitlines() if l.startswith("tango: error:")]
    if len(lines) != 1:
        return "crash", f"{len(lines)} 'tango: error:' lines"
    return "clean", lines[0][:200]


def leftovers(d: pathlib.Path) -> Optional[str]:
    for root, dirs, files in os.walk(d):
        for n in dirs + files:
            if ".tmp-" in n:
                return f"left a temporary behind: {pathlib.Path(root, n)}"
    return None


def run_case(tango, case: Case, case_dir: pathlib.Path, memory_mb: int) -> Outcome:
    case_dir.mkdir(parents=True)
    if case.setup:
        case.setup(case_dir)
    subst = lambda a: a.replace("{d}", str(case_dir)).replace("{fx}", str(FX)).replace("{ep}", str(FX / "ds" / EPISODE)) \
        .replace("{epn}", EPISODE)
    args = [subst(a) for a in case.args]

    def limits():
        if memory_mb > 0:
            resource.setrlimit(resource.RLIMIT_AS, (memory_mb << 20, memory_mb << 20))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))

    t0 = time.monotonic()
    try:
        p = subprocess.Popen([tango] + args, cwd=case_dir, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                             preexec_fn=limits, start_new_session=True)
    except OSError as e:  # a case the system cannot even start: a bug of the sweep
        return Outcome(case, "sweep-bug", None, 0.0, str(e))
    timed_out = False
    try:
        _, err = p.communicate(timeout=case.timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        _, err = p.communicate()
        timed_out = True
    seconds = time.monotonic() - t0
    stderr = err.decode("utf-8", "replace")
    damage = (case.check(case_dir) if case.check else None) or leftovers(case_dir) or escaped(case_dir)
    klass, detail = classify(case, p.returncode, without_child_reports(stderr, p.pid), timed_out, damage)
    return Outcome(case, klass, p.returncode, seconds, detail)


def escaped(case_dir: pathlib.Path) -> Optional[str]:
    # An episode id of '../../../escaped' must not write outside --out.
    for p in (case_dir.parent / "escaped", case_dir.parent.parent / "escaped", case_dir.parent.parent.parent / "escaped"):
        if p.exists():
            return f"wrote outside its output folder: {p}"
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tango", required=True, help="the tango executable")
    ap.add_argument("--work", help="scratch folder (default: a new temporary folder)")
    ap.add_argument("--quick", action="store_true", help="skip the slow families (what CTest runs)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--memory-mb", type=int, default=3072, help="address-space limit per run (0: none)")
    ap.add_argument("--keep", action="store_true", help="keep the scratch folder")
    ap.add_argument("--only", help="run only cases whose family/name contains this")
    ap.add_argument("--timeout", type=float, help="seconds per case (default 60)")
    opts = ap.parse_args()
    tango = str(pathlib.Path(opts.tango).resolve())
    work = pathlib.Path(opts.work or tempfile.mkdtemp(prefix="tango_sweep_")).resolve()
    if work.exists() and opts.work:
        shutil.rmtree(work)
    work.mkdir(parents=True, exist_ok=True)
    global FX, EPISODE
    FX = work / "fixtures"
    t0 = time.monotonic()
    make_fixtures(tango, FX)
    EPISODE = (FX / "episode_name").read_text()
    fixture_s = time.monotonic() - t0

    cases = (control_cases() + npy_cases() + image_cases() + segment_cases() + path_cases(EPISODE, opts.quick)
             + numeric_cases() + yaml_cases() + set_cases() + map_cases() + episode_cases(opts.quick)
             + mesh_cases(opts.quick) + import_cases() + output_cases() + eval_cases() + misc_cases())
    if opts.quick:
        # Not the slow cases, and of the big families every second case: a few hundred in
        # all, a minute or two on two cores.
        kept, seen = [], {}
        sizes = {f: sum(c.family == f for c in cases) for f in {c.family for c in cases}}
        for c in cases:
            i = seen[c.family] = seen.get(c.family, -1) + 1
            if not c.slow and (sizes[c.family] <= 30 or i % 2 == 0 or c.expect_ok):
                kept.append(c)
        cases = kept
    if opts.only:
        cases = [c for c in cases if opts.only in f"{c.family}/{c.name}"]
    if opts.timeout:
        for c in cases:
            c.timeout_s = opts.timeout
    names = set()
    for c in cases:
        assert f"{c.family}/{c.name}" not in names, c.name
        names.add(f"{c.family}/{c.name}")

    outcomes: List[Outcome] = []
    with concurrent.futures.ThreadPoolExecutor(opts.jobs) as pool:
        futures = [pool.submit(run_case, tango, c, work / "cases" / f"{i:04d}", opts.memory_mb)
                   for i, c in enumerate(cases)]
        for f in futures:
            outcomes.append(f.result())

    classes = ["clean", "ok", "crash", "hang", "accepted", "damaged", "unbounded", "sweep-bug"]
    families = sorted({o.case.family for o in outcomes})
    print(f"bad-input sweep: {len(outcomes)} cases, fixtures {fixture_s:.0f} s, runs {time.monotonic() - t0 - fixture_s:.0f} s")
    print(f"{'family':10s} " + " ".join(f"{k:>9s}" for k in classes))
    for fam in families + ["total"]:
        sel = [o for o in outcomes if fam in ("total", o.case.family)]
        print(f"{fam:10s} " + " ".join(f"{sum(o.klass == k for o in sel):9d}" for k in classes))
    bad = [o for o in outcomes if o.klass not in ("clean", "ok")]
    for o in bad:
        shown = " ".join(a if len(a) < 120 else a[:60] + "..." for a in o.case.args)
        print(f"  {o.klass:9s} {o.case.family}/{o.case.name}: {o.detail[:300]}\n            tango {shown}")
    if not opts.keep and not opts.work:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if bad else 0


FX = pathlib.Path()
EPISODE = ""

if __name__ == "__main__":
    sys.exit(main())
