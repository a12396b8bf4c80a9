"""Mold Hardness with its defaults on finished runs, timed (pvpython; run by mold_hardness.sh).

    pvpython mold_hardness.py PLUGIN REPORT RUN_DIR...

Each run: the run reader's particles at the last output, Mold Hardness given them alone (it reads
the walls of that time; Wall: the patterns when there are any, else every wall), best and median
wall time of 3 updates, the cells it cut the walls into and measured, the surface points it
sampled, the area-weighted mean solid fraction. Appends a Markdown table to REPORT.
"""
import statistics
import sys
import time

from paraview import servermanager as sm
from paraview.simple import LoadPlugin, OpenDataFile

plugin, report, runs = sys.argv[1], sys.argv[2], sys.argv[3:]
LoadPlugin(plugin, ns=globals())
rows = []
for run_dir in runs:
    run = OpenDataFile(run_dir + "/run.json")
    run.UpdatePipelineInformation()
    t = run.TimestepValues[-1]
    run.UpdatePipeline(t)
    times = []
    for _ in range(3):
        hardness = MoldHardness(Input=run)  # noqa: F821 (the plugin's)
        start = time.perf_counter()
        hardness.UpdatePipeline(t)
        times.append(time.perf_counter() - start)
    out = sm.Fetch(hardness)
    solid = out.GetCellData().GetArray("solid_fraction")
    measured = sum(1 for c in range(out.GetNumberOfCells()) if solid.GetValue(c) == solid.GetValue(c))
    fd = out.GetFieldData()
    rows.append("| %s | %.2f / %.2f s | %d | %d | %d | %.4f |" % (
        run_dir.rstrip("/").split("/")[-1], min(times), statistics.median(times), out.GetNumberOfCells(),
        measured, fd.GetArray("surface_sample_points").GetValue(0), fd.GetArray("mean_solid_fraction").GetValue(0)))
with open(report, "a") as f:
    f.write("| run | best / median of 3 | cells | measured | surface points | mean solid fraction |\n")
    f.write("|---|---:|---:|---:|---:|---:|\n")
    f.write("\n".join(rows) + "\n")
