#!/usr/bin/python3 -s
"""`steadymap realism` end to end: real SemanticKITTI scans against a small simulated
traversal (`simulate --preset test`).

Usage: realism_cli_test.py STEADYMAP SHARED_DATA WORK_DIR

- the table names every data set and the JS divergences of the sim x real pairs; --json holds the
  same numbers and is byte-identical for --threads 1 and 2;
- the traversal read from its raw .png scans alone gives the numbers of its .bin scans;
- a missing folder, a folder without scans and a .label count unlike the scan count exit 2 with one
  line naming the folder; --every 0 is a usage error (2).
"""
import json
import os
import shutil
import subprocess
import sys


def run(args, expect):
    p = subprocess.run(args, capture_output=True, text=True)
    assert p.returncode == expect, f"{' '.join(args)}: exit {p.returncode}, expected {expect}\nstdout:\n{p.stdout}\nstderr:\n{p.stderr}"
    return p


def check(cond, message):
    assert cond, "FAIL: " + message


def png_only_copy(traversal, dest):
    """The traversal with velodyne_left/*.png and truth/ only (no .bin), like a raw RobotCar download."""
    os.makedirs(os.path.join(dest, "velodyne_left"))
    shutil.copy(os.path.join(traversal, "velodyne_left.timestamps"), dest)
    shutil.copytree(os.path.join(traversal, "truth"), os.path.join(dest, "truth"))
    for name in os.listdir(os.path.join(traversal, "velodyne_left")):
        if name.endswith(".png"):
            shutil.copy(os.path.join(traversal, "velodyne_left", name), os.path.join(dest, "velodyne_left"))


def main():
    steadymap, shared, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    data = os.path.join(work, "data")
    run([steadymap, "simulate", "--preset", "test", "--out", data, "--seed", "5", "--quiet"], 0)
    with open(os.path.join(data, "preset.json")) as f:
        traversal = os.path.join(data, json.load(f)["traversals"][0]["name"])
    kitti = os.path.join(shared, "semantickitti", "ssc_seq08_loop_pair")
    spvnas = os.path.join(shared, "semantickitti", "spvnas_sample")
    base = [steadymap, "realism", "--real", kitti, "--real", spvnas, "--sim", traversal, "--every", "4", "-q"]

    out = {}
    for threads in ("1", "2"):
        out[threads] = os.path.join(work, f"realism_{threads}.json")
        p = run(base + ["--threads", threads, "--json", out[threads]], 0)
    text = p.stdout
    for word in ("data set", "ssc_seq08_loop_pair", "spvnas_sample", os.path.basename(traversal), "Jensen-Shannon", "range"):
        check(word in text, f"table lacks {word!r}:\n{text}")
    with open(out["1"], "rb") as a, open(out["2"], "rb") as b:
        check(a.read() == b.read(), "--json differs between --threads 1 and 2")
    check(not [n for n in os.listdir(work) if ".tmp-" in n], "a temporary file was left beside the JSON")
    with open(out["1"]) as f:
        j = json.load(f)
    sets = {d["name"]: d for d in j["data_sets"]}
    sim = sets[os.path.basename(traversal)]
    check(sim["role"] == "sim" and sim["classes"] == "truth" and sim["layout"] == "robotcar", f"sim set: {sim['role']} {sim['classes']}")
    check(sim["scans"] == (sim["scans_in_folder"] + 3) // 4, f"--every 4 of {sim['scans_in_folder']} scans gave {sim['scans']}")
    check(sets["ssc_seq08_loop_pair"]["scans"] == 2 and sets["ssc_seq08_loop_pair"]["classes"] == "labels", "KITTI pair")
    check(len(j["pairs"]) == 2 and all(p["sim"] == sim["name"] for p in j["pairs"]), f"pairs: {j['pairs']}")
    for pair in j["pairs"]:
        for key, v in pair["js_bits"].items():
            check(v is not None and 0 < v <= 1, f"JS {key} of {pair['real']}: {v}")
    check(sum(sim["histograms"]["range"]) == sum(s["points_in_range"] for s in sim["per_scan"]), "pooled range histogram")
    kept = [s["kept_share"] for s in sim["per_scan"] if s["kept_share"] is not None]
    check(kept and sim["kept_share"]["scans"] == len(kept), "kept shares of the simulated scans")
    check(min(kept) <= sim["kept_share"]["p10"] <= sim["kept_share"]["median"] <= sim["kept_share"]["p90"] <= max(kept), "percentiles")
    # The frontage split: every scan of a labelled set is on one side of it, as its beside_points say.
    split = sim["kept_share_by_frontage"]
    beside = [s for s in sim["per_scan"] if s["building_beside"] and s["kept_share"] is not None]
    check(all((s["beside_points"] >= j["config"]["beside_min_points"]) == s["building_beside"] for s in sim["per_scan"]),
          "building_beside disagrees with beside_points")
    check(split["building_beside"]["scans"] == len(beside) and
          split["building_beside"]["scans"] + split["no_building"]["scans"] == sim["kept_share"]["scans"], f"frontage split {split}")
    check(beside, "the test traversal runs along buildings")
    check(sets["ssc_seq08_loop_pair"]["kept_share_by_frontage"]["building_beside"]["scans"] == 2, "the KITTI pair is residential")
    check("Kept share by frontage" in text, "the table of the frontage split is missing")
    # The along-track information by id: shares of all scans add up to 1, each scan's parts to its
    # I_xx, and the low scans are those below the configured kept share.
    by_id = sim["along_track_by_id"]
    summed = {}
    for s in sim["per_scan"]:
        for k, v in s["info_xx_by_id"].items():
            summed[k] = summed.get(k, 0.0) + v
    total = sum(summed.values())
    check(total > 0 and summed.keys() == by_id["all"].keys() and
          all(abs(by_id["all"][k] - v / total) < 1e-9 for k, v in summed.items()), f"shares by id: {by_id['all']}")
    for s in sim["per_scan"]:
        check(abs(sum(s["info_xx_by_id"].values()) - s["info_all_xx_xy_yy"][0]) <= 1e-6 * max(1.0, s["info_all_xx_xy_yy"][0]),
              f"{s['file']}: the parts by id do not add up to I_xx")
    low = [s for s in sim["per_scan"] if s["kept_share"] is not None and s["kept_share"] < j["config"]["low_kept_share"]]
    check(by_id["low_kept"]["scans"] == len(low), f"low scans {by_id['low_kept']['scans']} against {len(low)}")
    check("Along-track information" in text, "the table by id is missing")
    for line in text.splitlines():  # the first table's row of the sim set carries its median kept share
        if line.startswith(sim["name"]) and " sim " in line and " robotcar " in line:
            check(f"{sim['kept_share']['median']:.3f}" in line, f"row {line!r} lacks the median kept share")
    # The simulated traversal's ground truth, against its truth (its own section, a row per set).
    gts = [g for g in j["ground_truths"] if g["name"] == sim["name"]]
    check(len(gts) == 1 and gts[0]["role"] == "sim" and gts[0]["has_truth"] and gts[0]["rows"] > 0,
          f"ground truth of the sim set: {gts}")
    check("Ground truth (gt/radar_odometry.csv" in text, "the ground-truth section is missing")
    check(len(sim["kept_share_by_semi_static"]) == len(j["config"]["semi_static_edges"]) + 1, "the semi-static bins")

    png = os.path.join(work, "png_only", os.path.basename(traversal))
    png_only_copy(traversal, png)
    q = run([steadymap, "realism", "--sim", png, "--every", "4", "-q", "--json", os.path.join(work, "png.json")], 0)
    with open(os.path.join(work, "png.json")) as f:
        from_png = json.load(f)["data_sets"][0]
    strip = lambda scans: [{k: v for k, v in s.items() if k != "file"} for s in scans]
    check(strip(from_png["per_scan"]) == strip(sim["per_scan"]), "the .png scans give other numbers than the .bin scans")
    check("Jensen-Shannon" not in q.stdout, "pairs without a real set")

    missing = os.path.join(work, "no_such_folder")
    empty = os.path.join(work, "empty")
    os.makedirs(empty)
    mislabelled = os.path.join(work, "mislabelled")
    os.makedirs(mislabelled)
    for name in ("000720.bin", "001500.bin", "000720.label"):
        shutil.copy(os.path.join(kitti, name), mislabelled)
    for folder, expect in ((missing, "found no such folder"), (empty, "found none"), (mislabelled, "expected 2 .label files")):
        p = run([steadymap, "realism", "--real", folder, "--sim", traversal, "-q"], 2)
        err = p.stderr.strip()
        check(folder in err and expect in err and "\n" not in err and p.stdout == "", f"{folder}: {err!r}")
    run([steadymap, "realism", "--real", kitti, "--every", "0"], 2)
    run([steadymap, "realism", "-q"], 2)  # no data set at all
    print("realism CLI: ok")


if __name__ == "__main__":
    main()
