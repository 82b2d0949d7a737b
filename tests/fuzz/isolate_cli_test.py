#!/usr/bin/python3 -s
"""`--isolate` on the format-1 archives that crash or hang libhdf5 1.10.8 itself
(findings/archive/libhdf5/, and findings/archive/*.h5: one hangs in the global heap here too): every reading command ends with exit 2 and a message naming the file,
whether the library crashed (signal), looped (--isolate-timeout) or failed cleanly (verify: exit 1
with its report when the file could be read as a damaged archive), and a clean
archive gives the command's normal output and status through the child process.

Usage: isolate_cli_test.py STEADYMAP FINDINGS_ARCHIVE_DIR
"""
import os
import subprocess
import sys
import tempfile

steadymap, findings = sys.argv[1], sys.argv[2]
libhdf5 = os.path.join(findings, "libhdf5")
seed_v2 = os.path.join(findings, "..", "..", "corpus", "archive", "small_v2.h5")


def run(args, timeout=120):
    p = subprocess.run([steadymap] + args, capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def outcome(rc, out, err, path):
    """What a command made of a file: a signal (no --isolate), the child's crash or hang, a clean error,
    or (verify) a report that the archive is damaged."""
    if rc < 0:
        return "signal %d" % -rc
    if "the HDF5 library crashed reading" in err and path in err:
        return "crash"
    if "did not finish reading" in err and path in err:
        return "hang"
    if "steadymap: error: " + path in err:
        return "error"
    if rc == 1 and path + ": damaged" in out:
        return "damaged"
    return "exit %d: %s" % (rc, err.strip()[-200:])


failures = 0
with tempfile.TemporaryDirectory() as out:
    paths = [os.path.join(libhdf5, n) for n in os.listdir(libhdf5)]
    paths += [os.path.join(findings, n) for n in os.listdir(findings) if n.endswith(".h5")]
    for path in sorted(paths):
        name = os.path.basename(path)
        rc, text, err = run(["inspect", path], timeout=30) if "timeout" not in name else (None, "", "")
        plain = "not run (hangs)" if rc is None else outcome(rc, text, err, path)
        commands = {
            "inspect": ["inspect", path],
            "verify": ["verify", path],
            "diff": ["diff", seed_v2, path],
            "render": ["render", path, "-o", os.path.join(out, "m.png")],
            "export": ["export", path, "--format", "ply", "-o", os.path.join(out, "m.ply")],
        }
        for command, args in commands.items():
            rc, text, err = run(args[:1] + ["--isolate", "--isolate-timeout", "5"] + args[1:])
            got = outcome(rc, text, err, path)
            ok = (rc == 2 and got in ("crash", "hang", "error")) or (command == "verify" and got == "damaged")
            failures += not ok
            print("%-48s %-7s without --isolate: %-16s with: exit %s, %s%s" % (name, command, plain if command == "inspect" else "",
                                                                            rc, got, "" if ok else "  <-- FAIL"))
    rc, text, err = run(["verify", "--isolate", seed_v2])
    failures += not (rc == 0 and ": clean: format 2.0" in text)
    print("clean archive: verify --isolate exit %d, %s" % (rc, text.strip()))
    rc, text, err = run(["inspect", "--isolate", seed_v2])
    failures += not (rc == 0 and "steadymap-ndtom 2.0" in text)
sys.exit(1 if failures else 0)
