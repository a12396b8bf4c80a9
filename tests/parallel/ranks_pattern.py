"""A box flask with a pattern across the ranks' column face, on several ranks against one process:
examples/pattern-step.yaml with 300 elements (its step pattern spans the box's middle, where two
ranks' columns meet and four ranks' corners are).

On 2 and 4 ranks: each id once in every snapshot, no element's centre inside the pattern at the
end, the pattern's load (its triangles' pressure times their area, the walls' snapshot summed
over the ranks) within 3 sd of one process's over seeds 1-5, and each rank holding only its share
of the triangles (run.json). Then, from one process's settled fill, the pattern moved sideways
through the bed (motion: velocity) for about 500 steps, on 1, 2 and 4 ranks: every position
within 1e-9 of the smallest radius of one process's (the ranks cut their shares again as it goes).
Last, a run on 2 ranks stopped in the squeeze and continued in one process and on 3 ranks (each
holding the pattern whole, or its own share): no element inside the pattern, its load within 3 sd.

    pvpython ranks_pattern.py GSDEM SCENE WORK_DIR MPIRUN...   (MPIRUN: mpirun and its options, no -np)
"""
import json
import math
import os
import pathlib
import re
import shutil
import statistics
import subprocess
import sys

from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkFiltersCore import vtkThreshold
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkFiltersModeling import vtkSelectEnclosedPoints
from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ranks_common import ENV, check_snapshots, particles, read, run, snapshots, stop_after_rows

gsdem, scene, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
mpirun = sys.argv[4:]
SMALL = ["--set", "sand.elements=300", "--set", "phases.0.min_time_s=0.2", "--set",
         "phases.0.kinetic_energy_per_element_J=1e-6", "--set", "phases.1.speed_m_per_s=0.2", "--set",
         "phases.2.max_time_s=0.01", "--set", "output.every_s=0.1"]


def pattern_of(out):
    """The pattern's cells of the run's last walls snapshot, with their areas."""
    walls = read(snapshots(out, "walls")[-1][1])
    only = vtkThreshold()
    only.SetInputData(walls)
    only.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "wall")
    only.SetLowerThreshold(2.5)
    only.SetUpperThreshold(3.5)
    surface = vtkGeometryFilter()
    surface.SetInputConnection(only.GetOutputPort())
    sizes = vtkCellSizeFilter()
    sizes.SetInputConnection(surface.GetOutputPort())
    sizes.Update()
    return sizes.GetOutput()


def pattern_load_N(out):
    cells = pattern_of(out)
    pressure, area = cells.GetCellData().GetArray("pressure_Pa"), cells.GetCellData().GetArray("Area")
    return sum(pressure.GetTuple1(c) * area.GetTuple1(c) for c in range(cells.GetNumberOfCells()))


def inside_pattern(out):
    """The elements whose centre is inside the pattern at the end."""
    enclosed = vtkSelectEnclosedPoints()
    enclosed.SetInputData(read(snapshots(out)[-1][1]))
    enclosed.SetSurfaceData(pattern_of(out))
    enclosed.Update()
    marks = enclosed.GetOutput().GetPointData().GetArray("SelectedPoints")
    return sum(int(marks.GetTuple1(i)) for i in range(marks.GetNumberOfTuples()))


shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
loads = []
for seed in range(1, 6):
    out = work / ("seed_%d" % seed)
    j = run(gsdem, mpirun, scene, out, extra=[*SMALL, "--set", "seed=%d" % seed])
    if inside_pattern(out):
        raise SystemExit("one process, seed %d: elements inside the pattern" % seed)
    loads.append(pattern_load_N(out))
count = j["element_count"]
mean, sd = statistics.mean(loads), statistics.stdev(loads)
print("one process, seeds 1-5: the pattern's load %.1f +- %.1f N" % (mean, sd))
for ranks in (2, 4):
    out = work / ("ranks_%d" % ranks)
    j = run(gsdem, mpirun, scene, out, ranks, extra=SMALL)
    check_snapshots(out, count)
    load, inside = pattern_load_N(out), inside_pattern(out)
    print("%d ranks: the pattern's load %.1f N (%.1f sd from the mean), %d elements inside it, elements per rank %s" %
          (ranks, load, (load - mean) / sd, inside, j["ranks"]["elements"]))
    if inside:
        raise SystemExit("%d ranks: %d elements inside the pattern" % (ranks, inside))
    held, whole = j["ranks"]["pattern_triangles"], j["patterns"][0]["triangles"]
    print("%d ranks: the pattern's %d triangles, held per rank %s" % (ranks, whole, held))
    if max(held) >= whole or sum(held) < whole:
        raise SystemExit("%d ranks: the ranks hold %s of the pattern's %d triangles" % (ranks, held, whole))
    # gsdem check --ranks says the same beforehand (the columns stay as cut at the start).
    said = subprocess.run([gsdem, "check", str(scene), "--ranks", str(ranks), *SMALL], env=ENV, capture_output=True,
                          text=True, check=True).stdout
    told = [int(n) for n in re.findall(r"^  rank \d+: .*, (\d+) of the patterns' %d triangles$" % whole, said, re.M)]
    if told != held:
        raise SystemExit("%d ranks: gsdem check says the ranks hold %s triangles, the run %s\n%s" % (ranks, told, held, said))
    if abs(load - mean) > 3 * sd:
        raise SystemExit("%d ranks: the pattern's load %.1f N, beyond 3 sd of one process's" % (ranks, load))

# The pattern moving through the settled bed, across the columns' faces: its contacts' springs
# travel with the elements that migrate.
seed_1 = work / "seed_1"
fill_end = json.loads((seed_1 / "run.json").read_text())["phases"][0]["end_s"]
fill = [f for t, f in snapshots(seed_1) if abs(t - fill_end) < 1e-9][0]
text = scene.read_text()
pattern = "{file: %s, scale: 0.001, motion: velocity, velocity_m_per_s: [0.05, 0.02, 0]}" % (
    scene.parent / "patterns" / "step.stl")
moving = work / "moving.yaml"
moving.write_text(re.sub(r"\{file: patterns/step\.stl[^}]*\}", pattern, text[:text.index("\nphases:")]) + "\n"
                  "insertion: {from: %s}\n"
                  "phases:\n  - {type: fill, min_time_s: 0.014, max_time_s: 0.014}\n"
                  "output: {every_s: 0.001, history_every_s: 0.0001}\n" % fill)
SMALL_ONLY = SMALL[:2]  # the element count: the fill's packing is of 300
reference, steps = None, None
for ranks in (1, 2, 4):
    out = work / ("moving_%d" % ranks)
    j = run(gsdem, mpirun, moving, out, ranks, extra=SMALL_ONLY)
    check_snapshots(out, count)
    snaps = {t: particles(f) for t, f in snapshots(out)}
    if ranks == 1:
        reference, steps = snaps, j["steps"]
        r_min = min(r for *_, r in next(iter(snaps.values())).values())
        continue
    if j["steps"] != steps:
        raise SystemExit("the moving pattern: %d steps on %d ranks, %d in one process" % (j["steps"], ranks, steps))
    worst = max(max(math.dist(p[i][:3], reference[t][i][:3]) for i in p) / r_min for t, p in snaps.items())
    print("the pattern moving through the bed, %d steps on %d ranks: every position within %.2g of r_min of one "
          "process's" % (steps, ranks, worst))
    if worst > 1e-9:
        raise SystemExit("the moving pattern on %d ranks: a position %.3g of r_min from one process's" % (ranks, worst))

# Continued on another rank count: the old ranks' shares of the pattern are not what the new ranks,
# or one process, hold.
CHECKPOINTS = [*SMALL, "--set", "output.checkpoint_every_s=0.05"]
stopped = work / "stopped_2"
stop_after_rows([*mpirun, "-np", "2", gsdem, "run", str(scene), "-o", str(stopped), "-q", "--threads", "1",
                 *CHECKPOINTS], stopped, 2, 300)
for ranks in (1, 3):
    out = work / ("continued_%d" % ranks)
    shutil.copytree(stopped, out)
    j = run(gsdem, mpirun, scene, out, ranks, extra=CHECKPOINTS, restart=True)
    check_snapshots(out, count)
    load, inside = pattern_load_N(out), inside_pattern(out)
    print("2 ranks stopped at t = %.3f s, continued on %d: the pattern's load %.1f N (%.1f sd from the mean), %d "
          "elements inside it" % (j["restarts"][-1]["time_s"], ranks, load, (load - mean) / sd, inside))
    if inside or abs(load - mean) > 3 * sd:
        raise SystemExit("continued on %d ranks: %d elements inside the pattern, its load %.1f N" % (ranks, inside, load))
print("ranks_pattern: passed")
