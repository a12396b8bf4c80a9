"""pvpython test of pipelines/void_profile.py on a synthetic run: one CSV row per slice, void
fractions between 0 and 1, the squeezed bed denser than the filled one.
Usage: pvpython pv_pipelines.py PLUGIN WORKDIR PIPELINES_DIR"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pv_common as pc

plugin, work, pipelines = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
sys.path.insert(0, pipelines)
import void_profile

run = pc.fake_run(os.path.join(work, "run"))
out = os.path.join(work, "profile.csv")
void_profile.main([run, out, "--slices", "10", "--plugin", plugin])
with open(out) as f:
    rows = list(csv.reader(f))
pc.check(len(rows) == 11 and len(rows[0]) == 5, "10 slices, z and void fraction at 2 steps")
before = [float(r[3]) for r in rows[1:]]
after = [float(r[4]) for r in rows[1:]]
pc.check(all(0 < v < 1 for v in before + after), "void fractions in (0, 1)")
pc.check(sum(after) < sum(before), "the squeezed bed is denser")
print("pipeline checks passed")
