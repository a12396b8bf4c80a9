#!/usr/bin/env python3
"""Mutated scenes against `gsdem check` and a short `gsdem run`.

A seeded generator takes small scenes (examples/tiny-squeeze.yaml, two-sphere-impact.yaml,
sphere-on-bottom.yaml, and pattern-step.yaml's box flask with its step pattern cut to 300 elements)
and mutates each a few times: a value replaced by an extreme or a wrong
type (0, -1, 1e308, 1e-308, .nan, .inf, 2^31, a string, a list, a mapping, null), a key removed,
repeated, misspelt or added, a section replaced by a scalar, the phases reordered, the text cut
short or scrambled. Every mutant must be either

  - refused: exit 2 within the time limit, one "gsdem: error:" line that names a key of the
    scene (or the line, or the file), nothing written; or
  - accepted: then a short run (each phase cut to a few ms) must end within the time limit with
    exit 0 and a run.json "finished" whose final values are all finite, or exit 2 with run.json
    "failed" and the error in it.

Never a crash (a signal), a hang (the time limit), another exit code, or a NaN called finished.

    tests/fuzz/fuzz_scenes.py build/bin/gsdem --count 500 --seed 1 [--keep DIR]

Exit 0 when every mutant behaved; otherwise each failure is printed with its scene (kept under
--keep, default a temporary folder) and the exit is 1.
"""
import argparse
import copy
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(HERE, "..", "..", "examples")
BASES = ["tiny-squeeze.yaml", "two-sphere-impact.yaml", "sphere-on-bottom.yaml", "pattern-step.yaml"]

EXTREMES = [0, -1, 1e308, -1e308, 1e-308, float("nan"), float("inf"), -float("inf"), 2147483648,
            -2147483649, 9223372036854775808, 1e20, 1e-20, "abc", "", [], [1, 2], {}, {"a": 1},
            None, True, "#650"]
KEY_NAMES = ["friction", "restitution", "dt_s", "radius_m", "elements", "preset", "type", "seed",
             "every_s", "skin_m", "cohesion", "height_m", "from", "class", "position", "width_m", "depth_m",
             "shape", "file", "scale", "translate_m", "motion"]
EFFECTS = ["hcss", "damping", "friction", "cohesion", "gravity", "rolling", "drag", "magic"]
CHECK_SECONDS, RUN_SECONDS = 30, 120


def paths(node, prefix=()):
    """Every (path, value) in a parsed YAML tree, maps and lists alike."""
    yield prefix, node
    if isinstance(node, dict):
        for k, v in node.items():
            yield from paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from paths(v, prefix + (i,))


def parent_of(root, path):
    node = root
    for p in path[:-1]:
        node = node[p]
    return node


def mutate_tree(rng, doc):
    """One structural mutation of a parsed scene; returns a description."""
    all_paths = [p for p, _ in paths(doc) if p]
    leaves = [p for p, v in paths(doc) if p and not isinstance(v, (dict, list))]
    # Mostly one value (what a user gets wrong most), sometimes a whole section.
    path = rng.choice(leaves if leaves and rng.random() < 0.8 else all_paths)
    parent, leaf = parent_of(doc, path), path[-1]
    op = rng.choice(["value", "value", "value", "scale", "remove", "rename", "add", "effects", "phases"])
    if op == "value":
        parent[leaf] = copy.deepcopy(rng.choice(EXTREMES))
    elif op == "scale":
        value = parent[leaf]
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            parent[leaf] = value * 10.0 ** rng.choice([-12, -6, -3, 3, 6, 12, 300])
        else:
            parent[leaf] = rng.choice(EXTREMES)
    elif op == "remove":
        del parent[leaf]
    elif op == "rename" and isinstance(parent, dict):
        parent[str(leaf) + rng.choice(["s", "_", "x"])] = parent.pop(leaf)
    elif op == "add":
        target = parent if isinstance(parent, dict) else doc
        target[rng.choice(KEY_NAMES)] = copy.deepcopy(rng.choice(EXTREMES))
    elif op == "effects":
        doc["effects"] = rng.sample(EFFECTS, rng.randint(0, 5))
    elif op == "phases" and isinstance(doc.get("phases"), list):
        phases = doc["phases"]
        rng.choice([lambda: rng.shuffle(phases), lambda: phases.pop() if phases else None,
                    lambda: phases.append(copy.deepcopy(rng.choice(phases))) if phases else None])()
    return f"{op} {'.'.join(map(str, path))}"


def mutate_text(rng, text):
    """One text-level mutation: what a hand edit gets wrong."""
    op = rng.choice(["truncate", "duplicate_line", "drop_colon", "tab", "garbage", "swap_lines"])
    lines = text.split("\n")
    k = rng.randrange(len(lines))
    if op == "truncate":
        return text[: rng.randrange(len(text))], op
    if op == "duplicate_line":
        lines.insert(k, lines[k])
    elif op == "drop_colon":
        lines[k] = lines[k].replace(":", "", 1)
    elif op == "tab":
        lines[k] = "\t" + lines[k]
    elif op == "garbage":
        lines[k] = lines[k] + rng.choice([" ]", " {", " &x", " *y", " !!binary", " '", ' "', " %"])
    elif op == "swap_lines" and len(lines) > 1:
        j = rng.randrange(len(lines))
        lines[k], lines[j] = lines[j], lines[k]
    return "\n".join(lines), op


def dump(doc):
    # PyYAML writes nan and inf as .nan and .inf, which gsdem reads as YAML's own.
    return yaml.safe_dump(doc, default_flow_style=None, sort_keys=False)


def names_in(text):
    """Words a refusal may name: every key of the scene text and every value's leaf."""
    return set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text))


def run(cmd, seconds):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=seconds)
        return p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired:
        return None, "", ""


def short(doc):
    """The accepted scene with each phase cut to a few milliseconds, for the run."""
    doc = copy.deepcopy(doc)
    for ph in doc.get("phases") or []:
        if isinstance(ph, dict):
            ph["max_time_s"] = min(float(ph.get("max_time_s", 0.005) or 0.005), 0.005)
            if "min_time_s" in ph:
                ph["min_time_s"] = 0.0
    out = doc.get("output") if isinstance(doc.get("output"), dict) else {}
    out["every_s"] = 0.002
    doc["output"] = out
    return doc


def judge_refusal(rc, err, text):
    if rc is None:
        return "check did not finish within %d s" % CHECK_SECONDS
    if rc != 2:
        return "exit %d (expected 0 or 2)" % rc
    lines = [l for l in err.splitlines() if l.startswith("gsdem: error:")]
    if not lines:
        return "no 'gsdem: error:' line: " + err[-300:]
    msg = lines[0]
    if "yaml-cpp" in msg or "operator[]" in msg:
        return "refusal in the YAML library's words: " + msg
    if re.search(r"line \d+", msg) or "scene file" in msg or "sieve file" in msg:
        return None
    # The scene's own words: a refusal of a missing key names it even though the text lacks it.
    named = set(re.findall(r"[A-Za-z_][A-Za-z0-9_.]*", msg.split(":", 2)[-1]))
    if named & (names_in(text) | {"effects", "phases", "time_step", "sand", "flask"}):
        return None
    return "refusal names no key or line: " + msg


def judge_run(rc, err, run_dir):
    if rc is None:
        return "the short run did not finish within %d s" % RUN_SECONDS
    if rc not in (0, 2):
        return "run exit %d (a crash?): %s" % (rc, err[-300:])
    info_path = os.path.join(run_dir, "run.json")
    if rc == 2:
        if not os.path.exists(info_path):
            return None if "gsdem: error:" in err else "exit 2 without a message"
        status = json.load(open(info_path)).get("status")
        return None if status == "failed" else "exit 2 but run.json says " + str(status)
    info = json.load(open(info_path))
    if info.get("status") != "finished":
        return "exit 0 but run.json says " + str(info.get("status"))
    for k, v in info.get("final", {}).items():
        if isinstance(v, float) and not math.isfinite(v) or v is None:
            return "finished with %s = %s" % (k, v)
    return None


def fuzz_options(description, count, prefix):
    """The fuzz scripts' command line (GSDEM --count N --seed S --keep DIR): the options, the seeded
    generator and the folder of the mutants."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("gsdem")
    ap.add_argument("--count", type=int, default=count)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--keep", help="folder for the mutants (default: a temporary one)")
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix=prefix)
    os.makedirs(work, exist_ok=True)
    return a, random.Random(a.seed), work


def main():
    a, rng, work = fuzz_options(__doc__.split("\n")[0], 500, "gsdem-fuzz-")
    bases = {}
    for b in BASES:
        with open(os.path.join(EXAMPLES, b)) as f:
            bases[b] = yaml.safe_load(f)
    # The box flask with its pattern, small: a tenth of the elements and of the sand's volume, the
    # pattern's file found from wherever the mutant is.
    box = bases["pattern-step.yaml"]
    box["sand"]["elements"] = 300
    box["sand"]["solid_volume_m3"] = box["sand"]["solid_volume_m3"] * 300 / 2700
    for pattern in box["patterns"]:
        pattern["file"] = os.path.abspath(os.path.join(EXAMPLES, pattern["file"]))
    failures, refused, accepted, ran = [], 0, 0, 0
    for n in range(a.count):
        base = rng.choice(BASES)
        doc = copy.deepcopy(bases[base])
        doc["output"] = dict(doc.get("output") or {}, directory=os.path.join(work, "out-%04d" % n))
        what = [mutate_tree(rng, doc) for _ in range(rng.choice([1, 1, 2, 3]))]
        text = dump(doc)
        if rng.random() < 0.25:
            text, op = mutate_text(rng, text)
            what.append(op)
        for stale in ("out-%04d" % n, "run-%04d" % n):  # from an earlier use of --keep
            shutil.rmtree(os.path.join(work, stale), ignore_errors=True)
        scene = os.path.join(work, "mutant-%04d.yaml" % n)
        with open(scene, "w") as f:
            f.write(text)
        rc, out, err = run([a.gsdem, "check", scene, "--no-timing"], CHECK_SECONDS)  # the short run below steps it
        problem = None
        if rc == 0:
            accepted += 1
            try:
                doc_ok = yaml.safe_load(text)
            except yaml.YAMLError:
                doc_ok = None  # gsdem read what Python's YAML refuses: run it as written
            run_scene = scene
            if isinstance(doc_ok, dict):
                run_scene = os.path.join(work, "mutant-%04d-short.yaml" % n)
                with open(run_scene, "w") as f:
                    f.write(dump(short(doc_ok)))
            run_dir = os.path.join(work, "run-%04d" % n)
            rc, out, err = run([a.gsdem, "run", run_scene, "-o", run_dir, "--overwrite", "--threads", "1", "--quiet"], RUN_SECONDS)
            ran += 1
            problem = judge_run(rc, err, run_dir)
        else:
            refused += 1
            problem = judge_refusal(rc, err, text)
            if problem is None and os.path.exists(os.path.join(work, "out-%04d" % n)):
                problem = "refused, but wrote its output directory"
        if problem:
            failures.append((scene, ", ".join(what), problem))
            print("FAIL %s (%s): %s" % (scene, ", ".join(what), problem), flush=True)
        if (n + 1) % 50 == 0:
            print("%d mutants: %d refused, %d accepted and run, %d failures" % (n + 1, refused, ran, len(failures)), flush=True)
    print("%d mutants from seed %d: %d refused, %d accepted and run, %d failures (mutants in %s)"
          % (a.count, a.seed, refused, accepted, len(failures), work))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
