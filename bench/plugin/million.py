"""pvpython: the GreenSand plugin on a solver run of 10^6 elements (bench/plugin/million.sh makes
the run): the run reader, Coordination Number, Layer Colouring and Void Fraction (global with the
profile, and 64^3 voxels) at the run's last output, each timed and with the process's resident
memory after it; then the first look (OpenDataFile, Show, Render: true-size spheres coloured by
layer) rendered to a PNG. Prints one JSON object.
Usage: pvpython million.py PLUGIN RUN_DIR PNG"""
import json
import os
import sys
import time

from paraview.simple import *
from paraview import servermanager as sm

plugin, run_dir, png = sys.argv[1:4]
LoadPlugin(plugin, ns=globals())


def rss_MB():
    for line in open("/proc/self/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    return 0.0


rows = []


def timed(name, make, port=0):
    """Makes the proxy, updates it at the last output time, and records time and memory."""
    start = time.perf_counter()
    proxy = make()
    proxy.UpdatePipeline(last)
    rows.append({"step": name, "s": time.perf_counter() - start, "rss_MB": rss_MB()})
    return proxy


rows.append({"step": "pvpython with the plugin loaded", "s": 0.0, "rss_MB": rss_MB()})
start = time.perf_counter()
run = OpenDataFile(os.path.join(run_dir, "run.json"))
times = list(run.TimestepValues)
last = times[-1]
run.UpdatePipeline(last)
rows.append({"step": "run reader (run.json, the last snapshot)", "s": time.perf_counter() - start, "rss_MB": rss_MB()})
info = run.GetDataInformation(0)
elements = info.GetNumberOfPoints()

timed("Coordination Number", lambda: CoordinationNumber(Input=run))
timed("Layer Colouring", lambda: LayerColouring(Input=run))
timed("Void Fraction, global and profile", lambda: VoidFraction(Input=run, ComputeVoxels=0))
timed("Void Fraction, 64^3 voxels", lambda: VoidFraction(Input=run, ComputeVoxels=1, Divisions=[64, 64, 64]))

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 400]
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.ViewTime = last
start = time.perf_counter()
Show(run, view)
Show(OutputPort(run, 1), view)
Render(view)
rows.append({"step": "first look: Show and the first Render (spheres by layer)", "s": time.perf_counter() - start,
             "rss_MB": rss_MB()})
start = time.perf_counter()
SaveScreenshot(png, view, ImageResolution=[1200, 400])
rows.append({"step": "a render to PNG (1200 x 400)", "s": time.perf_counter() - start, "rss_MB": rss_MB()})
print(json.dumps({"elements": elements, "time_s": last, "outputs": len(times), "rows": rows}))
