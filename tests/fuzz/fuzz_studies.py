#!/usr/bin/env python3
"""Mutated study files against `gsdem study plan` and `gsdem study plan --slurm`.

The same seeded mutations as the scenes' (tests/fuzz/fuzz_scenes.py: a value replaced by an extreme
or a wrong type, a key removed, misspelt or added, the text cut short or scrambled) of every study
in examples/studies/. Every mutant must be refused (exit 2 within the time limit, one "gsdem:
error:" line naming a key of the study or of its scene, or the line, or the file) or planned (exit
0, one line a run, the Slurm script written where the study says); never a crash, a hang or
another exit code.

    tests/fuzz/fuzz_studies.py build/bin/gsdem --count 200 --seed 1 [--keep DIR]
"""
import copy
import os
import shutil
import sys

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fuzz_scenes import EXAMPLES, dump, fuzz_options, judge_refusal, mutate_text, mutate_tree, run  # noqa: E402

STUDIES = os.path.join(EXAMPLES, "studies")
PLAN_SECONDS = 30


def main():
    a, rng, work = fuzz_options(__doc__.split("\n")[0], 200, "gsdem-fuzz-studies-")
    bases = {}
    for name in sorted(os.listdir(STUDIES)):
        if name.endswith(".yaml"):
            with open(os.path.join(STUDIES, name)) as f:
                doc = yaml.safe_load(f)
            # Its scenes (the study's, its cases') found from wherever the mutant is.
            for node in [doc] + list(doc.get("cases") or []):
                if isinstance(node.get("scene"), str):
                    node["scene"] = os.path.abspath(os.path.join(STUDIES, node["scene"]))
            bases[name] = doc
    # A refusal may name a key of the scenes the studies run, too.
    scenes_text = "".join(open(os.path.join(EXAMPLES, f)).read() for f in os.listdir(EXAMPLES) if f.endswith(".yaml"))
    failures, refused, planned = [], 0, 0
    for n in range(a.count):
        name = rng.choice(sorted(bases))
        doc = copy.deepcopy(bases[name])
        out = os.path.join(work, "study-%04d" % n)
        shutil.rmtree(out, ignore_errors=True)
        doc["output"] = {"directory": out}
        what = [mutate_tree(rng, doc) for _ in range(rng.choice([1, 1, 2]))]
        text = dump(doc)
        if rng.random() < 0.25:
            text, op = mutate_text(rng, text)
            what.append(op)
        study = os.path.join(work, "mutant-%04d.yaml" % n)
        with open(study, "w") as f:
            f.write(text)
        slurm = rng.random() < 0.3
        rc, out_text, err = run([a.gsdem, "study", "plan", study] + (["--slurm"] if slurm else []), PLAN_SECONDS)
        if rc == 0:
            planned += 1
            problem = None if out_text.strip() else "planned, but printed no run"
        else:
            refused += 1
            problem = judge_refusal(rc, err, text + scenes_text)
        if problem:
            failures.append(study)
            print("FAIL %s (%s%s): %s" % (study, ", ".join(what), ", --slurm" if slurm else "", problem), flush=True)
    print("%d mutated studies from seed %d: %d refused, %d planned, %d failures (mutants in %s)"
          % (a.count, a.seed, refused, planned, len(failures), work))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
