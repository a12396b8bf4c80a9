"""Catalyst tests: runs a short gsdem squeeze with the scripts of pipelines/catalyst and checks
their products against the solver's own output.

    pvpython tests/catalyst/test_catalyst.py CASE WORKDIR
    CASE: extract | csv | cadence | render | same_as_vtp | write_vtp | script_error | syntax_error | import_error |
          asks_nothing | live | live_no_gui | fields | plugin (GSDEM_PLUGIN = GreenSand.so) |
          ranks (GSDEM_MPIRUN = mpirun and its options; with GSDEM_PLUGIN, the plugin's script too) |
          ranks_render (GSDEM_MPIRUN; needs an X server)

Environment: GSDEM_BIN (the gsdem program), GSDEM_SOURCE_DIR (the source tree). The render case
needs an X server (CTest runs it under xvfb-run).
"""
import csv
import glob
import json
import math
import os
import re
import subprocess
import sys
from xml.etree import ElementTree

SOURCE = os.environ["GSDEM_SOURCE_DIR"]
GSDEM = os.environ["GSDEM_BIN"]
SCRIPTS = os.path.join(SOURCE, "pipelines", "catalyst")
TEST_SCRIPTS = os.path.join(SOURCE, "tests", "catalyst", "scripts")
SCENE = os.path.join(SOURCE, "examples", "tiny-squeeze.yaml")
# tiny-squeeze cut short: 0.004 s of fill, 0.002 s of squeeze, 0.0002 s of hold (about 350 steps).
SHORT = ["--set", "phases.0.min_time_s=0.004", "--set", "phases.0.max_time_s=0.004",
         "--set", "phases.1.max_time_s=0.002", "--set", "phases.2.max_time_s=0.0002"]
N_PARTICLES = 300


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)


def command(out, scripts, extra=()):
    """gsdem running the short scene into OUT with the Catalyst SCRIPTS (EXTRA: more options)."""
    cmd = [GSDEM, "run", SCENE, "-o", out, "--overwrite", "--quiet", "--threads", "1"] + SHORT + list(extra)
    for s in scripts:
        cmd += ["--catalyst", s]
    return cmd


def run(out, scripts, extra=(), env=None, expect_ok=True):
    cmd = command(out, scripts, extra)
    e = dict(os.environ)
    e.update(env or {})
    p = subprocess.run(cmd, env=e, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    print(" ".join(cmd))
    print(p.stdout)
    print(p.stderr)
    if expect_ok:
        check(p.returncode == 0, "gsdem exited with %d" % p.returncode)
    return p


def read_vtk(path):
    from paraview.vtk.vtkIOXML import vtkXMLGenericDataObjectReader
    r = vtkXMLGenericDataObjectReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutputDataObject(0)


def array(data, name):
    a = data.GetPointData().GetArray(name)
    check(a is not None, "array %s missing" % name)
    return tuples(a)


def tuples(a):
    return [a.GetTuple(i) for i in range(a.GetNumberOfTuples())]


def points(data):
    return tuples(data.GetPoints().GetData())


def cells(data):  # every cell kind, as (kind, connectivity, offsets)
    return [(kind, tuples(c.GetConnectivityArray()), tuples(c.GetOffsetsArray()))
            for kind, c in (("verts", data.GetVerts()), ("lines", data.GetLines()),
                            ("strips", data.GetStrips()), ("polys", data.GetPolys()))]


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


def steps_of(out):
    with open(os.path.join(out, "run.json")) as f:
        return int(json.load(f)["steps"])


def case_extract(work):
    out = os.path.join(work, "extract")
    run(out, [os.path.join(SCRIPTS, "extract_vtp.py")], env={"GSDEM_CATALYST_EVERY": "250"})
    steps = steps_of(out)
    files = sorted(glob.glob(os.path.join(out, "catalyst", "particles_*.vtp")))
    expected = [250 * k for k in range(steps // 250 + 1)]
    got = [int(re.search(r"particles_(\d+)\.vtp", f).group(1)) for f in files]
    check(got == expected, "extract steps %s, expected %s" % (got, expected))
    reference = read_vtk(sorted(glob.glob(os.path.join(out, "particles", "*.vtp")))[0])
    ids = sorted(int(v[0]) for v in array(reference, "id"))
    for f in files:
        d = read_vtk(f)
        check(d.GetNumberOfPoints() == N_PARTICLES, "%s: %d points" % (f, d.GetNumberOfPoints()))
        check(sorted(int(v[0]) for v in array(d, "id")) == ids, "%s: ids differ" % f)
        check(int(field(d, "step")) == int(re.search(r"_(\d+)\.vtp", f).group(1)),
              "%s: step field" % f)
        for name in ("class", "radius", "core_radius", "velocity", "angular_velocity", "force",
                     "coordination", "layer", "initial_position"):
            array(d, name)
    walls = sorted(glob.glob(os.path.join(out, "catalyst", "walls_*.vtp")))
    check(len(walls) == len(files), "%d wall extracts for %d particle extracts" % (len(walls), len(files)))
    # The collection lists every extract with its simulated time, in order; both are whole XML
    # (the script grows them in place) and open in ParaView's reader as a time series.
    from paraview.simple import PVDReader

    def collection(name, count):  # the (timestep, file) entries of NAME.pvd, which has COUNT steps
        path = os.path.join(out, "catalyst", name + ".pvd")
        entries = [(e.get("timestep"), e.get("file"))
                   for e in ElementTree.parse(path).getroot().iter("DataSet") if e.get("part") == "0"]
        steps = PVDReader(FileName=path).TimestepValues
        check(len(steps) == count, "%s: %d time steps, %d extracts" % (path, len(steps), count))
        return entries

    collection("walls", len(walls))
    listed = collection("particles", len(files))
    check([f for _, f in listed] == [os.path.basename(f) for f in files], "particles.pvd lists %s" % listed)
    times = [float(t) for t, _ in listed]
    check(times == sorted(times) and times[0] == 0.0, "particles.pvd times %s" % times)
    print("extract: %d extracts of %d particles at steps %s" % (len(files), N_PARTICLES, got))


def insitu_rows_as_history(out, csv_path, every):
    """The rows history_csv.py wrote every EVERY steps into CSV_PATH are the rows of OUT's
    history.csv (written every step) at the same times; their count."""
    steps = steps_of(out)
    with open(os.path.join(out, "history.csv")) as f:
        history = list(csv.DictReader(f))
    with open(csv_path) as f:
        insitu = list(csv.DictReader(f))
    check(len(insitu) == steps // every + 1, "%d rows for %d steps" % (len(insitu), steps))
    by_time = {}
    for row in history:
        by_time.setdefault(float(row["time_s"]), row)
    times = sorted(by_time)
    for row in insitu:
        t = float(row["time_s"])
        # history.csv prints 10 significant digits: the nearest row, within that precision.
        k = min(range(len(times)), key=lambda i: abs(times[i] - t))
        h = by_time[times[k]]
        check(abs(times[k] - t) <= 1e-9 * max(abs(t), 1e-12) + 1e-15,
              "no history row at t = %r (nearest %r)" % (t, times[k]))
        check(h["phase"] == row["phase"], "phase at t = %r: %s vs %s" % (t, h["phase"], row["phase"]))
        for name in ("plate_z_m", "plate_pressure_Pa", "side_pressure_Pa", "bottom_pressure_Pa",
                     "void_fraction"):
            a, b = float(row[name]), float(h[name])
            check(abs(a - b) <= 1e-9 * max(abs(a), abs(b)) + 1e-12,
                  "%s at t = %r: in situ %r, history.csv %r" % (name, t, a, b))
    return len(insitu)


def case_csv(work):
    out = os.path.join(work, "csv")
    # history.csv every step, so that every in-situ row has its solver row at the same time.
    csv_path = os.path.join(out, "insitu.csv")
    p = run(out, [os.path.join(SCRIPTS, "history_csv.py")], ["--set", "output.history_every_s=1e-9"],
            env={"GSDEM_CATALYST_EVERY": "100", "GSDEM_CATALYST_CSV": csv_path})
    check("not a multiple" not in p.stderr, "a warning for a frequency the cadence divides")
    print("csv: %d rows equal to history.csv" % insitu_rows_as_history(out, csv_path, 100))


def case_ranks(work):
    """The run on 2 ranks (GSDEM_MPIRUN: mpirun and its options): each rank gives its column's
    elements, and the scripts are the same. history_csv.py's file is the first rank's, its rows
    those of the run's history.csv (the samples are the whole bed's); extract_vtp.py writes each
    extract in pieces with their index, which hold every id once; plugin_void_fraction.py's
    filters sum over the ranks: its rows (the first rank's) are the whole bed's, as in one process."""
    mpirun = os.environ["GSDEM_MPIRUN"].split() + ["-np", "2"]
    # pvpython is an MPI program itself: its launcher's variables would make mpirun a part of it.
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "PMI_"))}
    out = os.path.join(work, "ranks")
    csv_path = os.path.join(out, "insitu.csv")
    env.update({"GSDEM_CATALYST_EVERY": "50", "GSDEM_CATALYST_CSV": csv_path, "OMP_NUM_THREADS": "1"})
    cmd = mpirun + command(out, [os.path.join(SCRIPTS, "history_csv.py"), os.path.join(SCRIPTS, "extract_vtp.py")],
                           ["--set", "output.history_every_s=1e-9"])
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    print(" ".join(cmd), p.stdout, p.stderr, sep="\n")
    check(p.returncode == 0, "gsdem on 2 ranks exited with %d" % p.returncode)
    rows = insitu_rows_as_history(out, csv_path, 50)
    from paraview.vtk.vtkIOXML import vtkXMLPPolyDataReader
    indexes = sorted(glob.glob(os.path.join(out, "catalyst", "particles_*.pvtp")))
    check(len(indexes) == rows, "%d extracts in pieces for %d rows" % (len(indexes), rows))
    for f in indexes:
        check(os.path.isfile(f[:-5] + "_1.vtp"), "%s: no second rank's piece" % f)
        r = vtkXMLPPolyDataReader()
        r.SetFileName(f)
        r.Update()
        d = r.GetOutput()
        check(sorted(int(v[0]) for v in array(d, "id")) == list(range(N_PARTICLES)), "%s: not each id once" % f)
        for name in ("radius", "velocity", "layer"):
            array(d, name)
    listed = [e.get("file") for e in ElementTree.parse(os.path.join(out, "catalyst", "particles.pvd")).getroot().iter("DataSet")]
    check(listed == [os.path.basename(f) for f in indexes], "particles.pvd lists %s" % listed)
    walls = glob.glob(os.path.join(out, "catalyst", "walls_*.vtp"))
    check(len(walls) == rows and read_vtk(walls[0]).GetNumberOfPoints() > 0, "%d wall extracts" % len(walls))
    plugin = os.environ.get("GSDEM_PLUGIN")
    if plugin:
        plugin_csv = os.path.join(work, "ranks_plugin", "plugin.csv")
        env.update({"GSDEM_CATALYST_CSV": plugin_csv, "GSDEM_CATALYST_EVERY": "250"})
        p = subprocess.run(mpirun + command(os.path.join(work, "ranks_plugin"),
                                            [os.path.join(SCRIPTS, "plugin_void_fraction.py")]),
                           env=env, capture_output=True, text=True)
        check(p.returncode == 0, "plugin_void_fraction.py on 2 ranks: exit %d, %s" % (p.returncode, p.stderr[-500:]))
        plugin_rows = plugin_rows_near_solver(os.path.join(work, "ranks_plugin"), plugin_csv, 250)
        print("ranks: plugin_void_fraction.py's %d rows within 0.01 of the solver's void" % plugin_rows)
    print("ranks: %d in-situ rows equal to history.csv, %d extracts in 2 pieces each with every id once"
          % (rows, len(indexes)))


def case_ranks_render(work):
    """render_layers.py on 2 ranks (GSDEM_MPIRUN) draws what it draws in one process: ParaView
    composites the ranks' polygon spheres by depth. Its last image against the one process's,
    pixel by pixel: they differ only where the round-off between the runs moves a sphere's edge.
    The Point Gaussian spheres (GSDEM_CATALYST_SPHERES=impostors), which ParaView composites region
    by region, are cut along the regions' faces on 2 ranks: their images differ many times more."""
    mpirun = os.environ["GSDEM_MPIRUN"].split() + ["-np", "2"]
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "PMI_"))}
    env.update({"GSDEM_CATALYST_EVERY": "1000000", "GSDEM_CATALYST_SIZE": "400 500", "OMP_NUM_THREADS": "1"})
    script = [os.path.join(SCRIPTS, "render_layers.py")]

    def last_image(out, launcher, spheres):
        e = dict(env, GSDEM_CATALYST_SPHERES=spheres)
        p = subprocess.run(launcher + command(out, script), env=e, capture_output=True, text=True)
        check(p.returncode == 0, "%s on %s: exit %d, %s" % (spheres, out, p.returncode, p.stderr[-800:]))
        files = sorted(glob.glob(os.path.join(out, "catalyst", "layers_*.png")))
        check(files, "%s: no image" % out)
        from paraview.vtk.vtkIOImage import vtkPNGReader
        r = vtkPNGReader()
        r.SetFileName(files[-1])
        r.Update()
        s = r.GetOutput().GetPointData().GetScalars()
        return [s.GetTuple(k)[:3] for k in range(s.GetNumberOfTuples())]

    def differing(a, b):
        """Pixels of the bed's side (the legend is on the right) that differ, but for the black
        lines of the flask's edges, which fall a pixel apart between the two (not the spheres)."""
        return sum(1 for k in range(len(a)) if k % 400 < 280 and max(a[k]) >= 60 and max(b[k]) >= 60
                   and max(abs(u - v) for u, v in zip(a[k], b[k])) > 40)

    counts = {}
    for spheres in ("glyphs", "impostors"):
        one = last_image(os.path.join(work, "render_one_" + spheres), [], spheres)
        two = last_image(os.path.join(work, "render_two_" + spheres), mpirun, spheres)
        counts[spheres] = differing(one, two)
    print("ranks_render: pixels differing between 1 process and 2 ranks: glyphs %(glyphs)d, impostors %(impostors)d"
          % counts)
    check(counts["glyphs"] < 100, "the glyphs' image on 2 ranks differs from one process's in %d pixels" % counts["glyphs"])
    check(counts["impostors"] > 5 * max(counts["glyphs"], 20),
          "the impostors' seam is not seen (%d pixels): the comparison would miss one" % counts["impostors"])


def case_render(work):
    out = os.path.join(work, "render")
    run(out, [os.path.join(SCRIPTS, "render_layers.py")],
        env={"GSDEM_CATALYST_EVERY": "50", "GSDEM_CATALYST_SIZE": "400 500"})
    steps = steps_of(out)
    with open(os.path.join(out, "run.json")) as f:
        fill_steps = json.load(f)["phases"][0]["steps"]
    files = sorted(glob.glob(os.path.join(out, "catalyst", "layers_*.png")))
    check(len(files) == steps // 50 + 1 and len(files) > 3, "%d PNGs for %d steps" % (len(files), steps))
    from paraview.vtk.vtkIOImage import vtkPNGReader
    frames = set()
    for f in files:
        r = vtkPNGReader()
        r.SetFileName(f)
        r.Update()
        img = r.GetOutput()
        dims = img.GetDimensions()
        check(dims[0] == 400 and dims[1] == 500, "%s: size %s" % (f, dims))
        scalars = img.GetPointData().GetScalars()
        colours = set()  # of the bed's side of the image (the legend is on the right)
        for i in range(0, scalars.GetNumberOfTuples(), 7):
            if i % dims[0] < 0.7 * dims[0]:
                colours.add(tuple(int(v) for v in scalars.GetTuple(i)[:3]))
        check(len(colours) > 50, "%s: only %d colours" % (f, len(colours)))
        # After the fill the layer colours are there (bottom blue ... top red, shaded); during
        # the fill (layer -1) the sand colour.
        blue = [c for c in colours if c[2] > c[0] + 60 and c[2] > c[1]]
        red = [c for c in colours if c[0] > c[1] + 100 and c[0] > c[2] + 100]
        sand = [c for c in colours if c[0] > c[1] > c[2] + 30 and c[0] < c[2] + 110]
        step = int(re.search(r"layers_(\d+)\.png", f).group(1))
        if step > fill_steps:
            check(blue and red, "%s: layer colours missing" % f)
        else:
            check(sand and not blue, "%s: fill colour missing" % f)
        black = [c for c in colours if max(c) < 60]
        check(black, "%s: the flask's and plate's edges (black) missing" % f)
        # Framed once: the flask's side walls (dark vertical lines over a third of the height or
        # more) in the same columns in every image, below the caption's strip at the top, where
        # the caption is.
        def dark(i, j):
            return max(scalars.GetTuple(j * dims[0] + i)[:3]) < 60
        strip = int(0.84 * dims[1])  # rows from the bottom: the caption's strip above this
        walls = tuple(i for i in range(dims[0]) if sum(dark(i, j) for j in range(0, strip, 2)) > strip / 6)
        check(walls, "%s: no flask side walls" % f)
        frames.add(walls)
        def line_top(i):  # the top row of the column's longest run of dark pixels: the wall's line
            best, top, run = 0, 0, 0
            for j in range(dims[1]):
                run = run + 1 if dark(i, j) else 0
                if run > best:
                    best, top = run, j
            return top
        wall_top = max(line_top(i) for i in walls)
        check(wall_top < strip, "%s: the flask reaches row %d of the caption's strip (from %d)" % (f, wall_top, strip))
        check(any(dark(i, j) for j in range(strip, dims[1]) for i in range(0, dims[0] // 2)),
              "%s: no caption above the flask" % f)
    check(len(frames) == 1, "the flask's walls move between the images: columns %s" % sorted(frames))
    print("render: %d PNGs of 400 x 500, framed once, the caption above the flask" % len(files))


def case_same_as_vtp(work):
    """The data Catalyst receives at a step equals what the VTP writer writes at that step."""
    out = os.path.join(work, "same")
    run(out, [os.path.join(SCRIPTS, "extract_vtp.py")],
        ["--set", "phases.0.max_time_s=0.0006", "--set", "phases.0.min_time_s=0.0006",
         "--set", "phases.1.max_time_s=0.0004", "--set", "output.every_s=0.0001",
         "--set", "output.catalyst_every_steps=1"],  # asked at every step, not every 10th
        env={"GSDEM_CATALYST_EVERY": "1"})
    snapshots = sorted(glob.glob(os.path.join(out, "particles", "particles_*.vtp")))
    check(len(snapshots) >= 5, "only %d snapshots" % len(snapshots))
    compared = 0
    layered = False  # a snapshot with the fill's layers seen
    for f in snapshots:
        d = read_vtk(f)
        step = int(field(d, "step"))
        ex = os.path.join(out, "catalyst", "particles_%06d.vtp" % step)
        check(os.path.exists(ex), "no extract for step %d" % step)
        e = read_vtk(ex)
        check(e.GetNumberOfPoints() == d.GetNumberOfPoints(), "step %d: point counts" % step)
        check(points(d) == points(e), "step %d: points differ" % step)
        pda = d.GetPointData()
        for k in range(pda.GetNumberOfArrays()):
            name = pda.GetArrayName(k)
            if name == "layer" and not layered and min(array(d, name))[0] >= 0:
                # The settled fill's snapshot is written once its step is done and the layers
                # are fixed; Catalyst saw that step before, with layer -1 still.
                layered = True
                check(set(array(e, name)) == {(-1.0,)}, "step %d: Catalyst saw layers before the fill ended" % step)
                continue
            check(array(d, name) == array(e, name), "step %d: array %s differs" % (step, name))
        for name in ("TimeValue", "plate_z_m", "plate_pressure_Pa", "void_fraction"):
            check(field(d, name) == field(e, name), "step %d: field %s differs" % (step, name))
        check(cells(d) == cells(e), "step %d: vertex cells differ" % step)
        # The walls too: points, polygons, the `wall` cell array and the pressures.
        w = read_vtk(f.replace("particles", "walls"))
        x = read_vtk(os.path.join(out, "catalyst", "walls_%06d.vtp" % step))
        check(points(w) == points(x) and cells(w) == cells(x), "step %d: walls differ" % step)
        check(tuples(w.GetCellData().GetArray("wall")) == tuples(x.GetCellData().GetArray("wall")),
              "step %d: walls' cell data differ" % step)
        for name in ("plate_z_m", "side_pressure_Pa", "bottom_pressure_Pa"):
            check(field(w, name) == field(x, name), "step %d: walls' field %s differs" % (step, name))
        check(x.GetFieldData().GetAbstractArray("phase").GetValue(0) ==
              w.GetFieldData().GetAbstractArray("phase").GetValue(0), "step %d: phase differs" % step)
        compared += 1
    print("same_as_vtp: %d steps identical (points, vertices, %d point arrays, fields; walls)" %
          (compared, d.GetPointData().GetNumberOfArrays()))


def case_write_vtp(work):
    """extract_vtp.py's writer on data of every kind the channels could hold: the file VTK's
    reader reads back equals the data, and equals what vtkXMLPolyDataWriter writes."""
    import runpy
    from paraview.vtk.vtkCommonCore import (vtkBitArray, vtkDoubleArray, vtkFloatArray,
                                            vtkIntArray, vtkPoints, vtkStringArray,
                                            vtkTypeInt64Array, vtkUnsignedCharArray)
    from paraview.vtk.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from paraview.vtk.vtkIOXML import vtkXMLPolyDataWriter
    write_vtp = runpy.run_path(os.path.join(SCRIPTS, "extract_vtp.py"))["write_vtp"]

    def filled(array, name, components, values):
        array.SetName(name)
        array.SetNumberOfComponents(components)
        for v in values:
            array.InsertNextValue(v)
        return array

    d = vtkPolyData()
    pts = vtkPoints()  # float32 points
    for k in range(7):
        pts.InsertNextPoint(0.5 * k, -k, 1e-3 * k * k)
    d.SetPoints(pts)
    for kind, members in (("Verts", [[0], [6]]), ("Lines", [[1, 2, 3]]),
                          ("Polys", [[0, 1, 4], [2, 3, 5, 6]])):
        c = vtkCellArray()
        for cell in members:
            c.InsertNextCell(len(cell), cell)
        getattr(d, "Set" + kind)(c)
    pd, cd, fd = d.GetPointData(), d.GetCellData(), d.GetFieldData()
    pd.AddArray(filled(vtkDoubleArray(), "velocity", 3, [0.1 * k for k in range(21)]))
    pd.AddArray(filled(vtkFloatArray(), "radius", 1, [1.5 * k for k in range(7)]))
    pd.AddArray(filled(vtkTypeInt64Array(), "id", 1, [2 ** 40 + k for k in range(7)]))
    pd.AddArray(filled(vtkUnsignedCharArray(), "rgb", 3, range(21)))
    cd.AddArray(filled(vtkIntArray(), "wall", 1, [-3, 0, 1, 2, 7]))
    fd.AddArray(filled(vtkDoubleArray(), "plate_z_m", 1, [0.0842]))
    fd.AddArray(filled(vtkStringArray(), "phase", 1, ["squeeze", "é hold"]))
    mine, vtks = os.path.join(work, "write_vtp.vtp"), os.path.join(work, "write_vtp_vtk.vtp")
    write_vtp(mine, d)
    w = vtkXMLPolyDataWriter()
    w.SetFileName(vtks)
    w.SetInputData(d)
    w.Write()
    a, b = read_vtk(mine), read_vtk(vtks)
    check(points(a) == points(d) == points(b), "points %s" % points(a))
    check(cells(a) == cells(d) == cells(b), "cells %s" % cells(a))
    for get in ("GetPointData", "GetCellData", "GetFieldData"):
        x, y, z = getattr(a, get)(), getattr(d, get)(), getattr(b, get)()
        check(x.GetNumberOfArrays() == y.GetNumberOfArrays(), "%s: %d arrays" % (get, x.GetNumberOfArrays()))
        for k in range(y.GetNumberOfArrays()):
            name = y.GetAbstractArray(k).GetName()
            u, v, t = x.GetAbstractArray(name), y.GetAbstractArray(name), z.GetAbstractArray(name)
            check(u is not None and u.GetDataType() == v.GetDataType(), "%s: type of %s" % (get, name))
            if v.IsA("vtkStringArray"):
                got = [u.GetValue(i) for i in range(u.GetNumberOfValues())]
                check(got == [v.GetValue(i) for i in range(v.GetNumberOfValues())]
                      == [t.GetValue(i) for i in range(t.GetNumberOfValues())], "%s: %s" % (name, got))
            else:
                check(tuples(u) == tuples(v) == tuples(t), "%s: %s %s" % (name, tuples(u), tuples(v)))
    pd.AddArray(filled(vtkBitArray(), "flags", 1, [1, 0, 1, 1, 0, 0, 1]))
    try:
        write_vtp(mine, d)
        fail("a bit array was written")
    except TypeError as e:
        check("vtkBitArray flags" in str(e), str(e))
    print("write_vtp: points, 3 kinds of cells, 6 array types, strings: as VTK's writer")


def case_script_error(work):
    out = os.path.join(work, "error")
    p = run(out, [os.path.join(TEST_SCRIPTS, "raises.py")], expect_ok=False)
    check(p.returncode == 2, "a failing script must stop the run with exit code 2, got %d" % p.returncode)
    check("deliberate failure at step 50" in p.stderr, "the script's message is not reported")
    text = open(os.path.join(out, "run.json")).read()
    check('"failed"' in text and "deliberate failure" in text, "run.json does not record the failure")
    # The outputs written so far are closed cleanly: the collection reads, its files exist.
    pvd = open(os.path.join(out, "particles.pvd")).read()
    check(pvd.rstrip().endswith("</VTKFile>"), "particles.pvd not closed")
    for name in re.findall(r'file="([^"]+)"', pvd):
        check(read_vtk(os.path.join(out, name)).GetNumberOfPoints() == N_PARTICLES, name)
    check(len(open(os.path.join(out, "history.csv")).readlines()) > 1, "history.csv empty")
    print("script_error: exit %d, message reported, run.json failed, outputs readable" % p.returncode)


def case_load_error(work, script, words):
    out = os.path.join(work, os.path.basename(script))
    p = run(out, [os.path.join(TEST_SCRIPTS, script)], expect_ok=False)
    check(p.returncode == 2, "a script that cannot load must fail the run with exit code 2, got %d" % p.returncode)
    for w in words:
        check(w in p.stderr, "%r not in the error" % w)
    print("%s: exit %d with %s" % (script, p.returncode, words))


def case_asks_nothing(work):
    out = os.path.join(work, "nothing")
    p = run(out, [os.path.join(TEST_SCRIPTS, "asks_nothing.py")])
    check(p.stdout.count("asks_nothing: executed") == 1 and "at step 0" in p.stdout,
          "the script must run at step 0 only")
    print("asks_nothing: executed once (step 0)")


def case_live_no_gui(work):
    """The Live script with no GUI listening (port 1 refuses): the run goes on and completes."""
    out = os.path.join(work, "live")
    run(out, [os.path.join(SCRIPTS, "live.py")],
        env={"GSDEM_CATALYST_LIVE_URL": "localhost:1", "GSDEM_CATALYST_EVERY": "500"})
    with open(os.path.join(out, "run.json")) as f:
        summary = json.load(f)
    # All three phases to their max_time_s (0.004 + 0.002 + 0.0002 s).
    check(summary["status"] == "finished" and abs(summary["simulated_time_s"] - 0.0062) < 1e-4,
          "the run did not complete")
    print("live_no_gui: run completed with no GUI attached")


def case_live(work):
    """Catalyst Live against a client: this pvpython attaches to the run the way the ParaView GUI
    does (paraview.live), takes the `particles` channel at every Live update, pauses the run for
    two seconds and lets it go on."""
    import socket
    import time
    from paraview import live, servermanager
    from paraview.simple import FindSource
    every = 50  # steps between Live updates
    with socket.socket() as s:  # a free port
        s.bind(("localhost", 0))
        port = s.getsockname()[1]
    updates = []  # (points, point arrays, TimeValue) of each update
    events = []

    def on_created(link, event):
        events.append("connected")
        live.ExtractCatalystData(link, "particles")

    def on_update(link, event):
        source = FindSource("particles")
        if source is None:
            return
        source.UpdatePipeline()
        d = source.GetClientSideObject().GetOutputDataObject(0)
        updates.append((d.GetNumberOfPoints(), d.GetPointData().GetNumberOfArrays(),
                        d.GetFieldData().GetArray("TimeValue").GetValue(0)))

    link = live.ConnectToCatalyst("localhost", port)
    link.AddObserver("ConnectionCreatedEvent", on_created)
    link.AddObserver("UpdateEvent", on_update)
    link.AddObserver("ConnectionClosedEvent", lambda link, event: events.append("closed"))
    out = os.path.join(work, "live_gui")
    # the short run with a squeeze ten times longer: ~130 updates, the pause lands long before the end
    cmd = command(out, [os.path.join(SCRIPTS, "live.py")], ["--set", "phases.1.max_time_s=0.02"])
    sim = subprocess.Popen(cmd, env=dict(os.environ, GSDEM_CATALYST_LIVE_URL="localhost:%d" % port,
                                         GSDEM_CATALYST_EVERY=str(every)))

    network = servermanager.vtkProcessModule.GetProcessModule().GetNetworkAccessManager()

    def serve(seconds, until=lambda: False):  # the client's event loop, one event at a time
        end = time.time() + seconds
        while time.time() < end and sim.poll() is None and not until():
            network.ProcessEvents(10)  # (ms)

    def times():
        return sorted({t for _, _, t in updates})

    serve(120, lambda: len(updates) >= 2)
    check(len(updates) >= 2, "%d Live updates before the run ended (%s)" % (len(updates), events))
    live.PauseCatalyst(link)  # the run stops at one of its next updates
    before = times()
    serve(2.0)
    check(sim.poll() is None, "the run ended while it was paused (%d updates, the last at t = %g s)"
          % (len(times()), times()[-1]))
    # (an update or two may still come: the ones under way when the pause arrived)
    moved = [t for t in times() if t not in before]
    check(len(moved) <= 2, "the run went on while paused: updates at %s" % moved)
    live.PauseCatalyst(link, False)
    serve(120)
    for _ in range(20):
        live.ProcessServerNotifications()
    check(sim.wait(60) == 0, "gsdem exited with %d" % sim.returncode)
    check(events[:1] == ["connected"] and "closed" in events, "events %s" % events)
    check(all(n == N_PARTICLES and arrays == 10 for n, arrays, _ in updates), "updates %s" % updates)
    steps = steps_of(out)
    # one update every `every` steps from step 0 (the first may come before the client asked)
    check(steps // every <= len(times()) <= steps // every + 1,
          "%d update times, %d steps" % (len(times()), steps))
    print("live: %d updates of %d particles at %d times; paused for 2 s after t = %.6f s" %
          (len(updates), N_PARTICLES, len(times()), before[-1]))


def case_plugin(work):
    """The GreenSand plugin's filters in a Catalyst script (GSDEM_PLUGIN = GreenSand.so)."""
    out = os.path.join(work, "plugin")
    csv_path = os.path.join(out, "plugin.csv")
    run(out, [os.path.join(SCRIPTS, "plugin_void_fraction.py")],
        env={"GSDEM_CATALYST_EVERY": "250", "GSDEM_CATALYST_CSV": csv_path})
    print("plugin: %d rows, void fraction within 0.01 of the solver's" % plugin_rows_near_solver(out, csv_path, 250))


def plugin_rows_near_solver(out, csv_path, every):
    """plugin_void_fraction.py's rows: one every `every` steps, the plugin's void fraction within
    0.01 of the solver's; how many."""
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == steps_of(out) // every + 1, "%d rows" % len(rows))
    for row in rows:
        a, b = float(row["plugin_void_fraction"]), float(row["solver_void_fraction"])
        # Same spheres, same flask; the plugin's region ends at the bed top or the plate,
        # whichever is lower, the solver's at the plate during the squeeze.
        check(abs(a - b) < 0.01, "step %s: plugin %r, solver %r" % (row["step"], a, b))
        check(float(row["plugin_mean_coordination"]) > 0 or float(row["time_s"]) < 0.05, "coordination")
    return len(rows)


def case_cadence(work):
    """output.catalyst_every_steps: the scripts are asked on every N-th step only; the default is 10."""
    for every, extra in ((None, []), (70, ["--set", "output.catalyst_every_steps=70"])):
        out = os.path.join(work, "cadence_%s" % every)
        csv_path = os.path.join(out, "insitu.csv")
        p = run(out, [os.path.join(SCRIPTS, "history_csv.py")], extra,
                env={"GSDEM_CATALYST_EVERY": "1", "GSDEM_CATALYST_CSV": csv_path})  # the script wants every step
        check("GSDEM_CATALYST_EVERY=1 is not a multiple of output.catalyst_every_steps" in p.stderr,
              "no warning that the script sees fewer steps than it asks for")
        with open(csv_path) as f:
            got = [int(r["step"]) for r in csv.DictReader(f)]
        n = every or 10
        want = list(range(0, steps_of(out) + 1, n))
        check(got == want, "every %d: rows at steps %s..., expected %s..." % (n, got[:5], want[:5]))
    print("cadence: rows every 10 steps by default, every 70 when asked, with a warning")


def case_fields(work):
    """A script that names the fields it wants gets those point arrays only."""
    out = os.path.join(work, "fields")
    p = run(out, [os.path.join(TEST_SCRIPTS, "fields.py")])
    lines = [l for l in p.stdout.splitlines() if l.startswith("fields at step")]
    steps = steps_of(out)
    check(len(lines) == steps // 500 + 1, "%d executions" % len(lines))
    for l in lines[1:]:  # step 0 is the V2 pipeline's first call: it asks for everything
        check(l.endswith(": radius points %d" % N_PARTICLES), l)
    print("fields: %d executions, the particles with `radius` only after step 0" % len(lines))


def main():
    case, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    if case == "syntax_error":
        case_load_error(work, "syntax_error.py", ["syntax_error.py", "SyntaxError"])
    elif case == "import_error":
        case_load_error(work, "import_error.py", ["gsdem_no_such_module"])
    else:
        globals()["case_" + case](work)
    print("PASS")


if __name__ == "__main__":
    main()
