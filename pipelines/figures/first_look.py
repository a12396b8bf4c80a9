"""docs/images/first_look.png: a run as the GreenSand plugin shows it with its defaults, nothing set
by hand: the particles (`Show(run)`) and the walls (`Show(OutputPort(run, 1))`) at the end of the
fill, from the default camera.

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython pipelines/figures/first_look.py \\
        RUN/run.json docs/images/first_look.png [--size 500 700] [--plugin GreenSand.so]
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import render_layers  # noqa: E402  (plugin loading)
from paraview.simple import *  # noqa: E402,F401,F403


def fill_end_s(run_json):
    """The end of the run's fill (run.json's phases), or 0."""
    with open(run_json) as f:
        phases = json.load(f).get("phases", [])
    return next((p["end_s"] for p in phases if p.get("type") == "fill"), 0.0)


def render(run_json, out, size=(500, 700)):
    run = OpenDataFile(run_json)
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = list(size)  # framed for the image's shape by the first render's camera reset
    Show(run, view)
    Show(OutputPort(run, 1), view)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = fill_end_s(run_json)
    Render(view)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    SaveScreenshot(out, view, ImageResolution=list(size))
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("input", help="run.json of a gsdem run")
    p.add_argument("output", help="PNG to write")
    p.add_argument("--size", type=int, nargs=2, default=(500, 700))
    p.add_argument("--plugin", help="path of GreenSand.so")
    a = p.parse_args(argv)
    render_layers.load_plugin(a.plugin)
    print(render(a.input, a.output, tuple(a.size)))


if __name__ == "__main__":
    main()
