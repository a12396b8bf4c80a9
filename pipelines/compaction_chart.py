"""The paper's compaction curve of a gsdem run in a ParaView Line Chart view: void fraction against
plate pressure (MPa) over the squeeze and the hold, the run reader's Compaction output.

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython pipelines/compaction_chart.py \\
        RUN/run.json docs/images/compaction_chart.png [--size 800 600] \\
        [--plugin build/lib/paraview-5.11/plugins/GreenSand/GreenSand.so]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_layers  # noqa: E402  (plugin loading)
from paraview.simple import *  # noqa: E402,F401,F403


def render(run_json, out, size=(800, 600)):
    run = OpenDataFile(run_json)
    chart = CreateView("XYChartView")
    chart.ViewSize = list(size)
    curve = Show(OutputPort(run, 3), chart)
    curve.UseIndexForXAxis = 0
    curve.XArrayName = "plate_pressure_MPa"
    curve.SeriesVisibility = ["void_fraction"]
    curve.SeriesLabel = ["void_fraction", "void fraction"]
    curve.SeriesLineThickness = ["void_fraction", "2"]
    chart.BottomAxisTitle = "plate pressure (MPa)"
    chart.LeftAxisTitle = "void fraction"
    chart.ChartTitle = "Compaction of %s" % os.path.basename(os.path.dirname(os.path.abspath(run_json)))
    Render(chart)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    SaveScreenshot(out, chart, ImageResolution=list(size))
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("input", help="run.json of a gsdem run")
    p.add_argument("output", help="PNG to write")
    p.add_argument("--size", type=int, nargs=2, default=(800, 600))
    p.add_argument("--plugin", help="path of GreenSand.so")
    a = p.parse_args(argv)
    render_layers.load_plugin(a.plugin)
    print(render(a.input, a.output, tuple(a.size)))


if __name__ == "__main__":
    main()
