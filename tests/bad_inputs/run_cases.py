#!/usr/bin/python3 -s
"""Runs the CLI bad-input corpus (cases.tsv) against the steadymap binary.

cases.tsv: one case per line, tab-separated: name, arguments (shell-like quoting; {DIR} = the files/
folder, {OUT} = a fresh empty scratch folder of the case, {SHARED} = the shared sample data, {GEN} = inputs too large to keep in git,
written by make_generated into the scratch folder),
expected exit status, expected substring of stderr+stdout. '#' starts a comment line.

Each case must: finish within --timeout seconds, not die of a signal (status >= 128 or negative),
exit with the expected status, print the substring, and - when it fails - leave no file anywhere
under {OUT} (so no partial output at its -o / --out destination and no stray temporary files).
Every message is bounded and printable (issue 24): at most MAX_OUTPUT characters, no control bytes
(other than newline, tab, carriage return) and no bytes that are not UTF-8.
"""
import argparse
import os
import shlex
import shutil
import subprocess
import sys


def load_cases(path):
    cases = []
    with open(path, encoding="utf-8") as f:
        for line_no, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            fields = line.split("\t")
            if len(fields) != 4:
                sys.exit(f"{path}:{line_no}: expected 4 tab-separated fields, found {len(fields)}")
            name, args, status, message = fields
            cases.append((line_no, name, args, int(status), message))
    return cases


MAX_OUTPUT = 4000


def make_generated(folder):
    """Inputs of issue 24 too large for git: a 5,000,000-character line in velodyne_left.timestamps."""
    trav = os.path.join(folder, "trav_long_line")
    os.makedirs(trav, exist_ok=True)
    with open(os.path.join(trav, "velodyne_left.timestamps"), "w") as f:
        f.write("1547131046710002 1\n" + "9" * 5000000 + "\n")


def files_under(folder):
    out = []
    for root, _, names in os.walk(folder):
        out += [os.path.relpath(os.path.join(root, n), folder) for n in names]
    return sorted(out)


def run_case(opts, case):
    line_no, name, args, want_status, want_message = case
    out_dir = os.path.join(opts.scratch, name)
    shutil.rmtree(out_dir, ignore_errors=True)
    os.makedirs(out_dir)
    expanded = args.replace("{DIR}", opts.files).replace("{OUT}", out_dir).replace("{SHARED}", opts.shared_data)
    expanded = expanded.replace("{GEN}", opts.generated)
    argv = [opts.steadymap] + shlex.split(expanded)
    try:
        proc = subprocess.run(argv, capture_output=True, timeout=opts.timeout)
    except subprocess.TimeoutExpired:
        return [f"timed out after {opts.timeout} s"]
    raw = proc.stdout + proc.stderr
    text = raw.decode("utf-8", errors="replace")
    problems = []
    if len(raw) > MAX_OUTPUT:
        problems.append(f"printed {len(raw)} bytes, more than {MAX_OUTPUT}")
    if "\ufffd" in text or any(ord(c) < 0x20 and c not in "\n\t\r" for c in text) or "\x7f" in text:
        problems.append("printed bytes that are not printable text (control bytes or not UTF-8)")
    if proc.returncode < 0 or proc.returncode >= 128:
        problems.append(f"crashed: exit status {proc.returncode}")
    elif proc.returncode != want_status:
        problems.append(f"expected exit status {want_status}, found {proc.returncode}")
    if want_message not in text:
        problems.append(f"expected the message to contain {want_message!r}")
    if want_status != 0:
        left = files_under(out_dir)
        if left:
            more = f" and {len(left) - 5} more" if len(left) > 5 else ""
            problems.append(f"left files under {{OUT}}: {left[:5]}{more}")
    for p in ("runtime error:", "ERROR: AddressSanitizer", "ERROR: LeakSanitizer"):
        if p in text:
            problems.append(f"sanitizer report ({p})")
    if problems:
        problems.append("output:\n    " + text.strip().replace("\n", "\n    ")[-2000:].encode("unicode_escape", "backslashreplace").decode("ascii").replace("\\n", "\n"))
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steadymap", required=True)
    ap.add_argument("--cases", required=True)
    ap.add_argument("--files", required=True)
    ap.add_argument("--scratch", required=True)
    ap.add_argument("--shared-data", default="")
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per case")
    ap.add_argument("--only", default="", help="run only cases whose name contains this")
    opts = ap.parse_args()
    opts.files = os.path.abspath(opts.files)
    opts.generated = os.path.join(os.path.abspath(opts.scratch), "generated")
    make_generated(opts.generated)
    failed = 0
    cases = [c for c in load_cases(opts.cases) if opts.only in c[1]]
    # Cases of commands this build does not have (e.g. simulate without the simulator module).
    listing = subprocess.run([opts.steadymap, "--help"], capture_output=True, text=True).stdout
    commands = {w.split()[0] for w in listing.splitlines() if w.startswith("  ") and w.split()}
    skipped = [c for c in cases if shlex.split(c[2])[0] not in commands]
    for c in skipped:
        print(f"skip {c[1]} (command not built)")
    cases = [c for c in cases if c not in skipped]
    for case in cases:
        problems = run_case(opts, case)
        print(f"{'FAIL' if problems else 'ok  '} {case[1]} (cases.tsv line {case[0]})")
        for p in problems:
            print(f"    {p}")
        failed += bool(problems)
    print(f"{len(cases) - failed} of {len(cases)} bad-input cases passed")
    assert cases, f"no case of {opts.cases} applies to this build"
    assert failed == 0, f"{failed} of {len(cases)} bad-input cases failed (see above)"
    return 0


if __name__ == "__main__":
    sys.exit(main())
