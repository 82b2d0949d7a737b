#!/usr/bin/python3 -s
"""Every path docs/ARCHITECTURE.md names in backquotes under a top-level folder of the repository
exists. A module's public header may be named short, `module/name.h`, for
`module/include/steadymap/module/name.h` (mapper's two libraries: `mapper/partition/...`).

Usage: architecture_paths.py REPO [DOC]   (DOC: another copy of the page, for testing the test)
"""
import os
import re
import sys

TOP = ("formats", "converters", "mapper", "localizer", "pipeline", "experiment", "inspectors", "simulator",
       "apps", "python", "tests", "bench", "docs", "scripts", "configs", "cmake")


def candidates(path):
    yield path
    parts = path.split("/")
    if len(parts) >= 2 and parts[-1].endswith(".h"):
        module = "/".join(parts[:-1])
        yield f"{module}/include/steadymap/{parts[-2]}/{parts[-1]}"
        yield f"{parts[0]}/src/{parts[-1]}"


def main():
    repo = sys.argv[1]
    doc = sys.argv[2] if len(sys.argv) > 2 else os.path.join(repo, "docs", "ARCHITECTURE.md")
    text = open(doc, encoding="utf-8").read()
    named = sorted({t for t in re.findall(r"`([^`\s]+)`", text) if t.split("/")[0] in TOP and "/" in t and "<" not in t})
    missing = [p for p in named if not any(os.path.exists(os.path.join(repo, c.rstrip("/"))) for c in candidates(p))]
    for p in missing:
        print(f"FAIL docs/ARCHITECTURE.md names {p}, which does not exist")
    print(f"{len(named) - len(missing)} passed, {len(missing)} failed")
    assert named, "docs/ARCHITECTURE.md names no path: the pattern no longer matches the page"
    assert not missing, f"docs/ARCHITECTURE.md names paths that do not exist: {missing}"
    return 0


if __name__ == "__main__":
    sys.exit(main())
