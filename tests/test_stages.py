#!/usr/bin/env python3
"""The solver's stages: every #include runs down the stages, never up or across to a later one, and
the core (scene, contact, step, parallel) and its tests include nothing of VTK. A test may include any
stage up to its own, and a test of the core any of the core's (a scene's test runs a simulation).

    scene < contact < step < parallel   the core library (gsdem_core, no VTK)
    input, output               the input and output stage (gsdem_io)
    study, catalyst             many runs; the in-situ adaptor
    cli.cpp                     the program

Usage: test_stages.py SOURCE_DIR (exit 1 and each offending line when a rule is broken)."""
import pathlib
import re
import sys

RANK = {"scene": 0, "contact": 1, "step": 2, "parallel": 3, "input": 4, "output": 4, "study": 5, "catalyst": 5,
        "program": 6}
CORE = RANK["parallel"]
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def stage_of_header(name):
    """The stage of an included header: its folder under solver/, or catalyst's adaptor and module."""
    head = name.split("/")[0]
    if head in RANK:
        return head
    if name in ("catalyst_adaptor.hpp", "catalyst_module.hpp"):
        return "catalyst"
    return None


def main(src):
    src = pathlib.Path(src)
    broken = []
    files = []  # (path, its stage, the highest stage it may include)
    for stage in ("scene", "contact", "step", "parallel", "input", "output", "study"):
        files += [(f, stage, RANK[stage]) for f in sorted((src / "solver" / stage).glob("*.[ch]pp"))]
        files += [(f, stage, max(RANK[stage], CORE)) for f in sorted((src / "tests" / stage).glob("*.cpp"))]
    files += [(f, "catalyst", RANK["catalyst"]) for f in sorted((src / "catalyst").glob("*.[ch]pp"))]
    files.append((src / "solver" / "cli.cpp", "program", RANK["program"]))
    for path, stage, highest in files:
        for number, line in enumerate(path.read_text().splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            bracket, name = m.groups()
            where = "%s:%d: %s" % (path.relative_to(src), number, line.strip())
            if bracket == "<" and RANK[stage] <= CORE and name.startswith("vtk"):
                broken.append(where + " (the core needs no VTK: that belongs to input/ or output/)")
            target = stage_of_header(name) if bracket == '"' else None
            if target and RANK[target] > highest:
                broken.append(where + " (%s runs up to %s)" % (stage, target))
    if not files or len(files) < 50:
        print("test_stages: found only %d source files under %s" % (len(files), src))
        return 1
    for b in broken:
        print(b)
    if broken:
        return 1
    print("test_stages: %d files, every include runs down the stages" % len(files))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
