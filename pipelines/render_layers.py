"""Render the layer colouring of a gsdem run (or a LIGGGHTS dump) with the GreenSand plugin:
the bed at the reference step (left) and at a later step (right), each particle coloured by
the layer it was in at the reference, as the paper's Fig. 8.

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython pipelines/render_layers.py RUN/run.json docs/images/layers.png \
        [--plugin build/lib/paraview-5.11/plugins/GreenSand/GreenSand.so] \
        [--reference-index N] [--time-index -1] [--layers 5] [--size 1200 900]

The reference step defaults to the first output after the fill phase of history.csv (the
paper's layers are those of the filled flask), or the first step of a dump.

Without --plugin, the GreenSand proxies must already be loaded (PV_PLUGIN_PATH and
LoadDistributedPlugin) or the plugin is looked for in the build tree next to this script.
"""
import argparse
import os
import sys

from paraview.simple import *

HERE = os.path.dirname(os.path.abspath(__file__))
# The plugin of the build tree beside the sources, or of an install (PREFIX/share/gsdem/pipelines).
DEFAULT_PLUGINS = [os.path.join(HERE, *up, "lib", "paraview-5.11", "plugins", "GreenSand", "GreenSand.so")
                   for up in ((os.pardir, "build"), (os.pardir, os.pardir, os.pardir))]
# The plugin's five layer colours (vtkGreenSandLayers::LayerColour), bottom to top.
COLOURS = [(44, 123, 182), (77, 175, 74), (255, 217, 47), (253, 141, 60), (215, 25, 28)]


def load_plugin(path=None, ns=None):
    """Loads the GreenSand plugin, its proxies into `ns` (a module's globals; this one's by default)."""
    ns = globals() if ns is None else ns
    if "LayerColouring" in ns:
        return
    for candidate in [path, os.environ.get("GSDEM_PLUGIN")] + DEFAULT_PLUGINS:
        if candidate and os.path.exists(candidate):
            LoadPlugin(candidate, ns=ns)
            return
    try:
        LoadDistributedPlugin("GreenSand", ns=ns)  # found through PV_PLUGIN_PATH
    except Exception:
        sys.exit("GreenSand plugin not found; pass --plugin PATH")


def layer_name(k, n):
    return "layer %d%s" % (k, " (bottom)" if k == 0 else " (top)" if k == n - 1 else "")


def layer_lut(n):
    lut = GetColorTransferFunction("layer")
    lut.InterpretValuesAsCategories = 1
    annotations, colours = [], []
    for k in reversed(range(n)):  # a legend lists them in this order: the top layer at the top
        annotations += [str(k), layer_name(k, n)]
        colours += [c / 255.0 for c in COLOURS[k % len(COLOURS)]]
    lut.Annotations = annotations
    lut.IndexedColors = colours
    return lut


def white_view(size):
    """A render view of `size` pixels, white, without the orientation axes."""
    view = CreateView("RenderView")
    view.ViewSize = list(size)
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 0
    return view


def spheres(source, view, lut):
    """True-size spheres as Point Gaussian sprites (fast, no glyphs)."""
    d = Show(source, view)
    d.SetRepresentationType("Point Gaussian")
    d.ShaderPreset = "Sphere"
    d.ScaleByArray = 1
    d.SetScaleArray = ["POINTS", "radius"]
    d.UseScaleFunction = 0
    d.GaussianRadius = 1.0
    ColorBy(d, ("POINTS", "layer"))
    d.LookupTable = lut
    return d


def end_of_fill_index(rows, times):
    """Index of the first output at or after the end of the fill phase (history rows, as
    run_history gives them), as the paper's layers are defined; 0 without a fill phase."""
    fill = [float(r["time_s"]) for r in rows if r["phase"] == "fill"]
    if not fill:
        return 0
    # history.csv prints 10 significant digits, the .pvd 12: the fill's last row may read a hair
    # later than the snapshot taken at the same step.
    end = fill[-1] * (1 - 1e-9)
    return next((i for i, t in enumerate(times) if t >= end), len(times) - 1)


def flask_lines(view, radius_m, height_m, plate_z_m, y_m=0.0):
    """The flask's two walls and bottom in the plane y = y_m, and the plate, as black lines."""
    segments = [((-radius_m, y_m, 0), (-radius_m, y_m, height_m)), ((radius_m, y_m, 0), (radius_m, y_m, height_m)),
                ((-radius_m, y_m, 0), (radius_m, y_m, 0))]
    if plate_z_m is not None:
        segments.append(((-radius_m, y_m, plate_z_m), (radius_m, y_m, plate_z_m)))
    for a, b in segments:
        d = Show(Line(Point1=a, Point2=b), view)
        d.AmbientColor = d.DiffuseColor = [0, 0, 0]
        d.LineWidth = 2.0


def run_history(path):
    """history.csv's rows (dicts) beside a run.json, [] for a dump or a run without one."""
    import csv
    history = os.path.join(os.path.dirname(os.path.abspath(path)), "history.csv")
    if not path.endswith(".json") or not os.path.exists(history):
        return []
    with open(history) as f:
        return list(csv.DictReader(f))


def state_of(rows, t, time_is_step=False):
    """(title, plate height m or None) of the run at time t: its phase, plate pressure and void
    fraction from the history row nearest t; only the time for a dump (its step, for a dump
    without times: the LIGGGHTS reader's time_is_step)."""
    if not rows:
        return ("step %d" % round(t) if time_is_step else "t = %.3g s" % t), None
    k = min(range(len(rows)), key=lambda i: abs(float(rows[i]["time_s"]) - t))
    r = rows[k]
    phase, p_MPa = r["phase"], float(r["plate_pressure_Pa"]) / 1e6
    last_of_fill = phase == "fill" and (k + 1 == len(rows) or rows[k + 1]["phase"] != "fill")
    what = ("end of the fill" if last_of_fill else "filling") if phase == "fill" else "%s at %.2f MPa" % (phase, p_MPa)
    return ("%s\nt = %.3g s, void fraction %.3f" % (what, t, float(r["void_fraction"])),
            float(r["plate_z_m"]) if phase != "fill" else None)


def render(path, out, reference_index=None, time_index=-1, layers=5, size=(1200, 900)):
    """Render to `out`; reference_index None = the end of the fill for a gsdem run, else 0.

    ParaView draws each state (true-size spheres, the flask and the plate as lines, a side view
    with z up at a known scale); matplotlib lays the two out on axes in mm, titled with the
    state, under one legend (the top layer at the top)."""
    import json
    import tempfile
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    import paraview.simple
    paraview.simple._DisableFirstRenderCameraReset()  # each panel keeps the camera set below
    src = OpenDataFile(path)
    src.UpdatePipelineInformation()
    times = list(src.TimestepValues) or [0.0]
    is_run = src.GetXMLName() == "GreenSandRunReader"
    rows = run_history(path)
    if reference_index is None:
        reference_index = end_of_fill_index(rows, times)
    particles = LayerColouring(Input=src, NumberOfLayers=layers, ReferenceTimeIndex=reference_index)
    at = [ForceTime(Input=particles, ForcedTime=times[k], IgnorePipelineTime=1) for k in (reference_index, time_index)]
    bounds = []
    for a in at:
        a.UpdatePipeline()
        bounds.append(a.GetDataInformation().GetBounds())
    radius_m = max(max(abs(b[0]), abs(b[1]), abs(b[2]), abs(b[3])) for b in bounds)
    if is_run:
        with open(path) as f:
            radius_m = float(json.load(f).get("flask", {}).get("radius_m", radius_m))
    time_is_step = [a.GetDataInformation().GetFieldDataInformation().GetArrayInformation("time_is_step") is not None
                    for a in at]
    states = [state_of(rows, times[k], step) for k, step in zip((reference_index, time_index), time_is_step)]
    top_m = max([b[5] for b in bounds] + [z for _, z in states if z is not None])
    half_height_m = 0.5 * top_m + 0.004  # the whole bed and the plate, a margin below and above
    lut = layer_lut(layers)

    # Each panel: as wide as the flask and a margin, at the figure's pixel scale.
    fig_w_in, fig_h_in, dpi = size[0] / 100.0, size[1] / 100.0, 100
    panel_h_px = int(0.78 * size[1])
    panel_w_px = max(64, int(panel_h_px * (radius_m + 0.004) / half_height_m))
    pngs = []
    tmp = tempfile.mkdtemp(prefix="render_layers-")
    for k, (a, (title, plate_z)) in enumerate(zip(at, states)):
        view = white_view((panel_w_px, panel_h_px))
        spheres(a, view, lut)
        # The lines in front of the bed (the camera looks along +y), so the spheres do not hide them.
        flask_lines(view, radius_m, 2 * half_height_m - 0.004, plate_z, y_m=-radius_m - 1e-3)
        zc = half_height_m - 0.004
        view.CameraFocalPoint = [0, 0, zc]
        view.CameraPosition = [0, -1.0, zc]
        view.CameraViewUp = [0, 0, 1]
        view.CameraParallelProjection = 1
        view.CameraParallelScale = half_height_m
        Render(view)
        png = os.path.join(tmp, "panel-%d.png" % k)
        SaveScreenshot(png, view, ImageResolution=[panel_w_px, panel_h_px])
        Delete(view)
        pngs.append((png, title))

    fig, axes = plt.subplots(1, 2, figsize=(fig_w_in, fig_h_in), dpi=dpi)
    half_width_mm = 1e3 * half_height_m * panel_w_px / panel_h_px
    for ax, (png, title) in zip(axes, pngs):
        ax.imshow(mpimg.imread(png), extent=[-half_width_mm, half_width_mm, -4.0, 1e3 * (2 * half_height_m) - 4.0])
        ax.set_title(title)
        ax.set_xlabel("x (mm)")
    axes[0].set_ylabel("height (mm)")
    legend = [Patch(facecolor=[c / 255.0 for c in COLOURS[k % len(COLOURS)]],
                    label=layer_name(k, layers)) for k in reversed(range(layers))]
    fig.legend(handles=legend, loc="center right", title="layer at the end\nof the fill" if is_run else "layer")
    fig.tight_layout(rect=(0, 0, 0.8, 1))
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("input", help="run.json of a gsdem run, or a LIGGGHTS/LAMMPS dump")
    p.add_argument("output", help="PNG to write")
    p.add_argument("--plugin", help="path of GreenSand.so")
    p.add_argument("--reference-index", type=int, default=None,
                   help="reference output index (default: the end of the fill, or 0)")
    p.add_argument("--time-index", type=int, default=-1)
    p.add_argument("--layers", type=int, default=5)
    p.add_argument("--size", type=int, nargs=2, default=(1200, 900))
    a = p.parse_args(argv)
    load_plugin(a.plugin)
    print(render(a.input, a.output, a.reference_index, a.time_index, a.layers, tuple(a.size)))


if __name__ == "__main__":
    main()
