"""pvpython test of a mold around a pattern, under Xvfb: the coarse step-pattern squeeze
(examples/pattern-step.yaml, 300 elements, a fast plate) run by the solver and opened through
run.json; the walls carry the pattern's triangles with their load; Mold Hardness paints them
(and only them, with Wall = Patterns); Void Fraction's Auto region is the box less the pattern,
as the solver counts; pipelines/mold_hardness.py renders its picture.
Usage: pvpython pv_molds.py PLUGIN WORKDIR GSDEM SCENE PIPELINES (exit 77 without the solver)"""
import json
import math

import numpy
import os
import subprocess
import sys

plugin, work, gsdem, scene, pipelines = sys.argv[1:6]
if not os.path.exists(gsdem):
    print("no solver at %s: skipped" % gsdem)
    sys.exit(77)
from paraview.simple import *
from paraview import servermanager as sm
from vtkmodules.util.numpy_support import vtk_to_numpy

LoadPlugin(plugin, ns=globals())
out = os.path.join(work, "run")
subprocess.run([gsdem, "run", scene, "-o", out, "--overwrite", "--quiet", "--threads", "2",
                "--set", "sand.elements=300", "--set", "phases.0.min_time_s=0.2",
                "--set", "phases.0.kinetic_energy_per_element_J=1e-6", "--set", "phases.1.speed_m_per_s=0.2",
                "--set", "phases.2.max_time_s=0.01", "--set", "output.every_s=0.1"], check=True, timeout=500)
run = json.load(open(os.path.join(out, "run.json")))
assert run["flask"]["shape"] == "box", run["flask"]
assert run["patterns"][0]["triangles"] == 3272, run["patterns"]

src = OpenDataFile(os.path.join(out, "run.json"))
src.UpdatePipelineInformation()
t = src.TimestepValues[-1]  # the end of the hold
particles_at = ForceTime(Input=src, ForcedTime=t, IgnorePipelineTime=1)
walls_at = ForceTime(Input=OutputPort(src, 1), ForcedTime=t, IgnorePipelineTime=1)
walls = sm.Fetch(walls_at)
wall = vtk_to_numpy(walls.GetCellData().GetArray("wall"))
pressure = vtk_to_numpy(walls.GetCellData().GetArray("pressure_Pa"))
assert (wall == 3).sum() == 3272, (wall == 3).sum()
assert pressure[wall == 3].max() > 0, "no load on the pattern"
# The plate's pressure in the walls' cell data is the run's.
plate = pressure[wall == 2]
assert len(plate) == 1 and abs(plate[0] - run["final"]["plate_pressure_Pa"]) < 1e-6 * plate[0], (plate, run["final"])

hardness = MoldHardness(Input=particles_at, Surface=walls_at, Wall=3, LayerThickness=0.008, AveragingRadius=0.005)
hardness.UpdatePipeline(t)
h = sm.Fetch(hardness)
solid = vtk_to_numpy(h.GetCellData().GetArray("solid_fraction"))
wall = vtk_to_numpy(h.GetCellData().GetArray("wall"))  # its cells: the walls' cut up (CellSize)
assert all(math.isnan(v) for v in solid[wall != 3]), "cells other than the pattern's measured"
on = solid[wall == 3]
measured = on[~numpy.isnan(on)]
# The pattern's faces in the sand are measured; those with no sand by them (its base on the
# flask's bottom) are left out, NaN and hidden.
assert len(measured) > 0.5 * len(on), (len(measured), len(on))
ghosts = vtk_to_numpy(h.GetCellData().GetArray("vtkGhostType"))
assert ((ghosts != 0) == numpy.isnan(solid)).all(), "the cells left out are not the hidden ones"
assert 0.2 < float(measured.mean()) < 0.8, measured.mean()
# Given the run's particles alone and its defaults, it reads the walls of their time and measures
# the pattern (the run has one): the same cells and numbers.
alone = sm.Fetch(MoldHardness(Input=particles_at, LayerThickness=0.008, AveragingRadius=0.005))
same = vtk_to_numpy(alone.GetCellData().GetArray("solid_fraction"))
assert len(same) == len(solid) and numpy.array_equal(numpy.isnan(same), numpy.isnan(solid)), "other cells"
assert numpy.allclose(same[~numpy.isnan(same)], solid[~numpy.isnan(solid)], rtol=0, atol=1e-12)

vf = VoidFraction(Input=particles_at, Walls=walls_at, ComputeVoxels=0, ComputeProfile=0)
vf.UpdatePipeline(t)
table = sm.Fetch(vf)
region = table.GetColumnByName("region_volume_m3").GetValue(0)
void = table.GetColumnByName("void_fraction").GetValue(0)
box = run["flask"]["width_m"] * run["flask"]["depth_m"]
expected = box * run["final"]["plate_z_m"] - run["patterns"][0]["volume_m3"]
assert abs(region - expected) < 1e-9 * expected, (region, expected)
assert abs(void - run["final"]["void_fraction"]) < 1e-6, (void, run["final"]["void_fraction"])

sys.path.insert(0, pipelines)
import mold_hardness
mold_hardness.load_plugin(plugin, vars(mold_hardness))
png = os.path.join(work, "hardness.png")
mean, soft = mold_hardness.render(os.path.join(out, "run.json"), png, size=(900, 400))
assert os.path.getsize(png) > 20000, os.path.getsize(png)
assert 0.2 < mean < 0.8, mean
print("pv_molds: ok, mean solid fraction %.3f on the pattern" % mean)
