"""pvpython test of a run's first look, under Xvfb: a real solver run of examples/tiny-squeeze.yaml
opened and shown with ParaView's defaults only (OpenDataFile, Show, Render). The plugin's looks must
give true-size spheres coloured by the five layer colours, bottom layer low and top layer high in a
side view with z up, and the walls translucent; the compaction output a line chart against MPa.
Usage: pvpython pv_first_look.py PLUGIN WORKDIR GSDEM SCENE (exit 77 without the solver)"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pv_common as pc
from paraview.simple import *
from vtkmodules.vtkIOImage import vtkPNGReader

plugin, work, gsdem, scene = sys.argv[1:5]
if not os.path.exists(gsdem):
    print("no solver at %s: skipped" % gsdem)
    sys.exit(77)
LoadPlugin(plugin, ns=globals())
out = os.path.join(work, "run")
subprocess.run([gsdem, "run", scene, "-o", out, "--overwrite", "--quiet", "--threads", "2"], check=True, timeout=500)

# The layer colours of vtkGreenSandLayers::LayerColour, bottom to top.
LAYERS = [(44, 123, 182), (77, 175, 74), (255, 217, 47), (253, 141, 60), (215, 25, 28)]


def layer_of(r, g, b):
    """The layer whose colour has this pixel's hue (shading scales the colour), or None for
    the white background and the grey walls."""
    if max(r, g, b) - min(r, g, b) < 40:
        return None
    norm = (r * r + g * g + b * b) ** 0.5
    best = max(range(5), key=lambda k: (r * LAYERS[k][0] + g * LAYERS[k][1] + b * LAYERS[k][2])
               / (norm * sum(c * c for c in LAYERS[k]) ** 0.5))
    return best


run = OpenDataFile(os.path.join(out, "run.json"))
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [600, 800]
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
spheres = Show(run)
walls = Show(OutputPort(run, 1))
pc.check(spheres.Representation == "Point Gaussian" and spheres.ScaleByArray == 1
         and spheres.GaussianRadius == 1.0 and spheres.UseScaleFunction == 0, "true-size Point Gaussian spheres")
pc.check(spheres.ColorArrayName[1] == "layer", "coloured by layer")
lut = GetColorTransferFunction("layer")
pc.check(lut.InterpretValuesAsCategories == 1 and lut.Annotations[1] == "layer 4 (top)",
         "categorical layer colours, the top layer first in the legend: %s" % list(lut.Annotations)[:2])
wall_opacity = GetOpacityTransferFunction("wall")
pc.check(GetColorTransferFunction("wall").EnableOpacityMapping == 1 and wall_opacity.Points[1] < 0.5,
         "a see-through flask (opacity %.2f by kind)" % wall_opacity.Points[1])
Render(view)
pc.check(list(view.CameraViewUp) == [0.0, 0.0, 1.0], "a side view with z up: %s" % list(view.CameraViewUp))

def screenshot(name):
    """The view saved as WORKDIR/NAME and read back: its width, height and RGB(A) pixels."""
    png = os.path.join(work, name)
    SaveScreenshot(png, view, ImageResolution=[600, 800])
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    width, height, _ = reader.GetOutput().GetDimensions()
    return width, height, reader.GetOutput().GetPointData().GetScalars()


def tones(pixels, width, height, counted):
    """The distinct RGB colours that `counted` keeps, of every 4th pixel of the image's left half."""
    found = set()
    for j in range(0, height, 4):
        for i in range(0, width // 2, 4):
            rgb = tuple(int(pixels.GetComponent(j * width + i, c)) for c in range(3))
            if counted(rgb):
                found.add(rgb)
    return found


# The first output (the fill's start) is coloured by the layers the elements end the fill in.
w, h, px = screenshot("first_look.png")
rows = {k: [] for k in range(5)}
cols = []
for j in range(0, h, 2):
    for i in range(0, w, 2):
        k = layer_of(*(px.GetComponent(j * w + i, c) for c in range(3)))
        if k is not None:
            rows[k].append(j)
            cols.append(i)
painted = sum(len(v) for v in rows.values())
share = painted / float((w // 2) * (h // 2))
pc.check(share > 0.05, "the spheres cover %.0f %% of the image" % (100 * share))
for k in range(5):
    pc.check(len(rows[k]) > 0.03 * painted, "layer %d's colour drawn (%d samples)" % (k, len(rows[k])))
mean = [sum(rows[k]) / len(rows[k]) for k in range(5)]  # image rows count from the bottom
pc.check(all(a < b for a, b in zip(mean, mean[1:])), "layers in order from the bottom up: %s"
         % ["%.0f" % m for m in mean])
pc.check(max(rows[4]) - min(rows[0]) > 1.5 * (max(cols) - min(cols)),
         "the falling bed seen from the side: taller than wide")

# The walls by kind: the flask see-through, the plate solid steel grey. Alone at the run's end
# (the hold, the plate on the bed) the plate's grey is drawn, dark against the white behind the
# see-through flask; at the fill's end, before the plate, it is not.
pc.check(list(walls.ColorArrayName) == ["CELLS", "wall"], "the walls coloured by kind: %s" % list(walls.ColorArrayName))
Hide(run, view)


def plate_pixels():
    """Pixels of the plate's steel grey: grey (no hue) and dark, where the flask over white is light."""
    w, h, px = screenshot("walls.png")
    n = 0
    for k in range(0, w * h, 3):
        rgb = [px.GetComponent(k, c) for c in range(3)]
        n += max(rgb) < 170 and max(rgb) - min(rgb) < 30
    return n / float(w * h / 3)


at_fill_end = plate_pixels()
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = run.TimestepValues[-1]
at_end = plate_pixels()
pc.check(at_end > 0.01 and at_fill_end < 0.002,
         "the plate drawn: %.1f %% of the image at the end, %.2f %% before it" % (100 * at_end, 100 * at_fill_end))
Show(run, view)

# Coordination Number shown with the defaults: its spheres coloured by what it computed, with the
# colour bar on, not by its input's layers. The same view as the first look's but for that: the
# spheres' pixels must change colour. At the end of the run, where the coordination varies.
Render(view)
before = screenshot("first_look_end.png")[2]
Hide(run, view)
coordination = CoordinationNumber(Input=run)
shown = Show(coordination, view)
pc.check(shown.Representation == "Point Gaussian" and shown.ColorArrayName[1] == "coordination",
         "Coordination Number coloured by coordination: %s" % list(shown.ColorArrayName))
coordination_lut = GetColorTransferFunction("coordination")
bar = GetScalarBar(coordination_lut, view)
pc.check(bar.Visibility == 1, "the coordination colour bar shown")
pc.check(bar.AutomaticLabelFormat == 0 and bar.LabelFormat == bar.RangeLabelFormat == "%-#.1f",
         "one number format on its ticks and ends: %s, %s" % (bar.LabelFormat, bar.RangeLabelFormat))
data_range = coordination.PointData["coordination"].GetRange()
lut_range = (coordination_lut.RGBPoints[0], coordination_lut.RGBPoints[-4])
pc.check(data_range[1] > data_range[0] and lut_range == tuple(data_range),
         "the colour map over coordination's range %s: %s" % (data_range, lut_range))
Render(view)
now = screenshot("first_look_coordination.png")[2]
spheres_px = changed = 0
for j in range(0, h, 2):
    for i in range(0, w // 2, 2):  # the bed's side (the colour bar is on the right)
        k = j * w + i
        if layer_of(*(before.GetComponent(k, c) for c in range(3))) is None:
            continue  # background or walls in the first look
        spheres_px += 1
        changed += max(abs(now.GetComponent(k, c) - before.GetComponent(k, c)) for c in range(3)) > 60
pc.check(spheres_px > 100 and changed > 0.3 * spheres_px,
         "the coordination picture differs from the layers': %d of %d sphere pixels" % (changed, spheres_px))
Hide(coordination, view)

# Void Fraction shown with the defaults: its voxels as the cut through the flask's axis, coloured
# by the void fraction with its colour bar, seen from the side; its tables in a spreadsheet.
void = VoidFraction(Input=run)
voxels = Show(OutputPort(void, 1), view)
pc.check(voxels.Representation == "Slice" and voxels.SliceMode == "XZ Plane",
         "the voxels as the cut through the axis: %s, %s" % (voxels.Representation, voxels.SliceMode))
pc.check(list(voxels.ColorArrayName) == ["CELLS", "void_fraction"], "coloured by void_fraction: %s" % list(voxels.ColorArrayName))
pc.check(GetScalarBar(GetColorTransferFunction("void_fraction"), view).Visibility == 1, "the void fraction colour bar shown")
Render(view)
cut_tones = tones(screenshot("first_look_voxels.png")[2], w, h, lambda rgb: rgb != (255, 255, 255))
pc.check(len(cut_tones) > 10, "the cut is drawn in the colour map's tones, not as an outline: %d colours" % len(cut_tones))
Hide(OutputPort(void, 1), view)
sheet = CreateView("SpreadSheetView")
table = Show(void, sheet)
pc.check(table is not None, "the void fraction's table shown in a spreadsheet")
Delete(sheet)

# Layer Colouring with the defaults: referenced to the first output at or after the end of the
# fill (the run reader says when), so its layers are the solver's own (five equal-count layers of
# the settled bed, by id).
import json
from paraview import servermanager as sm
from vtkmodules.util.numpy_support import vtk_to_numpy
with open(os.path.join(out, "run.json")) as f:
    fill_end = json.load(f)["phases"][0]["end_s"]
times = list(run.TimestepValues)
expected = min(t for t in times if t >= fill_end - 1e-12)
layering = LayerColouring(Input=run)
layering.UpdatePipeline(times[-1])
coloured = sm.Fetch(layering)
reference = coloured.GetFieldData().GetArray("layer_reference_time").GetValue(0)
pc.check(abs(reference - expected) < 1e-12, "the layers' reference at the fill's end, t = %.6f s: %.6f" % (expected, reference))
solver_layer = sm.Fetch(run)
ids = vtk_to_numpy(coloured.GetPointData().GetArray("id"))
mine = dict(zip(ids, vtk_to_numpy(coloured.GetPointData().GetArray("layer"))))
theirs = dict(zip(vtk_to_numpy(solver_layer.GetPointData().GetArray("id")),
                  vtk_to_numpy(solver_layer.GetPointData().GetArray("layer"))))
same = sum(1 for i in ids if mine[i] == theirs[i])
pc.check(same == len(ids), "Layer Colouring's layers are the solver's: %d of %d" % (same, len(ids)))

# The compaction output: a line chart of void fraction against plate pressure in MPa.
chart = CreateView("XYChartView")
curve = Show(OutputPort(run, 3), chart)
pc.check(curve.UseIndexForXAxis == 0 and curve.XArrayName == "plate_pressure_MPa",
         "compaction chart against plate_pressure_MPa")
pc.check(list(curve.SeriesVisibility) == ["void_fraction"], "the void fraction series only: %s"
         % list(curve.SeriesVisibility))
pc.check(chart.BottomAxisTitle == "plate pressure (MPa)" and chart.LeftAxisTitle == "void fraction",
         "the chart's axes titled: %r, %r" % (chart.BottomAxisTitle, chart.LeftAxisTitle))

# Mold Hardness shown with the defaults (here on the flask's walls: the run has no pattern): the
# surface coloured by its solid fraction, with its bar in one format.
SetActiveView(view)
hardness = MoldHardness(Input=run)
surface = Show(hardness, view)
pc.check(list(surface.ColorArrayName) == ["CELLS", "solid_fraction"],
         "Mold Hardness coloured by solid_fraction: %s" % list(surface.ColorArrayName))
bar = GetScalarBar(GetColorTransferFunction("solid_fraction"), view)
pc.check(bar.Visibility == 1 and bar.AutomaticLabelFormat == 0 and bar.LabelFormat == bar.RangeLabelFormat == "%-#.2f",
         "its colour bar, one format: %s, %s" % (bar.LabelFormat, bar.RangeLabelFormat))
# Its picture: the walls painted in the colour map's tones, where the walls alone are grey.
for shown_before in GetSources().values():
    if shown_before is not hardness:
        Hide(shown_before, view)
Render(view)
# Coloured, not the white background or a grey.
wall_tones = tones(screenshot("first_look_hardness.png")[2], w, h, lambda rgb: max(rgb) - min(rgb) > 40)
pc.check(len(wall_tones) > 10, "the walls painted by their hardness: %d colours" % len(wall_tones))
print("first look checks passed")
