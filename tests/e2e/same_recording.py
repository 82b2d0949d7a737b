#!/usr/bin/python3 -s
"""One recording counts once, outputs never replace special files, on the tiny data set.

Usage: same_recording.py --steadymap BIN --data TINY_DATA --work DIR

Cases (each must hold):
  build T T, T T/, T SYMLINK, T COPY    exit 2, the message names both, no map written
  build T1 T2                           two recordings: the duplicate check lets them through (exit 0)
  merge of maps of T and of a copy of T  exit 2 naming the same recording (content digest), no output
  merge of maps of T1 and T2            exit 0
  build ... -o /dev/null                exit 0, /dev/null is still a character device, no lock left
  localize --log L -o L                 exit 2: two outputs are one file
"""
import os
import shutil
import stat
import subprocess
import sys

from e2e_util import arguments


def run(argv):
    return subprocess.run(argv, capture_output=True, text=True, errors="replace", timeout=300)


def traversals(data):
    return sorted(os.path.join(data, d) for d in os.listdir(data) if d.endswith("-radar-oxford-10k"))


def main():
    opts = arguments()
    t1, t2 = traversals(opts.data)[:2]
    copy = os.path.join(opts.work, "copy_of_" + os.path.basename(t1))
    shutil.copytree(t1, copy, symlinks=True)
    link = os.path.join(opts.work, "link")
    os.symlink(os.path.abspath(t1), link)
    build = [opts.steadymap, "build", "--map-type", "baseline", "--max-scans", "15", "--quiet"]
    problems = []
    checked = [0]

    def check(ok, what):
        checked[0] += 1
        if not ok:
            problems.append(what)

    for name, second in (("twice", t1), ("trailing slash", t1 + "/"), ("symlink", link), ("copy", copy)):
        out = os.path.join(opts.work, f"dup_{name.replace(' ', '_')}.h5")
        r = run(build + ["--traversal", t1, "--traversal", second, "-o", out])
        ok = r.returncode == 2 and "same recording" in r.stderr and not os.path.exists(out)
        print(f"  build T + {name}: exit {r.returncode}")
        check(ok, f"build T + {name}: expected exit 2 naming the same recording, found {r.returncode}: {r.stderr.strip()[-400:]}")

    both = os.path.join(opts.work, "both.h5")
    r = run(build + ["--traversal", t1, "--traversal", t2, "-o", both])
    print(f"  build T1 + T2: exit {r.returncode}")
    check(r.returncode == 0, f"build T1 + T2: expected exit 0, found {r.returncode}: {r.stderr.strip()[-400:]}")

    maps = {}
    for key, trav in (("t1", t1), ("copy", copy), ("t2", t2)):
        maps[key] = os.path.join(opts.work, f"map_{key}.h5")
        r = run(build + ["--traversal", trav, "--world-from", t1, "-o", maps[key]])
        check(r.returncode == 0, f"build {key}: exit {r.returncode}: {r.stderr.strip()[-400:]}")
    merged = os.path.join(opts.work, "merged_same.h5")
    r = run([opts.steadymap, "merge", maps["t1"], maps["copy"], "-o", merged, "--quiet"])
    print(f"  merge T + copy of T: exit {r.returncode}")
    check(r.returncode == 2 and "same recording" in r.stderr and not os.path.exists(merged), f"merge T + copy: expected exit 2 naming the same recording, found {r.returncode}: {r.stderr.strip()[-400:]}")
    merged = os.path.join(opts.work, "merged.h5")
    r = run([opts.steadymap, "merge", maps["t1"], maps["t2"], "-o", merged, "--quiet"])
    print(f"  merge T1 + T2: exit {r.returncode}")
    check(r.returncode == 0, f"merge T1 + T2: expected exit 0, found {r.returncode}: {r.stderr.strip()[-400:]}")

    r = run(build + ["--traversal", t1, "-o", "/dev/null"])
    mode = os.stat("/dev/null").st_mode
    print(f"  build -o /dev/null: exit {r.returncode}, still a character device: {stat.S_ISCHR(mode)}")
    check(r.returncode == 0 and stat.S_ISCHR(mode) and not os.path.exists("/dev/null.lock"), f"build -o /dev/null: exit {r.returncode}, character device {stat.S_ISCHR(mode)}, "
                        f"lock left {os.path.exists('/dev/null.lock')}: {r.stderr.strip()[-400:]}")

    same = os.path.join(opts.work, "est.tum")
    r = run([opts.steadymap, "localize", "--map", maps["t1"], "--traversal", t2, "--max-scans", "5", "--quiet",
             "--log", same, "-o", same])
    print(f"  localize --log L -o L: exit {r.returncode}")
    check(r.returncode == 2 and "same file" in r.stderr and not os.path.exists(same), f"localize --log L -o L: expected exit 2, found {r.returncode}: {r.stderr.strip()[-400:]}")

    for p in problems:
        print("FAIL " + p)
    print(f"{checked[0] - len(problems)} passed, {len(problems)} failed")
    assert checked[0] > 0, "no case was checked"
    assert not problems, f"{len(problems)} case(s) failed:\n" + "\n".join(problems)
    return 0


if __name__ == "__main__":
    sys.exit(main())
