#!/usr/bin/python3 -s
"""The experiment's inputs are known by their content, and results that no longer describe the runs
never look current. On the tiny data set (its mapping traversal linked, its localisation traversal
copied so it can be changed), a 1 x 2 x 1 x 1 matrix cut short:

  - one scan of the localisation traversal rewritten in place with other bytes, its size and
    modification time kept (what `cp -p`, `rsync -t` or a restored backup do): exactly the jobs whose
    command names that traversal re-run (its partition score, its ground truth, its runs); the maps
    are reused, their files untouched;
  - a --require-fresh re-run that fails (the traversal's velodyne_left.timestamps broken): exit 2,
    and results.csv / results.md are gone, set aside as results.stale.csv / results.stale.md (the
    previous bytes);
  - the traversal repaired, a plain re-run: exit 0, results.csv and results.md written again, the
    stale copies removed.

Usage: experiment_content.py --steadymap BIN --data TINY_DATA --work DIR
"""
import json
import os
import shutil
import subprocess
import sys

from e2e_util import arguments, run

CONFIG = ("map_types: [baseline, static]\nmethods: [baseline]\nparticles: 100\nseed: 1\nthreads_per_job: 1\n"
          "build_args: [--max-scans, \"40\"]\nlocalize_args: [--max-scans, \"15\"]\n")


def make_data_set(tiny, data):
    """The tiny data set's index, its mapping traversal as a link, its localisation traversal a copy."""
    os.makedirs(data)
    shutil.copy(os.path.join(tiny, "preset.json"), data)
    index = json.load(open(os.path.join(tiny, "preset.json")))
    for t in index["traversals"]:
        source = os.path.join(os.path.abspath(tiny), t["name"])
        if t["mapping"]:
            os.symlink(source, os.path.join(data, t["name"]))
        else:
            shutil.copytree(source, os.path.join(data, t["name"]))
    return [t["name"] for t in index["traversals"] if not t["mapping"]][0]


def outputs(out):
    """Each job of plan.json: its command and the (inode, mtime) of its output."""
    jobs = json.load(open(os.path.join(out, "plan.json")))
    return {j["id"]: (j["command"], (os.stat(j["output"]).st_ino, os.stat(j["output"]).st_mtime_ns)) for j in jobs}


def rewrite_keeping_size_and_mtime(path):
    """Flips the lowest bit of the first float (a point's x changes by far less than a millimetre)."""
    before = os.stat(path)
    data = bytearray(open(path, "rb").read())
    data[0] ^= 1
    with open(path, "r+b") as f:
        f.write(data)
    os.utime(path, ns=(before.st_atime_ns, before.st_mtime_ns))
    after = os.stat(path)
    assert after.st_size == before.st_size and after.st_mtime_ns == before.st_mtime_ns, f"{path}: size or mtime changed"


def main():
    a = arguments()
    data = os.path.join(a.work, "data")
    localised = make_data_set(a.data, data)
    traversal = os.path.join(data, localised)
    config = os.path.join(a.work, "experiment.yaml")
    open(config, "w").write(CONFIG)
    out = os.path.join(a.work, "exp")
    experiment = [a.steadymap, "experiment", "--config", config, "--data", data, "--out", out, "--jobs", "4", "--quiet"]
    first = run(experiment)
    assert "ran 6 " in first, f"2 maps, a partition score, a ground truth, 2 runs:\n{first}"
    before = outputs(out)

    scans = sorted(n for n in os.listdir(os.path.join(traversal, "velodyne_left")) if n.endswith(".bin"))
    rewrite_keeping_size_and_mtime(os.path.join(traversal, "velodyne_left", scans[len(scans) // 2]))
    second = run(experiment)
    after = outputs(out)
    reading = {i for i, (command, _) in before.items() if traversal in command}
    rerun = {i for i in before if after[i][1] != before[i][1]}
    print(f"  a scan rewritten (size, mtime kept): re-run {sorted(rerun)}")
    assert len(reading) == 4 and rerun == reading, f"re-run {sorted(rerun)}, expected the jobs that read it {sorted(reading)}"
    assert "reused 2 job(s) (fingerprint unchanged), ran 4 (4 of them stale" in second, second

    results = {n: open(os.path.join(out, n), "rb").read() for n in ("results.csv", "results.md")}
    stamps = os.path.join(traversal, "velodyne_left.timestamps")
    good_stamps = open(stamps, "rb").read()
    open(stamps, "w").write("not a time stamp\n")
    failed = subprocess.run(experiment + ["--require-fresh"], capture_output=True, text=True, errors="replace")
    print(f"  --require-fresh with a broken traversal: exit {failed.returncode}, left: {sorted(os.listdir(out))}")
    assert failed.returncode == 2, f"exit {failed.returncode}, expected 2:\n{failed.stderr}"
    for name, text in results.items():
        assert not os.path.exists(os.path.join(out, name)), f"{name} left in place after a failed run"
        stale = os.path.join(out, name.replace("results.", "results.stale."))
        assert os.path.exists(stale) and open(stale, "rb").read() == text, f"{stale}: not the previous {name}"

    open(stamps, "wb").write(good_stamps)
    run(experiment)
    for name in results:
        assert os.path.exists(os.path.join(out, name)), f"{name} not written again"
        assert not os.path.exists(os.path.join(out, name.replace("results.", "results.stale."))), f"stale copy of {name} kept"
    print("all cases passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
