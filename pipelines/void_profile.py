"""Void fraction against height in the flask (GreenSand plugin, Void Fraction filter, height
profile output) at chosen output steps of a gsdem run: the density gradient from the plate
to the bottom. Writes a CSV (one void-fraction column per step) and, with --png, a chart.

    pvpython pipelines/void_profile.py RUN/run.json profile.csv [--steps 0 -1] [--slices 20] \
        [--png profile.png] [--plugin build/lib/paraview-5.11/plugins/GreenSand/GreenSand.so]

--steps are output indices (default: the end of the fill and the last output). The chart
needs an X server: run under xvfb-run -a -s "-screen 0 1280x1024x24 -noreset".
"""
import argparse
import csv
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_layers  # plugin loading and the end-of-fill step


def profiles(run_json, steps, slices):
    """[(time, [(z_m, void_fraction), ...]), ...] for the output indices `steps`."""
    src = OpenDataFile(run_json)
    src.UpdatePipelineInformation()
    times = list(src.TimestepValues) or [0.0]
    if steps is None:
        steps = [render_layers.end_of_fill_index(src, times), -1]
    vf = VoidFraction(Input=src, ComputeVoxels=0, NumberOfSlices=slices)
    out = []
    for k in steps:
        t = times[k]
        table = sm.Fetch(ForceTime(Input=OutputPort(vf, 2), ForcedTime=t, IgnorePipelineTime=1))
        z, phi = table.GetColumnByName("z_m"), table.GetColumnByName("void_fraction")
        out.append((t, [(z.GetValue(i), phi.GetValue(i)) for i in range(table.GetNumberOfRows())]))
    return out


def write_csv(path, result):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["slice"] + ["z_m_at_%.4gs" % t for t, _ in result] +
                   ["void_fraction_at_%.4gs" % t for t, _ in result])
        for i in range(len(result[0][1])):
            w.writerow([i] + [rows[i][0] for _, rows in result] + [rows[i][1] for _, rows in result])


def chart(path, result):
    """Void fraction (x) against height (y), one line per step."""
    view = CreateView("XYChartView")
    view.ViewSize = [700, 800]
    view.LeftAxisTitle = "height z (m)"
    view.BottomAxisTitle = "void fraction"
    colours = [(0.17, 0.48, 0.71), (0.84, 0.10, 0.11), (0.30, 0.69, 0.29), (0.99, 0.55, 0.24)]
    for k, (t, rows) in enumerate(result):
        prog = ProgrammableSource(OutputDataSetType="vtkTable")
        prog.Script = (
            "from vtkmodules.vtkCommonCore import vtkDoubleArray\n"
            "z = vtkDoubleArray(); z.SetName('z_m')\n"
            "p = vtkDoubleArray(); p.SetName('void fraction at t = %.3g s')\n" % t +
            "".join("z.InsertNextValue(%r); p.InsertNextValue(%r)\n" % r for r in rows) +
            "self.GetOutput().AddColumn(z); self.GetOutput().AddColumn(p)\n")
        d = Show(prog, view)
        d.UseIndexForXAxis = 0
        d.XArrayName = "void fraction at t = %.3g s" % t
        d.SeriesVisibility = ["z_m"]
        d.SeriesLabel = ["z_m", "t = %.3g s" % t]
        d.SeriesColor = ["z_m"] + [str(c) for c in colours[k % len(colours)]]
        d.SeriesLineThickness = ["z_m", "2"]
    Render(view)
    SaveScreenshot(path, view, ImageResolution=[700, 800])


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("input", help="run.json of a gsdem run")
    p.add_argument("output", help="CSV to write")
    p.add_argument("--steps", type=int, nargs="+", help="output indices (default: end of fill, last)")
    p.add_argument("--slices", type=int, default=20)
    p.add_argument("--png", help="also draw the profiles to this PNG")
    p.add_argument("--plugin", help="path of GreenSand.so")
    a = p.parse_args(argv)
    render_layers.load_plugin(a.plugin)
    globals().update({k: v for k, v in vars(render_layers).items() if k in
                      ("VoidFraction", "LayerColouring", "CoordinationNumber")})
    result = profiles(a.input, a.steps, a.slices)
    write_csv(a.output, result)
    for t, rows in result:
        print("t = %.4g s: void fraction %.3f (bottom slice) ... %.3f (top slice)"
              % (t, rows[0][1], rows[-1][1]))
    if a.png:
        chart(a.png, result)


if __name__ == "__main__":
    main()
