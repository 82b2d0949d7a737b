#!/usr/bin/python3 -s
"""Runs the CLI bad-input corpus (cases.tsv) against the steadymap binary.

cases*.tsv: one case per line, tab-separated: name, arguments (shell-like quoting; {DIR} = a fresh copy
of the files/ folder made for the case, {OUT} = a fresh empty scratch folder of the case, {TESTS} = the
tests/ folder, {REPO} = the source tree, {SHARED} = the shared sample data, {GEN} = inputs too large to
keep in git, written by make_generated into the scratch folder), expected exit status, expected
substring of stderr+stdout. '#' starts a comment line; a line '#needs: CMD ...' names subcommands the
next case needs besides its own, so that builds without them skip it.

Each case must: finish within --timeout seconds, not die of a signal (status >= 128 or negative),
exit with the expected status, print the substring, and - when it fails - leave no file anywhere
under {OUT} (so no partial output at its -o / --out destination and no stray temporary files).
Whatever its status, no input may change: the case's copy of files/ must equal files/ afterwards, and
every other existing path its arguments name outside {OUT} (a file, or a folder's whole tree) must
hold the same bytes before and after.
Every message is bounded and printable: at most MAX_OUTPUT characters, no control bytes
(other than newline, tab, carriage return) and no bytes that are not UTF-8.
"""
import argparse
import hashlib
import os
import shlex
import shutil
import subprocess
import sys


def load_cases(path):
    """The cases of one file; a line '#needs: CMD ...' names further subcommands the next case runs
    (an experiment plan checks its runs with `localize`), so builds without them skip it."""
    cases = []
    needs = []
    with open(path, encoding="utf-8") as f:
        for line_no, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if line.startswith("#needs:"):
                needs = line[len("#needs:"):].split()
                continue
            if not line.strip() or line.startswith("#"):
                continue
            fields = line.split("\t")
            if len(fields) != 4:
                sys.exit(f"{path}:{line_no}: expected 4 tab-separated fields, found {len(fields)}")
            name, args, status, message = fields
            cases.append((line_no, name, args, int(status), message, needs))
            needs = []
    return cases


MAX_OUTPUT = 4000


def make_generated(folder):
    """Inputs too large for git: a 5,000,000-character line in velodyne_left.timestamps."""
    trav = os.path.join(folder, "trav_long_line")
    os.makedirs(trav, exist_ok=True)
    with open(os.path.join(trav, "velodyne_left.timestamps"), "w") as f:
        f.write("1547131046710002 1\n" + "9" * 5000000 + "\n")


def files_under(folder):
    out = []
    for root, _, names in os.walk(folder):
        out += [os.path.relpath(os.path.join(root, n), folder) for n in names]
    return sorted(out)


def tree_digest(path):
    """The bytes of a file, or of every file of a folder's tree with their names; None if absent.
    Device and other special files count by their name only (reading /dev/zero never ends)."""
    h = hashlib.sha256()
    if os.path.isfile(path):
        with open(path, "rb") as f:
            h.update(f.read())
        return h.hexdigest()
    if not os.path.isdir(path):
        return None
    for root, dirs, names in os.walk(path):
        dirs.sort()
        for n in sorted(names):
            full = os.path.join(root, n)
            h.update(os.path.relpath(full, path).encode() + b"\0")
            if os.path.isfile(full) and not os.path.islink(full):
                with open(full, "rb") as f:
                    h.update(f.read())
            elif os.path.islink(full):
                h.update(b"-> " + os.readlink(full).encode())
    return h.hexdigest()


def named_inputs(argv, out_dir):
    """Existing paths named by the arguments (alone or after '='), outside the case's {OUT} folder."""
    paths = set()
    for a in argv[1:]:
        for candidate in (a, a.split("=", 1)[-1]):
            if candidate.startswith("/") and os.path.exists(candidate) and not os.path.abspath(candidate).startswith(out_dir + os.sep) \
                    and not candidate.startswith("/dev/") and not candidate.startswith("/proc/"):
                paths.add(os.path.abspath(candidate))
    return sorted(paths)


def run_case(opts, case):
    line_no, name, args, want_status, want_message, _ = case
    case_dir = os.path.join(opts.scratch, name)
    shutil.rmtree(case_dir, ignore_errors=True)
    out_dir = os.path.join(case_dir, "out")
    os.makedirs(out_dir)
    files = os.path.join(case_dir, "files")
    shutil.copytree(opts.files, files, symlinks=True)
    files_before = tree_digest(files)
    expanded = args.replace("{DIR}", files).replace("{OUT}", out_dir).replace("{SHARED}", opts.shared_data)
    expanded = expanded.replace("{GEN}", opts.generated).replace("{TESTS}", opts.tests).replace("{REPO}", opts.repo)
    argv = [opts.steadymap] + shlex.split(expanded)
    inputs = [p for p in named_inputs(argv, out_dir) if not p.startswith(files + os.sep) and p != files]
    before = {p: tree_digest(p) for p in inputs}
    try:
        proc = subprocess.run(argv, capture_output=True, timeout=opts.timeout, stdin=subprocess.DEVNULL)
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
    if tree_digest(files) != files_before:
        problems.append("changed its inputs: the case's copy of files/ differs from files/")
    for p in inputs:
        if tree_digest(p) != before[p]:
            problems.append(f"changed its input {p}")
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
    ap.add_argument("--cases", required=True, nargs="+", help="one or more cases*.tsv files")
    ap.add_argument("--files", required=True)
    ap.add_argument("--tests", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))), help="the tests/ folder")
    ap.add_argument("--scratch", required=True)
    ap.add_argument("--shared-data", default="")
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per case")
    ap.add_argument("--only", default="", help="run only cases whose name contains this")
    opts = ap.parse_args()
    opts.files = os.path.abspath(opts.files)
    opts.tests = os.path.abspath(opts.tests)
    opts.repo = os.path.dirname(opts.tests)
    opts.generated = os.path.join(os.path.abspath(opts.scratch), "generated")
    make_generated(opts.generated)
    failed = 0
    cases = [(path, *c) for path in opts.cases for c in load_cases(path) if opts.only in c[1]]
    names = [c[2] for c in cases]
    duplicated = sorted({n for n in names if names.count(n) > 1})
    assert not duplicated, f"case names must be unique (each has its scratch folder): {duplicated}"
    # Cases of commands this build does not have (e.g. simulate without the simulator module).
    listing = subprocess.run([opts.steadymap, "--help"], capture_output=True, text=True).stdout
    commands = {w.split()[0] for w in listing.splitlines() if w.startswith("  ") and w.split()}
    skipped = [c for c in cases if shlex.split(c[3])[0] not in commands or any(n not in commands for n in c[6])]
    for c in skipped:
        print(f"skip {c[2]} (command not built)")
    cases = [c for c in cases if c not in skipped]
    for case in cases:
        problems = run_case(opts, case[1:])
        print(f"{'FAIL' if problems else 'ok  '} {case[2]} ({os.path.basename(case[0])} line {case[1]})")
        for p in problems:
            print(f"    {p}")
        failed += bool(problems)
    print(f"{len(cases) - failed} of {len(cases)} bad-input cases passed")
    assert cases, f"no case of {opts.cases} applies to this build"
    assert failed == 0, f"{failed} of {len(cases)} bad-input cases failed (see above)"
    return 0


if __name__ == "__main__":
    sys.exit(main())
