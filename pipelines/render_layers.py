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


def load_plugin(path=None):
    if "LayerColouring" in globals():
        return
    for candidate in [path, os.environ.get("GSDEM_PLUGIN")] + DEFAULT_PLUGINS:
        if candidate and os.path.exists(candidate):
            LoadPlugin(candidate, ns=globals())
            return
    try:
        LoadDistributedPlugin("GreenSand", ns=globals())  # found through PV_PLUGIN_PATH
    except Exception:
        sys.exit("render_layers: GreenSand plugin not found; pass --plugin PATH")


def layer_lut(n):
    lut = GetColorTransferFunction("layer")
    lut.InterpretValuesAsCategories = 1
    annotations, colours = [], []
    for k in range(n):
        annotations += [str(k), "layer %d%s" % (k, " (bottom)" if k == 0 else
                                                 " (top)" if k == n - 1 else "")]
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


def end_of_fill_index(src, times):
    """Index of the first output at or after the end of the fill phase (history.csv), as the
    paper's layers are defined; 0 when the run has no history or no fill phase."""
    from paraview import servermanager as sm
    hist = sm.Fetch(src, idx=1)
    phase, time = hist.GetColumnByName("phase"), hist.GetColumnByName("time_s")
    if phase is None or time is None:
        return 0
    fill_end = None
    for k in range(hist.GetNumberOfRows()):
        if phase.GetValue(k) == "fill":
            fill_end = time.GetValue(k)
    if fill_end is None:
        return 0
    return next((i for i, t in enumerate(times) if t >= fill_end - 1e-12), len(times) - 1)


def render(path, out, reference_index=None, time_index=-1, layers=5, size=(1200, 900)):
    """Render to `out`; reference_index None = the end of the fill for a gsdem run, else 0."""
    src = OpenDataFile(path)
    src.UpdatePipelineInformation()
    times = list(src.TimestepValues) or [0.0]
    if reference_index is None:
        is_run = src.GetXMLName() == "GreenSandRunReader"
        reference_index = end_of_fill_index(src, times) if is_run else 0
    coloured = LayerColouring(Input=src, NumberOfLayers=layers,
                              ReferenceTimeIndex=reference_index)
    particles = coloured
    if src.GetXMLName() == "GreenSandRunReader":
        particles = ExtractBlock(Input=coloured, Selectors=["/Root/particles"])
    t_ref = times[reference_index]
    t_end = times[time_index]
    before = ForceTime(Input=particles, ForcedTime=t_ref, IgnorePipelineTime=1)
    after = ForceTime(Input=particles, ForcedTime=t_end, IgnorePipelineTime=1)
    before.UpdatePipeline()
    b = before.GetDataInformation().GetBounds()
    width = b[1] - b[0]
    shifted = Transform(Input=after)
    shifted.Transform.Translate = [1.4 * width, 0.0, 0.0]

    view = white_view(size)
    lut = layer_lut(layers)
    spheres(before, view, lut)
    d = spheres(shifted, view, lut)
    d.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "layer at t = %.3g s" % t_ref
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    for text, x in (("t = %.3g s (reference)" % t_ref, 0.12), ("t = %.3g s" % t_end, 0.55)):
        label = Text(Text=text)
        ld = Show(label, view)
        ld.Color = [0, 0, 0]
        ld.WindowLocation = "Any Location"
        ld.Position = [x, 0.93]
        ld.FontSize = 20

    # Side view, z up, both beds in the frame.
    zc = 0.5 * (b[4] + b[5])
    xc = b[0] + 1.2 * width
    view.CameraFocalPoint = [xc, 0.0, zc]
    view.CameraPosition = [xc, -10.0 * max(width, b[5] - b[4]), zc]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    view.CameraParallelProjection = 1
    Render(view)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    SaveScreenshot(out, view, ImageResolution=list(size))
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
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
