"""pvpython test of the GreenSand readers: a LIGGGHTS dump written here (found by File > Open's
reader factory, columns by name, time steps) and a gsdem run directory (multiblock + history,
time aware), with the filters applied to the run.
Usage: pvpython pv_readers.py PLUGIN WORKDIR"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pv_common as pc
from paraview.simple import *
from paraview import servermanager as sm

plugin, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
LoadPlugin(plugin, ns=globals())

# --- LIGGGHTS dump: three snapshots in one file, columns in a peer's order -------------
dump = os.path.join(work, "dump.sand")
with open(dump, "w") as f:
    for step in (0, 5000, 10000):
        f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n3\n" % step)
        f.write("ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n")
        f.write("ITEM: ATOMS type id radius xs ys zs vx vy vz fx fy fz c_stress[1] c_stress[2] c_stress[3]\n")
        for i in (3, 1, 2):
            f.write("1 %d 0.5e-3 0.%d 0.5 0.25 0 0 %g 1 2 3 7 8 9\n" % (i, i, -0.1 * step))
reader = OpenDataFile(dump)
pc.check(reader.GetXMLName() == "LIGGGHTSDumpReader", "dump.* opens with the LIGGGHTS reader")
reader.TimeStepSize = 1e-5
reader.UpdatePipelineInformation()
pc.check([round(t, 9) for t in reader.TimestepValues] == [0.0, 0.05, 0.1],
         "time = TIMESTEP x dt: %s" % list(reader.TimestepValues))
data = sm.Fetch(ForceTime(Input=reader, ForcedTime=0.05, IgnorePipelineTime=1))
pd = data.GetPointData()
pc.check(data.GetNumberOfPoints() == 3, "3 atoms")
pc.check(pd.GetArray("id").GetValue(0) == 3 and abs(data.GetPoint(0)[0] - 0.3) < 1e-12,
         "id and unscaled x by name")
pc.check(pd.GetArray("velocity").GetComponent(0, 2) == -500.0, "vz of step 5000")
pc.check(pd.GetArray("c_stress").GetNumberOfComponents() == 3, "c_stress[1..3] as a vector")
pc.check(data.GetFieldData().GetArray("timestep").GetValue(0) == 5000, "field data timestep")
pc.check(data.GetFieldData().GetArray("time_is_step") is None, "times in seconds with TimeStepSize")
# Without TIME items or TimeStepSize the times are the steps, and the data says so.
reader.TimeStepSize = 0
reader.UpdatePipelineInformation()
pc.check(list(reader.TimestepValues) == [0.0, 5000.0, 10000.0], "time = TIMESTEP: %s" % list(reader.TimestepValues))
by_step = sm.Fetch(ForceTime(Input=reader, ForcedTime=5000, IgnorePipelineTime=1))
pc.check(by_step.GetFieldData().GetArray("time_is_step").GetValue(0) == 1, "time_is_step without TIME or dt")
reader.TimeStepSize = 1e-5
cn = sm.Fetch(CoordinationNumber(Input=reader, Tolerance=0.0), idx=0)
pc.check(cn.GetPointData().GetArray("coordination") is not None, "filters apply to a dump")

# --- gsdem run directory ----------------------------------------------------------------
runjson = pc.fake_run(os.path.join(work, "run"))
run = OpenDataFile(runjson)
pc.check(run.GetXMLName() == "GreenSandRunReader", "run.json opens with the gsdem run reader")
run.UpdatePipelineInformation()
times = list(run.TimestepValues)
pc.check(times == [0.0, 0.05, 0.1, 0.15], "run time steps: %s" % times)
particles = sm.Fetch(ForceTime(Input=run, ForcedTime=0.1, IgnorePipelineTime=1))
pc.check(particles.IsA("vtkPolyData") and particles.GetNumberOfPoints() == 1500, "1500 particles (output 0)")
plate = particles.GetFieldData().GetArray("plate_z_m").GetValue(0)
pc.check(abs(plate - 0.101 * 0.8) < 1e-12, "plate_z_m at t = 0.1 from the walls")
walls = sm.Fetch(ForceTime(Input=OutputPort(run, 1), ForcedTime=0.1, IgnorePipelineTime=1))
pc.check(walls.GetNumberOfPoints() == 4 and walls.GetPointData().GetArray("radius") is None, "the walls (output 1)")
hist = sm.Fetch(run, idx=2)
pc.check(hist.GetNumberOfRows() == 4 and hist.GetColumnByName("phase").GetValue(1) == "squeeze",
         "history table with its phase column (output 2)")
curve = sm.Fetch(run, idx=3)
pc.check(curve.GetNumberOfRows() == 3 and curve.GetColumnName(0) == "plate_pressure_MPa"
         and abs(curve.GetColumnByName("plate_pressure_MPa").GetValue(2) - 0.3) < 1e-12,
         "compaction curve (output 3): the squeeze rows, in MPa")

# Void fraction of the run: the flask (R = 25 mm) below the plate or the bed top.
vf = VoidFraction(Input=run)
g = sm.Fetch(ForceTime(Input=vf, ForcedTime=0.1, IgnorePipelineTime=1))
pc.check(abs(g.GetColumnByName("region_radius_m").GetValue(0) - 0.025) < 1e-15,
         "auto region: flask radius from run.json")
height = g.GetColumnByName("region_height_m").GetValue(0)
top = max(particles.GetPoint(i)[2] + particles.GetPointData().GetArray("radius").GetValue(i)
          for i in range(particles.GetNumberOfPoints()))
pc.check(abs(height - min(plate, top)) < 1e-12, "auto region: up to min(plate, bed top)")
solid = sum(4.0 / 3.0 * math.pi * particles.GetPointData().GetArray("radius").GetValue(i) ** 3
            for i in range(particles.GetNumberOfPoints())
            if particles.GetPoint(i)[2] <= height)
expected = 1 - solid / (math.pi * 0.025 ** 2 * height)
pc.check(abs(g.GetColumnByName("void_fraction").GetValue(0) - expected) < 1e-12,
         "run void fraction = 1 - V_solid / (pi R^2 h) = %.4f" % expected)

# Over time: Plot Data Over Time on the one-row table (Rows) gives one row per output.
over = sm.Fetch(PlotDataOverTime(Input=vf, OnlyReportSelectionStatistics=0,
                                 FieldAssociation="Rows")).GetBlock(0)
pc.check(over.GetNumberOfRows() == 4, "void fraction over time: one row per output")
phis = [over.GetColumnByName("void_fraction").GetValue(k) for k in range(4)]
pc.check(all(b < a for a, b in zip(phis, phis[1:])), "void fraction falls in the squeeze %s"
         % ["%.3f" % p for p in phis])

# Layers on the run's particles.
lay = sm.Fetch(ForceTime(Input=LayerColouring(Input=run), ForcedTime=0.15, IgnorePipelineTime=1))
pc.check(lay.GetPointData().GetArray("layer") is not None, "layers on the run")
print("all reader checks passed")
