"""Render the mold's hardness around a pattern from a gsdem run with the GreenSand plugin: the
pattern's face coloured by the solid fraction of the sand in a layer next to it (left; Mold
Hardness filter), and a cut through the mold at y = 0 coloured by the solid fraction of voxels
(right; Void Fraction filter), at the run's last output (or --time-index).

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \\
    pvpython pipelines/mold_hardness.py RUN/run.json docs/images/pattern_step_hardness.png \\
        [--plugin build/lib/paraview-5.11/plugins/GreenSand/GreenSand.so] [--layer-mm 5] \\
        [--average-mm 5] [--voxel-mm 4] [--time-index -1] [--size 1400 600] [--csv OUT.csv]

Each cell's value is averaged over the cells within --average-mm facing the same way (what a
hardness tester's footprint reads; 0: each 2.5 mm cell alone, one grain more or less). --csv
writes the pattern's cells (centre x, y, z in m, normal z, area, solid fraction, pressure) for a
closer look. Prints the mean solid fraction over the pattern's faces in the sand (not its base on
the bottom plate), and where it is softest.
"""
import argparse
import json
import os
import sys

from paraview.simple import *

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from render_layers import load_plugin, white_view  # noqa: E402  (the same plugin lookup and view)


def hardness_table(hardness):
    """The pattern's cells as rows: centre x, y, z, normal z, area, solid fraction, pressure."""
    from paraview import servermanager
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy as np
    poly = servermanager.Fetch(hardness)
    cd = poly.GetCellData()
    wall = vtk_to_numpy(cd.GetArray("wall"))
    solid = vtk_to_numpy(cd.GetArray("solid_fraction"))
    pressure = vtk_to_numpy(cd.GetArray("pressure_Pa"))
    pts = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
    polys = poly.GetPolys()  # the walls' cells are all polygons
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    ids = vtk_to_numpy(polys.GetConnectivityArray())
    rows = []
    for c in np.nonzero(wall == 3)[0]:
        corner = pts[ids[offsets[c]:offsets[c + 1]]]
        normal = np.cross(corner[1] - corner[0], corner[2] - corner[0])
        area = 0.5 * np.linalg.norm(normal)
        rows.append((*corner.mean(axis=0), normal[2] / (2 * area), area, solid[c], pressure[c]))
    return np.array(rows)


def render(path, out, layer_mm=5.0, average_mm=5.0, voxel_mm=4.0, time_index=-1, size=(1400, 600), csv=None):
    import tempfile
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
    import numpy as np

    import paraview.simple
    paraview.simple._DisableFirstRenderCameraReset()
    with open(path) as f:
        run = json.load(f)
    flask = run.get("flask", {})
    if flask.get("shape") != "box":
        sys.exit("mold_hardness: the run's flask is not a box with a pattern (run.json flask.shape)")
    width, depth = flask["width_m"], flask["depth_m"]
    src = OpenDataFile(path)
    src.UpdatePipelineInformation()
    times = list(src.TimestepValues) or [0.0]
    t = times[time_index]
    at = ForceTime(Input=src, ForcedTime=t, IgnorePipelineTime=1)  # the particles (reader output 0)
    walls = ForceTime(Input=OutputPort(src, 1), ForcedTime=t, IgnorePipelineTime=1)
    hardness = MoldHardness(Input=at, Surface=walls, LayerThickness=layer_mm * 1e-3, Wall=3,
                            AveragingRadius=average_mm * 1e-3)
    hardness.UpdatePipeline(t)
    cells = hardness_table(hardness)
    if len(cells) == 0:
        sys.exit("mold_hardness: the run has no pattern (no walls cells with wall = 3)")
    if csv:
        np.savetxt(csv, cells, delimiter=",", header="x_m,y_m,z_m,normal_z,area_m2,solid_fraction,pressure_Pa", comments="")
    # Not the base, which stands on the bottom plate, nor a face with no sand by it (NaN).
    faces = cells[(cells[:, 3] > -0.5) & ~np.isnan(cells[:, 5])]
    mean = float(np.sum(faces[:, 5] * faces[:, 4]) / np.sum(faces[:, 4]))
    soft = faces[np.argmin(faces[:, 5])]

    plate_m = float(run.get("final", {}).get("plate_z_m", 0.0)) or 0.06
    # Voxels over the box up to the plate, about voxel_mm on a side.
    div = [max(1, round(width / (voxel_mm * 1e-3))), max(1, round(depth / (voxel_mm * 1e-3))),
           max(1, round(plate_m / (voxel_mm * 1e-3)))]
    vf = VoidFraction(Input=at, Walls=walls, Divisions=div, ComputeProfile=0)
    vf.UpdatePipeline(t)
    # The voxels with sand in them: those inside the pattern (no sand at all) left out, not drawn
    # as the softest colour.
    sand = Threshold(Input=OutputPort(vf, 1), Scalars=["CELLS", "solid_fraction"], LowerThreshold=1e-9,
                     UpperThreshold=1.0)
    cut = Slice(Input=sand)
    cut.SliceType = "Plane"
    cut.SliceType.Origin = [0, 0, 0]
    cut.SliceType.Normal = [0, 1, 0]
    section = Slice(Input=walls)  # the pattern's and the flask's outline in the cut
    section.SliceType = "Plane"
    section.SliceType.Origin = [0, -1e-3 * 0.01, 0]
    section.SliceType.Normal = [0, 1, 0]

    lut = GetColorTransferFunction("solid_fraction")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(0.3, 0.8)
    tmp = tempfile.mkdtemp(prefix="mold_hardness-")
    panel = (size[0] // 2, size[1] - 80)

    # Left: the pattern's face, from above and in front.
    view = white_view(panel)
    pattern = Threshold(Input=hardness, Scalars=["CELLS", "wall"], LowerThreshold=2.5, UpperThreshold=3.5)
    d = Show(pattern, view)
    ColorBy(d, ("CELLS", "solid_fraction"))
    d.LookupTable = lut
    # The flask's bottom from the walls (Mold Hardness hides the cells it did not measure).
    floor = Show(Threshold(Input=walls, Scalars=["CELLS", "wall"], LowerThreshold=-0.5, UpperThreshold=0.5), view)
    floor.ColorArrayName = ["POINTS", ""]  # one colour
    floor.AmbientColor = floor.DiffuseColor = [0.85, 0.85, 0.85]
    view.CameraFocalPoint = [0, 0, 0.01]
    view.CameraPosition = [0.05, -0.16, 0.12]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    lut.RescaleTransferFunction(0.3, 0.8)  # after ColorBy, which fits the range to the data
    bar = GetScalarBar(lut, view)
    bar.Title = "solid fraction"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    # One number format for the ticks and the range's ends (ParaView's defaults mix 8.0e-01 and 0.7).
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = bar.RangeLabelFormat = "%-#.2f"
    bar.Visibility = 1
    Render(view)
    left = os.path.join(tmp, "face.png")
    SaveScreenshot(left, view, ImageResolution=list(panel))
    Delete(view)

    # Right: the cut at y = 0, seen along +y.
    view = white_view(panel)
    d = Show(cut, view)
    ColorBy(d, ("CELLS", "solid_fraction"))
    d.LookupTable = lut
    lines = Show(section, view)
    lines.ColorArrayName = ["POINTS", ""]
    lines.AmbientColor = lines.DiffuseColor = [0, 0, 0]
    lines.LineWidth = 2.0
    view.CameraFocalPoint = [0, 0, plate_m / 2]
    view.CameraPosition = [0, -1.0, plate_m / 2]
    view.CameraViewUp = [0, 0, 1]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.55 * max(plate_m, width * panel[1] / panel[0])
    lut.RescaleTransferFunction(0.3, 0.8)
    Render(view)
    right = os.path.join(tmp, "cut.png")
    SaveScreenshot(right, view, ImageResolution=list(panel))
    Delete(view)

    fig, axes = plt.subplots(1, 2, figsize=(size[0] / 100.0, size[1] / 100.0), dpi=100)
    for ax, png, title in ((axes[0], left, "the pattern's face: solid fraction of the sand within %g mm\n"
                            "(averaged over %g mm)" % (layer_mm, average_mm)),
                           (axes[1], right, "cut at y = 0: solid fraction of %g mm voxels" % voxel_mm)):
        ax.imshow(mpimg.imread(png))
        ax.set_title(title, fontsize=10)
        ax.axis("off")
    name = run.get("scene", {}).get("name", os.path.basename(os.path.dirname(os.path.abspath(path))))
    fig.suptitle("%s at t = %.3g s: mean %.3f on the pattern, softest %.3f at (%.0f, %.0f, %.0f) mm"
                 % (name, t, mean, soft[5], 1e3 * soft[0], 1e3 * soft[1], 1e3 * soft[2]))
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out)
    plt.close(fig)
    print("%s: mean solid fraction %.4f on the pattern (%d cells), softest %.4f at (%.1f, %.1f, %.1f) mm"
          % (out, mean, len(cells), soft[5], 1e3 * soft[0], 1e3 * soft[1], 1e3 * soft[2]))
    return mean, soft


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("input", help="run.json of a gsdem run with a pattern")
    p.add_argument("output", help="PNG to write")
    p.add_argument("--plugin", help="path of GreenSand.so")
    p.add_argument("--layer-mm", type=float, default=5.0, help="layer thickness next to the pattern (mm)")
    p.add_argument("--average-mm", type=float, default=5.0, help="averaging radius over the pattern's cells (mm)")
    p.add_argument("--voxel-mm", type=float, default=4.0, help="voxel size of the cut (mm)")
    p.add_argument("--time-index", type=int, default=-1)
    p.add_argument("--size", type=int, nargs=2, default=(1400, 600))
    p.add_argument("--csv", help="also write the pattern's cells with their solid fraction here")
    a = p.parse_args(argv)
    load_plugin(a.plugin, globals())
    render(a.input, a.output, a.layer_mm, a.average_mm, a.voxel_mm, a.time_index, tuple(a.size), a.csv)


if __name__ == "__main__":
    main()
