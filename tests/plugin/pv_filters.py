"""pvpython test of the GreenSand filters through their proxies: lattices with known void
fraction (simple cubic: 1 - pi/6) and coordination (6 and 12), layers over a time series.
Usage: pvpython pv_filters.py PLUGIN WORKDIR"""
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


def column(table, name, row=0):
    return table.GetColumnByName(name).GetValue(row)


# --- Void fraction of a 10^3 simple cubic lattice --------------------------------------
n, r = 10, 0.5e-3
pc.write_vtp(pc.polydata(pc.simple_cubic(n, r), [r] * n ** 3), os.path.join(work, "sc.vtp"))
sc = XMLPolyDataReader(FileName=[os.path.join(work, "sc.vtp")])
vf = VoidFraction(Input=sc, Divisions=[n, n, n], NumberOfSlices=n)
glob = sm.Fetch(vf, idx=0)
pc.check(abs(column(glob, "void_fraction") - (1 - math.pi / 6)) < 1e-12,
         "simple cubic void fraction = 1 - pi/6 (%.12f)" % column(glob, "void_fraction"))
vox = sm.Fetch(vf, idx=1)
sf = vox.GetCellData().GetArray("solid_fraction")
h = vox.GetSpacing()
total = sum(sf.GetValue(k) for k in range(sf.GetNumberOfTuples())) * h[0] * h[1] * h[2]
spheres = n ** 3 * 4.0 / 3.0 * math.pi * r ** 3
pc.check(vox.GetNumberOfCells() == n ** 3, "one voxel per lattice cell")
pc.check(abs(total - spheres) / spheres < 0.005, "voxel total = sphere volume within 0.5%")
pc.check(all(abs(sf.GetValue(k) - math.pi / 6) < 1e-9 for k in range(n ** 3)),
         "every voxel at pi/6")
prof = sm.Fetch(vf, idx=2)
pc.check(prof.GetNumberOfRows() == n and all(
    abs(column(prof, "solid_fraction", k) - math.pi / 6) < 1e-12 for k in range(n)),
    "height profile at pi/6 in every slice")

# A coarser, unaligned voxel grid: the total is still the sphere volume.
vf.Divisions = [13, 11, 17]
vox = sm.Fetch(vf, idx=1)
sf = vox.GetCellData().GetArray("solid_fraction")
h = vox.GetSpacing()
total = sum(sf.GetValue(k) for k in range(sf.GetNumberOfTuples())) * h[0] * h[1] * h[2]
pc.check(abs(total - spheres) / spheres < 0.005, "13 x 11 x 17 voxels: total within 0.5%")

# --- Coordination: simple cubic 6, face-centred cubic 12 --------------------------------
cn = CoordinationNumber(Input=sc, Tolerance=1e-6, GenerateContactNetwork=1)
out = sm.Fetch(cn, idx=0)
mean = out.GetFieldData().GetArray("mean_coordination").GetValue(0)
pc.check(abs(mean - 6.0 * (n - 1) / n) < 1e-12, "simple cubic mean coordination 6(n-1)/n")
coord = out.GetPointData().GetArray("coordination")
pc.check(coord.GetRange()[1] == 6, "simple cubic: at most 6 contacts")
interior = [i for i in range(out.GetNumberOfPoints())
            if all(1.5 * r < v < (2 * n - 1.5) * r for v in out.GetPoint(i))]
pc.check(all(coord.GetValue(i) == 6 for i in interior), "simple cubic interior: 6")
net = sm.Fetch(cn, idx=1)
pc.check(net.GetNumberOfLines() == 3 * n * n * (n - 1), "contact network: one line per pair")
pc.check(out.GetFieldData().GetArray("class_mean_coordination").GetNumberOfTuples() == 2,
         "per-class means")

m = 4
pc.write_vtp(pc.polydata(pc.fcc(m, r), [r] * (4 * m ** 3)), os.path.join(work, "fcc.vtp"))
fc = XMLPolyDataReader(FileName=[os.path.join(work, "fcc.vtp")])
out = sm.Fetch(CoordinationNumber(Input=fc, Tolerance=1e-6), idx=0)
coord = out.GetPointData().GetArray("coordination")
a = 2 * math.sqrt(2) * r
interior = [i for i in range(out.GetNumberOfPoints())
            if all(0.6 * a < v < (m - 1.6) * a for v in out.GetPoint(i))]
pc.check(len(interior) > 10 and all(coord.GetValue(i) == 12 for i in interior),
         "face-centred cubic interior: 12 (%d particles)" % len(interior))

# --- Layers over a time series: equal counts, kept by id -------------------------------
run = pc.fake_run(os.path.join(work, "run"))
pvd = PVDReader(FileName=os.path.join(work, "run", "particles.pvd"))
layers = LayerColouring(Input=pvd)
times = list(pvd.TimestepValues)
pc.check(len(times) == 4, "four time steps")
by_time = []
for t in times:
    data = sm.Fetch(ForceTime(Input=layers, ForcedTime=t, IgnorePipelineTime=1))
    ids = data.GetPointData().GetArray("id")
    lay = data.GetPointData().GetArray("layer")
    by_time.append({ids.GetValue(i): lay.GetValue(i) for i in range(data.GetNumberOfPoints())})
counts = [list(by_time[0].values()).count(k) for k in range(5)]
pc.check(counts == [300] * 5, "five equal-count layers at the reference: %s" % counts)
pc.check(all(b == by_time[0] for b in by_time[1:]), "layer of every id stable over time")


# --- The categorical colour-map preset shipped with the plugin ---------------------------
preset = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "pvplugins",
                      "GreenSand", "GreenSandLayers.json")
ImportPresets(preset)
lut = GetColorTransferFunction("layer")
lut.ApplyPreset("GreenSand Layers", True)
pc.check(len(lut.IndexedColors) == 15 and abs(lut.IndexedColors[12] - 215 / 255.0) < 1e-6,
         "GreenSand Layers preset: five categorical colours")
pc.check(lut.InterpretValuesAsCategories == 1, "preset is categorical")

# --- Every proxy and property documented (shown in ParaView's help) ----------------------
import xml.etree.ElementTree as ET
xml_dir = os.path.join(os.path.dirname(preset), "VTK")
for name in ("GreenSandFilters.xml", "GreenSandReaders.xml"):
    for proxy in ET.parse(os.path.join(xml_dir, name)).getroot().iter("SourceProxy"):
        pc.check(proxy.find("Documentation") is not None, "%s documented" % proxy.get("name"))
        for prop in proxy:
            if prop.tag.endswith("Property") or prop.tag == "OutputPort":
                pc.check(prop.find("Documentation") is not None,
                         "%s.%s documented" % (proxy.get("name"), prop.get("name")))
print("all filter checks passed")
