"""In situ without Catalyst: a run stepped from pvpython, the bed rendered every few milliseconds of
simulated time as it goes (true-size spheres coloured by layer, as pipelines/render_layers.py), each
image saved (grey during the fill, before the layers exist).

    PYTHONPATH=build/python pvpython pipelines/python/insitu_render.py examples/tiny-squeeze.yaml OUT_DIR \\
        [--every-s 0.05] [--plugin build/lib/paraview-5.11/plugins/GreenSand/GreenSand.so]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import render_layers  # noqa: E402  (plugin loading, the layer colours, true-size spheres)
import yaml  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

import gsdem  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scene")
    p.add_argument("out")
    p.add_argument("--every-s", type=float, default=0.05, help="simulated time between images (s)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--plugin", help="path of GreenSand.so")
    a = p.parse_args(argv)
    render_layers.load_plugin(a.plugin)
    os.makedirs(a.out, exist_ok=True)
    scene = gsdem.Scene.load(a.scene)
    layers = yaml.safe_load(scene.echo())["output"]["layers"]
    sim = gsdem.Simulation(scene, threads=a.threads)
    bed = TrivialProducer(registrationName="bed")
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [400, 600]
    shown = None
    images = []
    while not sim.finished:
        sim.advance(time_s=a.every_s)
        bed.GetClientSideObject().SetOutput(gsdem.to_vtk(sim))
        bed.MarkModified(bed)
        if shown is None:
            shown = render_layers.spheres(bed, view, render_layers.layer_lut(layers))
            # From the side, a little from above, z up; framed on the bed as it starts (falling).
            view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = [0, -1, 0.27], [0, 0, 0], [0, 0, 1]
            ResetCamera(view)
        Render(view)
        images.append(os.path.join(a.out, "bed_%04d.png" % len(images)))
        SaveScreenshot(images[-1], view, ImageResolution=[400, 600])
    print("%d images in %s, t = %.3f s" % (len(images), a.out, sim.time_s))


if __name__ == "__main__":
    main()
