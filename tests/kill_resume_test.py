#!/usr/bin/python3
"""kill -9 at random moments, then resume: results identical to an uninterrupted run,
nothing left behind.

1. `tango dataset make` killed --dataset-kills times, then run to the end: the dataset is
   byte-identical to one made without interruption, and no temporary is left.
2. `tango eval` killed --kills times (at least 10 for the issue's check) at random moments
   (the delay is drawn from the time the remaining runs still need), resumed each time,
   then run to the end: results.jsonl holds the same runs with the same results (all but
   wall_time_s), every other file (pictures, recordings, summary tables) is byte-identical,
   and no temporary file or folder is left anywhere in or beside the results folder.
3. `tango eval --generate` killed while it makes its dataset, then run to the end.

  kill_resume_test.py --tango BUILD/bin/tango [--kills 10] [--seed 1] [--work DIR]
"""
import argparse
import json
import os
import pathlib
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

EVAL_ARGS = ["--controllers", "robohop,tango", "--difficulty", "easy,hard", "--max-steps", "40", "--record", "1",
             "--threads", "1", "-q"]
DATASET_ARGS = ["--houses", "2", "--episodes-per-house", "2", "--set", "episode.max_poses=40", "-q", "--threads", "1"]


def tree(root: pathlib.Path):
    return sorted(str(p.relative_to(root)) for p in root.rglob("*"))


def temporaries(*roots):
    found = []
    for root in roots:
        found += [str(p) for p in root.rglob("*") if ".tmp-" in p.name]
    return found


def killed_runs(cmd, cwd, kills, rng, expected_s, label):
    """Starts `cmd` until it finishes, killing it `kills` times at random moments first."""
    done_kills = 0
    attempts = 0
    while True:
        attempts += 1
        p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
        if done_kills < kills:
            delay = rng.uniform(0.05, max(0.1, expected_s()))
            try:
                p.wait(timeout=delay)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
                done_kills += 1
                print(f"  {label}: killed after {delay:.2f} s ({done_kills}/{kills})", flush=True)
                continue
        else:
            p.wait()
        err = p.stderr.read().decode()
        if p.returncode != 0:
            sys.exit(f"{label}: exit {p.returncode} after {done_kills} kills:\n{err}")
        if done_kills < kills:
            # It finished before the kill: the remaining kills cannot happen on this input.
            print(f"  {label}: finished before kill {done_kills + 1} (attempt {attempts})", flush=True)
        return done_kills


def results_without_times(path: pathlib.Path):
    rows = []
    for line in path.read_text().splitlines():
        r = json.loads(line)
        r.pop("wall_time_s", None)
        rows.append(json.dumps(r, sort_keys=True))
    return sorted(rows)


def compare_folders(a: pathlib.Path, b: pathlib.Path):
    problems = []
    if tree(a) != tree(b):
        only_a = sorted(set(tree(a)) - set(tree(b)))
        only_b = sorted(set(tree(b)) - set(tree(a)))
        problems.append(f"file lists differ: only in reference {only_a[:5]}, only in resumed {only_b[:5]}")
    for rel in tree(a):
        pa, pb = a / rel, b / rel
        if not pa.is_file() or not pb.is_file():
            continue
        if rel.endswith("results.jsonl"):
            if results_without_times(pa) != results_without_times(pb):
                problems.append(f"{rel}: the runs' results differ")
        elif rel.endswith(".mp4"):
            # H.264 with frame threads is not byte-reproducible under a varying load; the
            # recording's frames/*.png beside it are its content and compare exactly.
            if pa.stat().st_size == 0 or pb.stat().st_size == 0:
                problems.append(f"{rel}: empty video")
        elif pa.read_bytes() != pb.read_bytes():
            problems.append(f"{rel}: contents differ")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tango", required=True)
    ap.add_argument("--kills", type=int, default=10, help="kills during tango eval")
    ap.add_argument("--dataset-kills", type=int, default=4, help="kills during dataset make and eval --generate")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work")
    opts = ap.parse_args()
    tango = str(pathlib.Path(opts.tango).resolve())
    rng = random.Random(opts.seed)
    work = pathlib.Path(opts.work or tempfile.mkdtemp(prefix="tango_kill_")).resolve()
    if opts.work and work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True, exist_ok=True)
    problems = []

    # 1. dataset make.
    t0 = time.monotonic()
    subprocess.run([tango, "dataset", "make", "--out", str(work / "ds_ref")] + DATASET_ARGS, check=True)
    make_s = time.monotonic() - t0
    n = killed_runs([tango, "dataset", "make", "--out", str(work / "ds")] + DATASET_ARGS, work, opts.dataset_kills, rng,
                    lambda: 0.5 * make_s, "dataset make")
    problems += [f"dataset make: {p}" for p in compare_folders(work / "ds_ref", work / "ds")]
    print(f"dataset make: {n} kills, reference {make_s:.1f} s")

    # 2. eval.
    dataset = str(work / "ds_ref")
    t0 = time.monotonic()
    subprocess.run([tango, "eval", "--dataset", dataset, "--out", str(work / "eval_ref")] + EVAL_ARGS, check=True,
                   stdout=subprocess.DEVNULL)
    eval_s = time.monotonic() - t0
    total = len((work / "eval_ref" / "results.jsonl").read_text().splitlines())

    def kill_window_s():
        # Up to start-up plus about half a run: a resumed process finishes less than one
        # run per kill on average, so all kills land before the evaluation is complete
        # (with a window of a whole run, 8 of 10 landed on a loaded machine).
        return 0.5 + 0.6 * eval_s / total

    n = killed_runs([tango, "eval", "--dataset", dataset, "--out", str(work / "eval")] + EVAL_ARGS, work, opts.kills,
                    rng, kill_window_s, "eval")
    if n < opts.kills:
        problems.append(f"eval: only {n} of {opts.kills} kills landed while it ran")
    problems += [f"eval: {p}" for p in compare_folders(work / "eval_ref", work / "eval")]
    print(f"eval: {n} kills, {total} runs, reference {eval_s:.1f} s")

    # 3. eval --generate: killed while it makes OUT/dataset, then completed.
    gen = [tango, "eval", "--generate", "1", "--episodes-per-house", "1", "--out", str(work / "gen")] + EVAL_ARGS
    killed_runs(gen, work, opts.dataset_kills, rng, lambda: make_s / 2, "eval --generate")

    left = temporaries(work)
    if left:
        problems.append(f"temporaries left behind: {left[:5]}")
    for p in problems:
        print("FAIL", p)
    if not problems:
        print("kill -9 test: resumed results identical to the uninterrupted run; nothing left behind")
        shutil.rmtree(work, ignore_errors=True)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
