"""The GreenSand reader and filters on ranks (`mpirun -np R pvbatch`) give the numbers of one process.

Run by tests/parallel/pvbatch_ranks.sh. Reads a run (RUN_DIR/run.json) and writes what the
reader and each filter make of it to OUT_JSON (on the first rank): the particles by id (position,
layer, the layer during the fill, coordination), Void Fraction's void, its height profile and the
integral of its voxels, Coordination Number's means and contacts, Layer Colouring's layers and
boundaries, and Mold Hardness on the walls; and checks that each rank read its share of the
pieces (as many ranks hold particles as there are pieces, or ranks). With REFERENCE_JSON (the
same run read by one process), compares: ids, positions, layers and coordination exactly, the sums over the ranks to
1e-12 of their size (the order of the sums changes with the ranks).

    pvbatch pvbatch_ranks.py PLUGIN RUN_DIR OUT_JSON [REFERENCE_JSON]
"""
import builtins  # a Programmable Filter's script puts numpy's sum, min, max in this module's globals
import json
import math
import sys

from paraview import servermanager as sm
from paraview.simple import (ForceTime, IntegrateVariables, LoadPlugin, OpenDataFile, OutputPort,
                             ProgrammableFilter)
from paraview.vtk.util.numpy_support import vtk_to_numpy

plugin, run_dir, out = sys.argv[1], sys.argv[2], sys.argv[3]
reference = json.load(open(sys.argv[4])) if len(sys.argv) > 4 else None
LoadPlugin(plugin, ns=globals())  # CoordinationNumber, LayerColouring, MoldHardness, VoidFraction

run = OpenDataFile(run_dir + "/run.json")
run.UpdatePipelineInformation()
times = list(run.TimestepValues)
t, t_fill = times[-1], times[1]  # the end of the hold; an output of the fill (layers -1 on file)
at = ForceTime(Input=run, ForcedTime=t, IgnorePipelineTime=1)
walls_at = ForceTime(Input=OutputPort(run, 1), ForcedTime=t, IgnorePipelineTime=1)


def by_id(data, *names):
    """{id: [values of the named point arrays (3-vectors flattened)]} of a fetched polydata."""
    ids = vtk_to_numpy(data.GetPointData().GetArray("id"))
    columns = [vtk_to_numpy(data.GetPoints().GetData()) if n == "xyz" else
               vtk_to_numpy(data.GetPointData().GetArray(n)) for n in names]
    rows = {}
    for k, i in enumerate(ids):
        rows[str(int(i))] = [float(v) for c in columns for v in (c[k] if c.ndim > 1 else [c[k]])]
    return rows


def field(data, name):
    a = data.GetFieldData().GetArray(name)
    return [a.GetValue(k) for k in range(a.GetNumberOfTuples())]


# Each rank's share of the particles, as one point per rank (Fetch appends the ranks' polydata).
share = ProgrammableFilter(Input=at, OutputDataSetType="vtkPolyData", Script="""
import vtk
out = self.GetOutput()
out.SetPoints(vtk.vtkPoints())
out.GetPoints().InsertNextPoint(0, 0, 0)
for name, value in (("rank", vtk.vtkMultiProcessController.GetGlobalController().GetLocalProcessId()),
                    ("particles", self.GetInput().GetNumberOfPoints())):
    column = vtk.vtkIntArray()
    column.SetName(name)
    column.InsertNextValue(value)
    out.GetPointData().AddArray(column)
""")
shares = sm.Fetch(share)
read = sorted(zip(vtk_to_numpy(shares.GetPointData().GetArray("rank")),
                  vtk_to_numpy(shares.GetPointData().GetArray("particles"))))
pieces = json.load(open(run_dir + "/run.json")).get("ranks", {}).get("count", 1)
holding = len([n for _, n in read if n > 0])
assert holding == builtins.min(pieces, len(read)), f"{pieces} pieces read on {len(read)} ranks as {read}"
print("each rank's particles:", [int(n) for _, n in read])

result = {}
particles = sm.Fetch(at)
fill = sm.Fetch(ForceTime(Input=run, ForcedTime=t_fill, IgnorePipelineTime=1))
result["particles"] = by_id(particles, "xyz", "layer", "radius")
result["fill_layers"] = by_id(fill, "layer")
result["walls_cells"] = sm.Fetch(walls_at).GetNumberOfCells()

vf = VoidFraction(Input=at, ComputeVoxels=1, ComputeProfile=1)
table = sm.Fetch(vf)
result["void_fraction"] = table.GetColumnByName("void_fraction").GetValue(0)
result["particles_in_region"] = table.GetColumnByName("particles_in_region").GetValue(0)
result["table_rows"] = table.GetNumberOfRows()
profile = sm.Fetch(vf, None, None, 2)
result["profile"] = list(vtk_to_numpy(profile.GetColumnByName("void_fraction")))
voxels = sm.Fetch(IntegrateVariables(Input=OutputPort(vf, 1)))
result["voxel_volume_m3"] = vtk_to_numpy(voxels.GetCellData().GetArray("Volume"))[0]
result["voxel_solid_m3"] = vtk_to_numpy(voxels.GetCellData().GetArray("solid_fraction"))[0]

coordination = CoordinationNumber(Input=at, GenerateContactNetwork=1)
c = sm.Fetch(coordination)
result["coordination"] = by_id(c, "coordination")
result["mean_coordination"] = field(c, "mean_coordination")[0]
result["contacts"] = field(c, "contacts")[0]
result["class_mean_coordination"] = field(c, "class_mean_coordination")
result["network_lines"] = sm.Fetch(coordination, None, None, 1).GetNumberOfLines()

layers = sm.Fetch(LayerColouring(Input=at, NumberOfLayers=4))
result["layer_colouring"] = by_id(layers, "layer")
result["layer_boundaries"] = field(layers, "layer_boundaries_z_m")

hardness = sm.Fetch(MoldHardness(Input=at, Surface=walls_at, Wall=-1, LayerThickness=0.004,
                                 SampleSpacing=0.002))
solid = vtk_to_numpy(hardness.GetCellData().GetArray("solid_fraction"))
result["hardness"] = [float(v) for v in solid if not math.isnan(v)]

if reference is None:
    json.dump(result, open(out, "w"))
    sys.exit(0)

failures = []
EXACT = ("particles", "fill_layers", "walls_cells", "particles_in_region", "table_rows", "coordination",
         "contacts", "network_lines", "layer_colouring", "layer_boundaries")
for key in EXACT:
    if result[key] != reference[key]:
        failures.append(f"{key}: {str(result[key])[:200]} against one process's {str(reference[key])[:200]}")
for key in ("void_fraction", "profile", "voxel_volume_m3", "voxel_solid_m3", "mean_coordination",
            "class_mean_coordination", "hardness"):
    mine, theirs = result[key], reference[key]
    mine, theirs = (mine, theirs) if isinstance(mine, list) else ([mine], [theirs])
    if len(mine) != len(theirs) or builtins.any(builtins.abs(a - b) > 1e-12 * builtins.max(1.0, builtins.abs(b))
                                                for a, b in zip(mine, theirs)):
        failures.append(f"{key}: {mine[:5]} against one process's {theirs[:5]}")
assert result["particles"] and result["hardness"], "nothing read"
if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"{len(result['particles'])} elements, void {result['void_fraction']:.6f}, mean coordination "
      f"{result['mean_coordination']:.3f}, {result['network_lines']} contacts: as in one process")
