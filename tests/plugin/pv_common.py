"""Helpers of the pvpython plugin tests: synthetic packings and run directories, no numpy."""
import math
import os
import random

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkPoints, vtkTypeInt64Array
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def polydata(centres, radii, ids=None, arrays=True):
    """Particles as the solver writes them: vertices with radius, id (int64) and class
    (arrays=False: bare points, as walls)."""
    pd = vtkPolyData()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    verts = vtkCellArray()
    r = vtkDoubleArray()
    r.SetName("radius")
    idarr = vtkTypeInt64Array()
    idarr.SetName("id")
    cls = vtkIntArray()
    cls.SetName("class")
    for k, (c, rad) in enumerate(zip(centres, radii)):
        verts.InsertNextCell(1, [pts.InsertNextPoint(c)])
        r.InsertNextValue(rad)
        idarr.InsertNextValue(ids[k] if ids else k)
        cls.InsertNextValue(k % 2)
    pd.SetPoints(pts)
    pd.SetVerts(verts)
    for a in (r, idarr, cls) if arrays else ():
        pd.GetPointData().AddArray(a)
    return pd


def write_vtp(pd, path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    w = vtkXMLPolyDataWriter()
    w.SetInputData(pd)
    w.SetFileName(path)
    w.Write()


def simple_cubic(n, r):
    return [((2 * i + 1) * r, (2 * j + 1) * r, (2 * k + 1) * r)
            for k in range(n) for j in range(n) for i in range(n)]


def fcc(n, r):
    a = 2 * math.sqrt(2) * r
    basis = ((0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5))
    return [((i + b[0]) * a, (j + b[1]) * a, (k + b[2]) * a)
            for k in range(n) for j in range(n) for i in range(n) for b in basis]


def write_pvd(path, entries):
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n')
        for t, name in entries:
            f.write('<DataSet timestep="%r" part="0" file="%s"/>\n' % (t, name))
        f.write("</Collection>\n</VTKFile>\n")


def fake_run(root, n=1500, steps=(0.0, 0.05, 0.1, 0.15), radius_m=0.025, seed=5):
    """A run directory in the solver's output contract: a bed of spheres in a flask of
    radius 25 mm, squeezed by a plate (z scaled down over time), written in a different
    particle order at every output, with walls, history.csv and run.json."""
    rng = random.Random(seed)
    beads = []
    while len(beads) < n:
        x, y = rng.uniform(-0.023, 0.023), rng.uniform(-0.023, 0.023)
        if x * x + y * y < 0.022 ** 2:
            beads.append((x, y, rng.uniform(0.001, 0.1), rng.choice((0.6e-3, 0.8e-3, 1.0e-3))))
    pvd, wpvd, hist = [], [], []
    for k, t in enumerate(steps):
        squeeze = 1.0 - 2.0 * t  # bed height shrinks to 70% at the end
        order = list(range(n))
        random.Random(100 + k).shuffle(order)
        centres = [(beads[i][0], beads[i][1], beads[i][2] * squeeze) for i in order]
        radii = [beads[i][3] for i in order]
        name = "particles/particles_%06d.vtp" % k
        write_vtp(polydata(centres, radii, ids=order), os.path.join(root, name))
        pvd.append((t, name))
        plate = 0.101 * squeeze
        walls = polydata([(radius_m, 0, 0), (-radius_m, 0, 0), (0, radius_m, 0.17),
                          (0, -radius_m, 0.17)], [0] * 4, arrays=False)
        fa = vtkDoubleArray()
        fa.SetName("plate_z_m")
        fa.InsertNextValue(plate)
        walls.GetFieldData().AddArray(fa)
        wname = "walls/walls_%06d.vtp" % k
        write_vtp(walls, os.path.join(root, wname))
        wpvd.append((t, wname))
        hist.append("%r,%s,%r,%r,0,0,0.6,0,0,0" % (t, "fill" if k == 0 else "squeeze",
                                                   plate, 1e5 * k))
    write_pvd(os.path.join(root, "particles.pvd"), pvd)
    write_pvd(os.path.join(root, "walls.pvd"), wpvd)
    with open(os.path.join(root, "history.csv"), "w") as f:
        f.write("time_s,phase,plate_z_m,plate_pressure_Pa,side_pressure_Pa,bottom_pressure_Pa,"
                "void_fraction,kinetic_energy_J,contacts,mean_coordination\n")
        f.write("\n".join(hist) + "\n")
    with open(os.path.join(root, "run.json"), "w") as f:
        f.write('{"scene": {"name": "synthetic"}, "flask": {"radius_m": %r, "height_m": 0.17},'
                ' "elements": %d, "dt_s": 1e-6, "steps": 150000, "version": "test",'
                ' "outputs": {"particles": "particles.pvd", "walls": "walls.pvd",'
                ' "history": "history.csv"}}\n' % (radius_m, n))
    return os.path.join(root, "run.json")


def check(cond, what):
    if not cond:
        raise AssertionError(what)
    print("ok:", what)
